// loadScene: dispatch on the file extension; readInputFile: one place for file errors.
#include "scene/load.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>

#include "core/error.h"
#include "scene/gltf_scene.h"
#include "scene/scene_file.h"

namespace penumbra::scene {

namespace fs = std::filesystem;

namespace {

std::string openError(int err) {
  switch (err) {
    case ENOENT: return "no such file";
    case ELOOP: return "too many levels of symbolic links (a symlink loop?)";
    case ENOTDIR: return "a folder on its path is a file";
    case EACCES: return "permission denied";
    case ENAMETOOLONG: return "path too long";
    default: return std::string("cannot be opened: ") + std::strerror(err);
  }
}

std::string kindOf(mode_t m) {
  if (S_ISDIR(m)) return "is a folder, not a file";
  if (S_ISFIFO(m)) return "is a FIFO (named pipe), not a regular file";
  if (S_ISSOCK(m)) return "is a socket, not a regular file";
  if (S_ISCHR(m) || S_ISBLK(m)) return "is a device, not a regular file";
  return "is not a regular file";
}

struct Fd {
  int fd;
  ~Fd() { ::close(fd); }
};

}  // namespace

std::string readInputFile(const std::string& path) {
  if (path.empty()) throw InputError("(empty path): no such file");
  // Devices, FIFOs and sockets are refused unopened (opening one can block or act); should
  // one replace the file meanwhile, O_NONBLOCK keeps the open from waiting and fstat refuses it.
  struct stat st {};
  if (::stat(path.c_str(), &st) == 0 && !S_ISREG(st.st_mode)) throw InputError(path + ": " + kindOf(st.st_mode));
  int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) throw InputError(path + ": " + openError(errno));
  Fd guard{fd};
  if (::fstat(fd, &st) != 0) throw InputError(path + ": " + openError(errno));
  if (!S_ISREG(st.st_mode)) throw InputError(path + ": " + kindOf(st.st_mode));
  if (static_cast<unsigned long long>(st.st_size) > kMaxInputBytes)
    throw InputError(path + ": " + std::to_string(st.st_size) + " bytes, more than the " +
                     std::to_string(kMaxInputBytes >> 20) + " MiB limit on input files");
  std::string bytes(static_cast<size_t>(st.st_size), '\0');
  size_t got = 0;
  while (got < bytes.size()) {
    ssize_t n = ::read(fd, bytes.data() + got, bytes.size() - got);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) throw InputError(path + ": read error: " + std::strerror(errno));
    if (n == 0) break;  // shrank while being read
    got += static_cast<size_t>(n);
  }
  bytes.resize(got);
  return bytes;
}

Scene loadScene(const std::string& path) {
  std::string ext = fs::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  if (ext == ".json") return loadSceneFile(path);
  if (ext == ".gltf" || ext == ".glb") return loadGltfScene(path);
  throw InputError(path + ": unknown file type \"" + ext + "\" (expected .json, .gltf or .glb)");
}

}  // namespace penumbra::scene
