// Where penumbra's files are: the executable's folder and the shaders beside it.
#pragma once
#include <string>

namespace penumbra {

// Folder holding the running executable (from /proc/self/exe).
std::string executableDir();
// Folder holding the GLSL sources: $PENUMBRA_SHADER_DIR if set, else <exe dir>/shaders, else
// the source tree's shaders/ (compiled in), so tests and tools work from any directory.
std::string shaderDir();

}  // namespace penumbra
