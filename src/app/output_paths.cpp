// checkOutputFiles.
#include "app/output_paths.h"

#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>

#include "core/error.h"

namespace penumbra::app {

namespace {

namespace fs = std::filesystem;

bool sameFile(const std::string& a, const std::string& b) {
  struct stat sa {}, sb {};
  if (::stat(a.c_str(), &sa) == 0 && ::stat(b.c_str(), &sb) == 0)
    return sa.st_dev == sb.st_dev && sa.st_ino == sb.st_ino;
  std::error_code ea, eb;
  fs::path ca = fs::weakly_canonical(fs::absolute(a), ea), cb = fs::weakly_canonical(fs::absolute(b), eb);
  return !ea && !eb && ca == cb;
}

void checkOne(const OutputFile& o) {
  auto fail = [&](const std::string& what) { throw InputError(o.path + ": " + o.flag + " " + what); };
  if (o.path.empty()) fail("is empty");
  struct stat st {};
  if (::stat(o.path.c_str(), &st) == 0 && S_ISDIR(st.st_mode)) fail("is a folder, not a file");
  fs::path dir = fs::path(o.path).parent_path();
  if (dir.empty()) dir = ".";
  if (::stat(dir.c_str(), &st) != 0) fail("names a folder that does not exist: " + dir.string());
  if (!S_ISDIR(st.st_mode)) fail("names a folder that is not a folder: " + dir.string());
  if (::access(dir.c_str(), W_OK | X_OK) != 0) fail("cannot be written: its folder " + dir.string() + " is not writable");
}

}  // namespace

void checkOutputFiles(const std::vector<OutputFile>& outputs, const std::vector<std::string>& inputs) {
  for (size_t i = 0; i < outputs.size(); ++i) {
    const OutputFile& o = outputs[i];
    checkOne(o);
    for (const std::string& in : inputs)
      if (sameFile(o.path, in)) throw InputError(o.path + ": " + o.flag + " is an input file: it would be overwritten");
    for (size_t j = 0; j < i; ++j)
      if (sameFile(o.path, outputs[j].path))
        throw InputError(o.path + ": " + o.flag + " is the same file as " + outputs[j].flag);
  }
}

}  // namespace penumbra::app
