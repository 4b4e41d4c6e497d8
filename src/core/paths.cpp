// executableDir and shaderDir.
#include "core/paths.h"

#include <cstdlib>
#include <filesystem>

namespace penumbra {

std::string executableDir() {
  std::error_code ec;
  auto exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  return ec ? std::string(".") : exe.parent_path().string();
}

std::string shaderDir() {
  if (const char* env = std::getenv("PENUMBRA_SHADER_DIR")) return env;
  namespace fs = std::filesystem;
  for (fs::path dir = executableDir(); !dir.empty(); dir = dir.parent_path()) {
    if (fs::exists(dir / "shaders" / "fullscreen.vert")) return (dir / "shaders").string();
    if (dir == dir.parent_path()) break;
  }
  return PENUMBRA_SHADER_SOURCE_DIR;
}

}  // namespace penumbra
