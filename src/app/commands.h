// The modes of the penumbra binary: each registers its CLI11 subcommand and runs it.
#pragma once
#include <CLI/CLI.hpp>

#include "app/options.h"
#include "app/output_paths.h"
#include "compare/image_compare.h"
#include "core/atomic_file.h"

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
// golden file's update) as part of the render's all-or-nothing write (core/atomic_file.h).
void addExpectOptions(CLI::App& cmd, RenderOptions& o);
void checkExpectOptions(RenderOptions& o);
// What --expect reads (the golden, unless --update-expected writes it) and writes (--diff,
// --report; the golden with --update-expected), for checkOutputFiles before any work.
std::vector<std::string> expectInputs(const RenderOptions& o);
std::vector<OutputFile> expectOutputs(const RenderOptions& o);
class ExpectStep {
 public:
  explicit ExpectStep(const RenderOptions& o) : o_(o) {}
  // Called with --out's temporary once it is written: compares it with the golden, named
  // --out in messages. InputError when the two cannot be compared (size, channels, format), so
  // the render writes none of its files.
  void compareWritten(const std::string& outTemporary);
  // The files written with --out, in the same set: --diff and --report from the comparison,
  // or the golden itself with --update-expected (by writeOut, --out's own writer).
  std::vector<FileWrite> files(const std::function<void(const std::string&)>& writeOut);
  // After the set is written: prints the summary (or "updated"); 0, or 3 when the image differs.
  int finish() const;

 private:
  const RenderOptions& o_;
  compare::FileComparison comparison_;
  bool compared_ = false;
};

struct InitTestOptions {
  std::string scene, dir;
  std::string method = "lam";
  int width = 160, height = 120;
};
CLI::App* addInitTestCommand(CLI::App& cli, InitTestOptions& o);
int runInitTest(InitTestOptions& o);

}  // namespace penumbra::app
