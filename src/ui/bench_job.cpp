// BenchJob: fork + exec of penumbra bench, waitpid(WNOHANG), results.csv.
#include "ui/bench_job.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/error.h"
#include "core/paths.h"
#include "core/text_file.h"

namespace penumbra::ui {

namespace fs = std::filesystem;

CsvTable parseCsv(const std::string& text) {
  CsvTable t;
  std::vector<std::string> row;
  std::string field;
  bool quoted = false, any = false;
  auto endRow = [&] {
    row.push_back(field);
    field.clear();
    if (t.header.empty()) t.header = std::move(row);
    else t.rows.push_back(std::move(row));
    row.clear();
    any = false;
  };
  for (size_t i = 0; i < text.size(); ++i) {
    char c = text[i];
    if (quoted) {
      if (c == '"' && i + 1 < text.size() && text[i + 1] == '"') field += text[++i];
      else if (c == '"') quoted = false;
      else field += c;
      continue;
    }
    if (c == '"') quoted = any = true;
    else if (c == ',') { row.push_back(field); field.clear(); any = true; }
    else if (c == '\n') endRow();
    else if (c != '\r') { field += c; any = true; }
  }
  if (any || !field.empty()) endRow();
  return t;
}

namespace {
std::string slurp(const fs::path& p) { return readTextFile(p.string()).value_or(""); }  // "" until written
}  // namespace

BenchJob::~BenchJob() {
  if (pid_ > 0) {
    ::kill(pid_, SIGINT);
    int status = 0;
    ::waitpid(pid_, &status, 0);
  }
}

void BenchJob::start(const std::string& scenePath) {
  PENUMBRA_CHECK(pid_ <= 0, "a bench is already running");
  std::string pattern = (fs::temp_directory_path() / "penumbra-bench-XXXXXX").string();
  std::vector<char> buf(pattern.begin(), pattern.end());
  buf.push_back('\0');
  if (!::mkdtemp(buf.data())) throw InternalError("bench: cannot make a folder " + pattern);
  folder_ = buf.data();
  const std::string exe = (fs::path(executableDir()) / "penumbra").string();
  const std::string log = (fs::path(folder_) / "log.txt").string();
  const std::string scene = fs::absolute(scenePath).string();
  results_ = {};
  ended_.clear();
  pid_t pid = ::fork();
  if (pid < 0) throw InternalError("bench: fork failed");
  if (pid == 0) {
    // Child: only async-signal-safe calls until exec.
    int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd >= 0) {
      ::dup2(fd, 1);
      ::dup2(fd, 2);
      ::close(fd);
    }
    const char* argv[] = {exe.c_str(), "bench", "--quick", scene.c_str(), "--out", folder_.c_str(), nullptr};
    ::execv(exe.c_str(), const_cast<char* const*>(argv));
    ::_exit(127);
  }
  pid_ = pid;
}

void BenchJob::cancel() {
  if (pid_ > 0) ::kill(pid_, SIGINT);
}

bool BenchJob::poll() {
  if (pid_ <= 0) return false;
  int status = 0;
  pid_t r = ::waitpid(pid_, &status, WNOHANG);
  if (r == 0) return false;
  pid_ = -1;
  const fs::path csv = fs::path(folder_) / "results.csv";
  if (fs::exists(csv)) results_ = parseCsv(slurp(csv));
  if (r < 0) ended_ = "bench: lost the child process";
  else if (WIFEXITED(status) && WEXITSTATUS(status) == 0) ended_ = "bench done: " + std::to_string(results_.rows.size()) + " runs";
  else if (WIFEXITED(status)) {
    // The child's one-line error is the last line of its log.
    std::string log = slurp(fs::path(folder_) / "log.txt");
    while (!log.empty() && (log.back() == '\n' || log.back() == '\r')) log.pop_back();
    size_t nl = log.find_last_of("\r\n");
    ended_ = "bench failed (exit " + std::to_string(WEXITSTATUS(status)) + "): " +
             (nl == std::string::npos ? log : log.substr(nl + 1));
  } else {
    ended_ = "bench killed by signal " + std::to_string(WTERMSIG(status));
  }
  return true;
}

std::string BenchJob::status() const {
  if (pid_ <= 0) return ended_;
  std::string log = slurp(fs::path(folder_) / "log.txt");
  while (!log.empty() && (log.back() == '\n' || log.back() == '\r' || log.back() == ' ')) log.pop_back();
  size_t cut = log.find_last_of("\r\n");
  return cut == std::string::npos ? log : log.substr(cut + 1);
}

}  // namespace penumbra::ui
