// Running build/penumbra as a user would, for the command-line tests: exit code, stdout, stderr.
#pragma once
#include <filesystem>
#include <string>

namespace penumbra::test {

struct CliRun {
  int code = -1;
  std::string out, err;
};

// This process's scratch folder (the working directory of every run).
std::filesystem::path tempDir();
std::string slurp(const std::filesystem::path& p);
// Runs build/penumbra with `args` (shell words) from the temp dir, without a display;
// `env` (shell words, e.g. "LP_NUM_THREADS=1") is put before it.
CliRun runPenumbra(const std::string& args, const std::string& env = "");
std::string scenePath(const std::string& name);
int lineCount(const std::string& s);

}  // namespace penumbra::test
