// The bench engine on real OpenGL (headless EGL; llvmpipe or a GPU) and Embree, on a tiny
// scene at a tiny size: repetitions interleaved across runs, their medians and quartiles, the
// errors and difference images, and an interruption.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "bench/bench_runner.h"
#include "core/error.h"
#include "platform/context.h"
#include "scene/load.h"

namespace fs = std::filesystem;
using namespace penumbra;
using namespace penumbra::bench;

namespace {

fs::path tempDir() {
  fs::path d = fs::temp_directory_path() / ("penumbra_bench_runner_test_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}

// A ground plane, a thin box occluder 1 m up, a 1 m square light 3 m up (shared with
// tests/app/bench_test.cpp).
scene::Scene tinyScene() { return scene::loadScene(std::string(PENUMBRA_SOURCE_DIR) + "/tests/bench/tiny.json"); }

platform::Context& context() {
  static std::unique_ptr<platform::Context> c = platform::createHeadlessContext();
  c->makeCurrent();
  return *c;
}

std::vector<BenchRun> smallRuns() {
  return {{benchSettings(shadow::Method::kHard, 1, 256), "size=256"},
          {benchSettings(shadow::Method::kLam, 4, 128), "N=4 size=128"},
          {benchSettings(shadow::Method::kRaytrace, 1, 512, 2), "K=2"}};
}

BenchConfig smallConfig() {
  BenchConfig c;
  c.width = 64;
  c.height = 36;
  c.frames = 2;
  c.repetitions = 5;
  c.referenceCells = 4;
  c.ratios = false;
  return c;
}

}  // namespace

TEST(BenchRunner, RepetitionsAreInterleavedAndSpreadIsOrdered) {
  context();
  const scene::Scene scene = tinyScene();
  const std::vector<BenchRun> runs = smallRuns();
  const BenchConfig config = smallConfig();
  const fs::path diff = tempDir() / "diff";
  fs::create_directories(diff);
  std::vector<std::string> written;
  int calls = 0;
  StepCounter steps([&](float f) { return ++calls, f >= 0.0f && f <= 1.0f; }, sceneSteps(runs.size(), config));
  SceneBench b = benchScene(scene, "tiny", runs, config, diff.string(), &steps, &written);

  EXPECT_EQ(steps.count(), sceneSteps(runs.size(), config));
  EXPECT_EQ(sceneSteps(runs.size(), config), 3 + 5 * 3);
  // Repetition 1 of every run, then repetition 2, ...
  std::vector<size_t> order;
  for (int rep = 0; rep < config.repetitions; ++rep)
    for (size_t i = 0; i < runs.size(); ++i) order.push_back(i);
  EXPECT_EQ(b.order, order);

  ASSERT_EQ(b.rows.size(), runs.size());
  for (const BenchRow& r : b.rows) {
    SCOPED_TRACE(r.method + " " + r.params);
    EXPECT_EQ(r.repetitions, 5);
    EXPECT_EQ(r.frames, r.method == "raytrace" ? 1 : 2);
    EXPECT_GT(r.frameMs, 0.0);
    EXPECT_LE(r.frameMsQ1, r.frameMs);
    EXPECT_LE(r.frameMs, r.frameMsQ3);
    EXPECT_LE(r.precomputeMsQ1, r.precomputeMs);
    EXPECT_LE(r.precomputeMs, r.precomputeMsQ3);
    EXPECT_LE(r.frameMsMin, r.frameMsQ1);
    EXPECT_LE(r.frameMsQ3, r.frameMsMax);
    EXPECT_LE(r.precomputeMsMin, r.precomputeMsQ1);
    EXPECT_LE(r.precomputeMsQ3, r.precomputeMsMax);
    EXPECT_GE(r.precomputeMsQ1, 0.0);
    EXPECT_GT(r.totalMs, 0.0);
    EXPECT_TRUE(std::isfinite(r.err.mae));
    EXPECT_GT(r.err.pixels, 0);
    EXPECT_LT(r.err.mae, 0.5);
    EXPECT_FALSE(r.device.empty());
    EXPECT_TRUE(fs::exists(diff / fs::path(r.diff).filename())) << r.diff;
  }
  EXPECT_EQ(written.size(), runs.size());
  EXPECT_EQ(b.rows[1].samples, 4);  // lam N=4
  EXPECT_EQ(b.rows[2].samples, 4);  // raytrace 2 x 2 cells
  EXPECT_GT(b.referenceMs, 0.0);
  EXPECT_GT(b.referenceError, 0.0);  // two K=4 references with independent jitter differ
  EXPECT_TRUE(b.referenceNote.empty()) << b.referenceNote;  // the soft light's cells
  // A soft method beats a hard shadow against a soft reference.
  EXPECT_LT(b.rows[1].err.mae, b.rows[0].err.mae);
  fs::remove_all(tempDir());
}

// A light with hard shadows (a point light here): the reference traces one ray per pixel to it,
// not the `hard` method's shadow map (the bench once compared `hard` with its own map), and the
// scene's report says so.
TEST(BenchRunner, AReferenceForHardShadowsTracesOneRayToTheLightsCentreAndSaysSo) {
  context();
  scene::Scene scene = tinyScene();
  scene.lights[0].type = scene::LightType::kPoint;
  const std::vector<BenchRun> runs = {{benchSettings(shadow::Method::kHard, 1, 256), "size=256"}};
  BenchConfig config = smallConfig();
  config.repetitions = 1;
  const SceneBench b = benchScene(scene, "point", runs, config, {}, nullptr);
  EXPECT_NE(b.referenceNote.find("one ray per pixel to the light's centre"), std::string::npos) << b.referenceNote;
  EXPECT_NE(b.referenceNote.find("a point light casts hard shadows"), std::string::npos) << b.referenceNote;
  EXPECT_EQ(b.referenceError, 0.0);  // one ray to the centre: no jitter to differ by
  ASSERT_EQ(b.rows.size(), 1u);
  EXPECT_LT(b.rows[0].err.mae, 0.01) << "hard's map against the traced hard shadow";
  BenchInfo info;
  info.referenceMs = {{"point", b.referenceMs}};
  info.referenceNote = {{"point", b.referenceNote}};
  const std::string md = formatMarkdown(b.rows, {}, info);
  EXPECT_NE(md.find("For this scene's light it traced one ray per pixel to the light's centre"), std::string::npos)
      << md;
  fs::remove_all(tempDir());
}

TEST(BenchRunner, StopsWhenProgressSaysSo) {
  context();
  const scene::Scene scene = tinyScene();
  const std::vector<BenchRun> runs = smallRuns();
  const BenchConfig config = smallConfig();
  int calls = 0;
  StepCounter steps([&](float) { return ++calls < 3; }, sceneSteps(runs.size(), config));
  EXPECT_THROW(benchScene(scene, "tiny", runs, config, {}, &steps), Interrupted);
  EXPECT_LT(steps.count(), 5);
  fs::remove_all(tempDir());
}
