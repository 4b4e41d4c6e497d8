// runPenumbra: std::system with the output captured in files.
#include "cli_run.h"

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "core/text_file.h"

namespace fs = std::filesystem;

namespace penumbra::test {

fs::path tempDir() {
  fs::path d = fs::temp_directory_path() / ("penumbra_cli_test_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}

std::string slurp(const fs::path& p) { return readTextFile(p.string()).value_or(""); }

CliRun runPenumbra(const std::string& args, const std::string& env) {
  fs::path dir = tempDir();
  std::string cmd = "cd '" + dir.string() + "' && env -u DISPLAY " + env + " '" PENUMBRA_BINARY_DIR "/penumbra' " +
                    args + " >'" + (dir / "stdout").string() + "' 2>'" + (dir / "stderr").string() + "'";
  int status = std::system(cmd.c_str());
  CliRun r;
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = slurp(dir / "stdout");
  r.err = slurp(dir / "stderr");
  return r;
}

std::string scenePath(const std::string& name) { return std::string(PENUMBRA_SOURCE_DIR) + "/scenes/" + name; }

int lineCount(const std::string& s) { return static_cast<int>(std::count(s.begin(), s.end(), '\n')); }

}  // namespace penumbra::test
