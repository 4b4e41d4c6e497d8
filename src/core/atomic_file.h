// Writing a file under a temporary name and renaming it into place once it is complete.
#pragma once
#include <functional>
#include <string>

namespace penumbra {

// Calls write(tmpPath), then renames tmpPath to path. If write throws, the temporary is
// removed and the exception propagates: `path` is either the old file or the complete new one.
void writeAtomically(const std::string& path, const std::function<void(const std::string&)>& write);
// Writes `text` to `path` that way; throws InputError naming the file when it cannot.
void writeTextAtomically(const std::string& path, const std::string& text);

}  // namespace penumbra
