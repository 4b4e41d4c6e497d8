// The modes of the penumbra binary: each registers its CLI11 subcommand and runs it.
#pragma once
#include <CLI/CLI.hpp>

#include "app/options.h"

namespace penumbra::app {

struct ViewOptions {
  std::string scene;
  RenderOptions render;  // initial shadow settings, window size
  std::vector<std::string> sets;  // --set key=value
  int quitAfterFrames = 0;        // testing: close after this many frames (0: never)
  std::string screenshot;         // testing: write a screenshot before closing
};

CLI::App* addRenderCommand(CLI::App& cli, RenderOptions& o);
int runRender(RenderOptions& o);
CLI::App* addViewCommand(CLI::App& cli, ViewOptions& o);
CLI::App* addPlanCommand(CLI::App& cli, RenderOptions& o);
int runPlan(RenderOptions& o);
CLI::App* addBenchCommand(CLI::App& cli);
int runBench();
int runView(ViewOptions& o);

struct MergeOptions {
  std::vector<std::string> tiles;
  std::string out;
};
CLI::App* addMergeCommand(CLI::App& cli, MergeOptions& o);
int runMerge(MergeOptions& o);

struct CompareCommandOptions {
  std::string expected, actual;
  CompareFlags flags;
};
CLI::App* addCompareCommand(CLI::App& cli, CompareCommandOptions& o);
int runCompare(CompareCommandOptions& o);
// `render --expect`: its flags, the checks made before rendering, and the comparison (or the
// golden file's update) after; finishExpect returns the exit code (0, or 3 when it differs).
void addExpectOptions(CLI::App& cmd, RenderOptions& o);
void checkExpectOptions(RenderOptions& o);
int finishExpect(const RenderOptions& o);

struct InitTestOptions {
  std::string scene, dir;
  std::string method = "lam";
  int width = 160, height = 120;
};
CLI::App* addInitTestCommand(CLI::App& cli, InitTestOptions& o);
int runInitTest(InitTestOptions& o);

}  // namespace penumbra::app
