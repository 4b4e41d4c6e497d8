// writeAtomically: temp name + rename.
#include "core/atomic_file.h"

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "core/error.h"

namespace penumbra {

void writeAtomically(const std::string& path, const std::function<void(const std::string&)>& write) {
  // Keep the extension last: some writers pick the format from it.
  std::filesystem::path p(path);
  std::string tmp = (p.parent_path() / ("." + p.stem().string() + ".tmp" +
                                        std::to_string(::getpid()) + p.extension().string()))
                        .string();
  try {
    write(tmp);
  } catch (...) {
    std::remove(tmp.c_str());
    throw;
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::remove(tmp.c_str());
    throw InputError(path + ": cannot write: " + ec.message());
  }
}

void writeTextAtomically(const std::string& path, const std::string& text) {
  writeAtomically(path, [&](const std::string& tmp) {
    std::ofstream out(tmp, std::ios::binary);
    out << text;
    out.close();
    if (!out) throw InputError(path + ": cannot write");
  });
}

}  // namespace penumbra
