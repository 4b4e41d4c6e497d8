// Reading a whole file into a string (text_file.h).
#include "core/text_file.h"

#include <filesystem>
#include <fstream>
#include <sstream>

namespace penumbra {

std::optional<std::string> readTextFile(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) return std::nullopt;  // opens, then fails to read
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  std::ostringstream o;
  o << in.rdbuf();
  if (in.bad()) return std::nullopt;
  return o.str();
}

}  // namespace penumbra
