// The previewer's accuracy-vs-time table: `penumbra bench --quick SCENE --out DIR` run as a
// child process of this executable (so its EGL context and Ctrl-C handling stay its own),
// polled without blocking, and its results.csv read back.
#pragma once
#include <sys/types.h>

#include <string>
#include <vector>

namespace penumbra::ui {

// A CSV file's header and rows; fields may be double-quoted with "" as an escaped quote.
struct CsvTable {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
};
CsvTable parseCsv(const std::string& text);

class BenchJob {
 public:
  BenchJob() = default;
  ~BenchJob();  // interrupts a running child and reaps it
  BenchJob(const BenchJob&) = delete;
  BenchJob& operator=(const BenchJob&) = delete;

  // Starts the child on `scenePath`, writing into a new folder under the temporary directory;
  // throws InternalError when it cannot be started.
  void start(const std::string& scenePath);
  // Sends SIGINT: the bench stops and writes the scenes finished so far.
  void cancel();
  bool running() const { return pid_ > 0; }
  // Reaps the child when it has ended; true once per ending (then status() says how).
  bool poll();
  // The child's last progress line while it runs; how it ended afterwards.
  std::string status() const;
  const std::string& folder() const { return folder_; }
  const CsvTable& results() const { return results_; }

 private:
  pid_t pid_ = -1;
  std::string folder_;
  std::string ended_;
  CsvTable results_;
};

}  // namespace penumbra::ui
