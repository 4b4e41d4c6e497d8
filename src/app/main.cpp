// penumbra: soft shadows from area lights. Dispatches to the modes; maps errors to exit codes
// (0 success, 2 bad input with one line on stderr naming the file and problem, 1 internal,
// 130 interrupted by Ctrl-C, 3 when `compare` or `render --expect` finds the images differ).
#include <cstdio>
#include <string>

#include <CLI/CLI.hpp>

#include "app/commands.h"
#include "core/error.h"
#include "core/parallel.h"

int main(int argc, char** argv) {
  using namespace penumbra;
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
  app::InitTestOptions initTest;
  CLI::App* initTestCmd = app::addInitTestCommand(cli, initTest);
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
    std::fprintf(stderr, "penumbra: %s\n", e.what());
    return 2;
  }
  try {
    auto threadLimit = threadLimitFromEnvironment();  // PENUMBRA_THREADS
    if (renderCmd->parsed()) return app::runRender(render);
    if (viewCmd->parsed()) return app::runView(view);
    if (planCmd->parsed()) return app::runPlan(plan);
    if (benchCmd->parsed()) return app::runBench();
    if (compareCmd->parsed()) return app::runCompare(compare);
    if (initTestCmd->parsed()) return app::runInitTest(initTest);
    if (!bareScene.empty()) {
      view.scene = bareScene;
      return app::runView(view);
    }
    std::printf("%s", cli.help().c_str());
    return 0;
  } catch (const Interrupted& e) {
    std::fprintf(stderr, "penumbra: %s\n", e.what());
    return 130;
  } catch (const InputError& e) {
    std::fprintf(stderr, "penumbra: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "penumbra: internal error: %s\n", e.what());
    return 1;
  }
}
