// penumbra: soft shadows from area lights. Dispatches to the modes; maps errors to exit codes
// (0 success, 2 bad input with one line on stderr naming the file and problem, 1 internal,
// 130/143/129 interrupted by SIGINT/SIGTERM/SIGHUP, 3 when `compare` or `render --expect` finds the
// images differ).
#include <cstdio>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "app/commands.h"
#include "core/error.h"
#include "core/interrupt.h"
#include "core/parallel.h"
#include "core/text.h"
#include "platform/context.h"
#include "shadow/settings_schema.h"

namespace {

// Every message is one printable line, however hostile the file, key or path it quotes.
void report(const char* prefix, const char* what) {
  std::fprintf(stderr, "penumbra: %s%s\n", prefix, penumbra::printable(what).c_str());
}

// A signal recorded while the run could not stop (it finished first) still sets the exit code.
int finished(int code) {
  if (penumbra::interruptSignal() == 0) return code;
  if (penumbra::claimInterruptReport()) report("", "interrupted");
  return penumbra::interruptExitCode();
}

}  // namespace

int main(int argc, char** argv) {
  using namespace penumbra;
  installInterruptHandlers();
  CLI::App cli{"penumbra: soft shadows from area lights (layered attenuation maps, coherence-based ray tracing)"};
  cli.require_subcommand(0, 1);
  app::ViewOptions view;
  app::RenderOptions render;
  CLI::App* viewCmd = app::addViewCommand(cli, view);
  CLI::App* renderCmd = app::addRenderCommand(cli, render);
  app::RenderOptions plan;
  CLI::App* planCmd = app::addPlanCommand(cli, plan);
  CLI::App* benchCmd = app::addBenchCommand(cli);
  app::CompareCommandOptions compare;
  CLI::App* compareCmd = app::addCompareCommand(cli, compare);
  app::MergeOptions merge;
  CLI::App* mergeCmd = app::addMergeCommand(cli, merge);
  app::InitTestOptions initTest;
  CLI::App* initTestCmd = app::addInitTestCommand(cli, initTest);
  CLI::App* flagsCmd = cli.add_subcommand("flags", "print the shadow flags as a Markdown table (the README's)");
  // The EGL device of headless runs: listed by `penumbra devices` (or --devices), picked with
  // --gpu-device I on the commands that make a headless context, or PENUMBRA_GPU_DEVICE=I.
  CLI::App* devicesCmd = cli.add_subcommand(
      "devices", "list the EGL devices for headless runs (index, software or hardware, names) and the default");
  bool listDevices = false;
  cli.add_flag("--devices", listDevices, "same as `penumbra devices`");
  std::string gpuDevice;
  std::vector<CLI::Option*> gpuDeviceOpts;
  for (CLI::App* cmd : {renderCmd, benchCmd, initTestCmd})
    gpuDeviceOpts.push_back(cmd->add_option("--gpu-device", gpuDevice,
                    "EGL device index for the headless context (`penumbra devices` lists them); "
                    "overrides PENUMBRA_GPU_DEVICE; no fallback when it fails"));
  // `penumbra SCENE` is `penumbra view SCENE`.
  std::string bareScene;
  cli.add_option("scene", bareScene, "scene file (.json, .gltf, .glb): opens the previewer");
  try {
    cli.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return cli.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return cli.exit(e);
  } catch (const CLI::ParseError& e) {
    report("", e.what());
    return 2;
  }
  try {
    auto threadLimit = threadLimitFromEnvironment();  // PENUMBRA_THREADS
    for (CLI::Option* opt : gpuDeviceOpts)
      if (opt->count() > 0) platform::requestGpuDevice(gpuDevice);
    if (devicesCmd->parsed() || listDevices) return std::printf("%s", platform::formatEglDevices().c_str()) < 0 ? 1 : 0;
    if (renderCmd->parsed()) return finished(app::runRender(render));
    if (viewCmd->parsed()) return finished(app::runView(view));
    if (planCmd->parsed()) return finished(app::runPlan(plan));
    if (benchCmd->parsed()) return finished(app::runBench());
    if (compareCmd->parsed()) return finished(app::runCompare(compare));
    if (mergeCmd->parsed()) return finished(app::runMerge(merge));
    if (initTestCmd->parsed()) return finished(app::runInitTest(initTest));
    if (flagsCmd->parsed()) return std::printf("%s", shadow::settingsMarkdown().c_str()) < 0 ? 1 : 0;
    if (!bareScene.empty()) {
      view.scene = bareScene;
      return finished(app::runView(view));
    }
    std::printf("%s", cli.help().c_str());
    return 0;
  } catch (const Interrupted& e) {
    if (claimInterruptReport()) report("", e.what());
    return interruptExitCode();
  } catch (const InputError& e) {
    report("", e.what());
    return 2;
  } catch (const std::exception& e) {
    report("internal error: ", e.what());
    return 1;
  }
}
