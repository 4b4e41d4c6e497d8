// Reading input files: whole, as bytes, or checked before a library opens them (the writer is
// core/atomic_file.h).
#pragma once
#include <optional>
#include <string>

namespace penumbra {

// The file's bytes as they are (no newline translation); nullopt when it cannot be opened or
// read (missing, a folder, no permission).
std::optional<std::string> readTextFile(const std::string& path);

// Input files larger than this are refused before they are read.
constexpr unsigned long long kMaxInputBytes = 2ull << 30;  // 2 GiB

// The whole file as bytes; InputError "<path>: ..." when it is missing, a symlink loop,
// unreadable, larger than kMaxInputBytes, or not a regular file (a folder, FIFO, socket or
// device: none of them is read, so none can block).
std::string readInputFile(const std::string& path);
// The same checks without reading, for files a library opens itself (OpenEXR, libpng): throws
// the same InputError for a missing, unreadable, oversized or non-regular file.
void checkInputFile(const std::string& path);

}  // namespace penumbra
