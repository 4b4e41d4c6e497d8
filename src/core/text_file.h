// Reading a whole file into a string (the writer is core/atomic_file.h).
#pragma once
#include <optional>
#include <string>

namespace penumbra {

// The file's bytes as they are (no newline translation); nullopt when it cannot be opened or
// read (missing, a folder, no permission).
std::optional<std::string> readTextFile(const std::string& path);

}  // namespace penumbra
