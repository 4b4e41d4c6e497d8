// `penumbra bench`: the command line over the bench library (src/bench): every method over
// its accuracy knobs against a ray-traced reference, timed in interleaved repetitions.
#include <unistd.h>

#include <cstdio>
#include <filesystem>

#include "app/commands.h"
#include "app/progress_bar.h"
#include "bench/bench_runner.h"
#include "core/error.h"
#include "platform/context.h"
#include "scene/load.h"

namespace penumbra::app {

namespace {

namespace fs = std::filesystem;

struct BenchOptions {
  std::vector<std::string> scenes;
  std::string out = "bench-out";
  int width = 640, height = 360;
  int frames = 5;
  bool quick = false;
  CLI::Option* widthOpt = nullptr;
  CLI::Option* heightOpt = nullptr;
};

BenchOptions& options() {
  static BenchOptions o;  // CLI11 writes here while parsing; runBench reads it
  return o;
}

// --out must be a folder (or one that can be made): checked before any scene is loaded.
void checkOutputFolder(const std::string& out) {
  std::error_code ec;
  if (out.empty()) throw InputError("--out: is empty");
  if (fs::exists(out, ec) && !fs::is_directory(out, ec)) throw InputError(out + ": --out is a file, not a folder");
  fs::path existing = fs::absolute(out, ec);
  while (!fs::exists(existing, ec) && existing.has_parent_path() && existing != existing.parent_path())
    existing = existing.parent_path();
  if (!fs::is_directory(existing, ec)) throw InputError(out + ": --out is inside " + existing.string() + ", not a folder");
  if (::access(existing.c_str(), W_OK | X_OK) != 0)
    throw InputError(out + ": --out cannot be written: " + existing.string() + " is not writable");
}

}  // namespace

CLI::App* addBenchCommand(CLI::App& cli) {
  BenchOptions& o = options();
  CLI::App* c = cli.add_subcommand("bench", "time and score every method against a ray-traced reference");
  c->add_option("scene", o.scenes, "scene files (.json, .gltf, .glb)")->required();
  c->add_option("--out", o.out, "output folder: results.csv, results.md, ratios.md, plots, diff/")
      ->capture_default_str();
  o.widthOpt = c->add_option("--width", o.width, "image width (pixels; --quick: 160)")
                   ->check(integerIn(1, 16384))->capture_default_str();
  o.heightOpt = c->add_option("--height", o.height, "image height (pixels; --quick: 90)")
                    ->check(integerIn(1, 16384))->capture_default_str();
  c->add_option("--frames", o.frames,
                "timed frames per GPU repetition (after one warm-up); every run is repeated " +
                    std::to_string(bench::kRepetitions) + " times, interleaved, and the medians, quartiles and extremes reported")
      ->check(integerIn(1, 1000))->capture_default_str();
  c->add_flag("--quick", o.quick, "a small subset of runs at 160x90 and a K=16 reference, for smoke tests");
  return c;
}

int runBench() {
  BenchOptions& o = options();
  if (o.quick) {
    if (o.widthOpt->count() == 0) o.width = 160;
    if (o.heightOpt->count() == 0) o.height = 90;
  }
  // Bad input fails before any work: the output folder can be made, every scene loads.
  checkOutputFolder(o.out);
  std::vector<scene::Scene> scenes;
  for (const std::string& p : o.scenes) scenes.push_back(scene::loadScene(p));

  auto context = platform::createHeadlessContext();
  const bench::BenchConfig config = bench::benchConfig(o.quick, o.width, o.height, o.frames);
  const std::vector<bench::BenchRun> runs = bench::benchRuns(o.quick);
  ProgressBar bar("bench");
  bench::BenchResult result;
  try {
    result = bench::runBench(scenes, bench::sceneNames(o.scenes), runs, config, o.out,
                             [&](float f) { return bar.update(f); });
  } catch (const Interrupted&) {
    bar.finish();
    throw;
  }
  bar.finish();
  std::printf("%s", bench::formatRatios(result.ratios, result.info).c_str());
  std::printf("wrote %s/results.csv, results.md, ratios.md, plot_*.svg, diff/ (%zu runs, %d repetitions each)\n",
              o.out.c_str(), result.rows.size(), config.repetitions);
  return 0;
}

}  // namespace penumbra::app
