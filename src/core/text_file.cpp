// Reading input files (text_file.h).
#include "core/text_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/error.h"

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
  ~Fd() {
    if (fd >= 0) ::close(fd);
  }
  int release() {
    int f = fd;
    fd = -1;
    return f;
  }
};

// Opens `path` for reading after the checks; the caller closes the descriptor.
int openInputFile(const std::string& path, struct stat& st) {
  if (path.empty()) throw InputError("(empty path): no such file");
  // Devices, FIFOs and sockets are refused unopened (opening one can block or act); should
  // one replace the file meanwhile, O_NONBLOCK keeps the open from waiting and fstat refuses it.
  if (::stat(path.c_str(), &st) == 0 && !S_ISREG(st.st_mode)) throw InputError(path + ": " + kindOf(st.st_mode));
  int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) throw InputError(path + ": " + openError(errno));
  Fd guard{fd};
  if (::fstat(fd, &st) != 0) throw InputError(path + ": " + openError(errno));
  if (!S_ISREG(st.st_mode)) throw InputError(path + ": " + kindOf(st.st_mode));
  if (static_cast<unsigned long long>(st.st_size) > kMaxInputBytes)
    throw InputError(path + ": " + std::to_string(st.st_size) + " bytes, more than the " +
                     std::to_string(kMaxInputBytes >> 20) + " MiB limit on input files");
  return guard.release();
}

}  // namespace

void checkInputFile(const std::string& path) {
  struct stat st {};
  Fd guard{openInputFile(path, st)};
}

std::string readInputFile(const std::string& path) {
  struct stat st {};
  Fd guard{openInputFile(path, st)};
  const int fd = guard.fd;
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

}  // namespace penumbra
