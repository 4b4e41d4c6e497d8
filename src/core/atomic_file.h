// Writing a file under a temporary name and renaming it into place once it is complete.
#pragma once
#include <functional>
#include <string>
#include <vector>

namespace penumbra {

// Calls write(tmpPath), then renames tmpPath to path. If write throws, the temporary is
// removed and the exception propagates: `path` is either the old file or the complete new one.
void writeAtomically(const std::string& path, const std::function<void(const std::string&)>& write);
// Writes `text` to `path` that way; throws InputError naming the file when it cannot.
void writeTextAtomically(const std::string& path, const std::string& text);

// One file of a set written together: write(tmpPath) fills the temporary for `path`.
struct FileWrite {
  std::string path;
  std::function<void(const std::string&)> write;
};
// Writes every file under its temporary name, then renames them all into place, with
// SIGINT/SIGTERM/SIGHUP held off during the renames. If any write throws, every temporary is
// removed and no target is touched. Temporaries are registered with core/interrupt.h, so a
// signal during a write removes them.
void writeAllAtomically(const std::vector<FileWrite>& files);

}  // namespace penumbra
