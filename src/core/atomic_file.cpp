// writeAtomically and writeAllAtomically: temporary names, then renames.
#include "core/atomic_file.h"

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "core/error.h"
#include "core/interrupt.h"

namespace penumbra {

namespace {

// Keep the extension last: some writers pick the format from it.
std::string temporaryName(const std::string& path) {
  std::filesystem::path p(path);
  return (p.parent_path() /
          ("." + p.stem().string() + ".tmp" + std::to_string(::getpid()) + p.extension().string()))
      .string();
}

void removeTemporary(const std::string& tmp) {
  std::remove(tmp.c_str());
  unregisterTemporary(tmp);
}

}  // namespace

void writeAllAtomically(const std::vector<FileWrite>& files) {
  std::vector<std::string> tmps;
  try {
    for (const FileWrite& f : files) {
      tmps.push_back(temporaryName(f.path));
      registerTemporary(tmps.back());
      f.write(tmps.back());
    }
  } catch (...) {
    for (const std::string& t : tmps) removeTemporary(t);
    throw;
  }
  SignalsHeld held;  // the renames finish together or a signal waits for them
  for (size_t i = 0; i < files.size(); ++i) {
    std::error_code ec;
    std::filesystem::rename(tmps[i], files[i].path, ec);
    unregisterTemporary(tmps[i]);
    if (ec) {
      for (size_t j = i; j < files.size(); ++j) removeTemporary(tmps[j]);
      throw InputError(files[i].path + ": cannot write: " + ec.message());
    }
  }
}

void writeAtomically(const std::string& path, const std::function<void(const std::string&)>& write) {
  writeAllAtomically({FileWrite{path, write}});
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
