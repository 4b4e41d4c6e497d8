// KHR_debug output and context description.
#include "gpu/debug.h"

#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "gpu/gl.h"

namespace penumbra::gpu {

namespace {
bool gVerbose = false;

void APIENTRY onMessage(GLenum, GLenum type, GLuint, GLenum severity, GLsizei, const GLchar* msg,
                          const void*) {
  if (!gVerbose && type != GL_DEBUG_TYPE_ERROR && severity != GL_DEBUG_SEVERITY_HIGH) return;
  std::fprintf(stderr, "penumbra: GL %s: %s\n", type == GL_DEBUG_TYPE_ERROR ? "error" : "debug", msg);
}
}  // namespace

void enableDebugOutput(bool verbose) {
  gVerbose = verbose;
  glEnable(GL_DEBUG_OUTPUT);
  glEnable(GL_DEBUG_OUTPUT_SYNCHRONOUS);
  glDebugMessageCallback(onMessage, nullptr);
}

void enableDebugOutputIfRequested() {
  const char* env = std::getenv("PENUMBRA_GL_DEBUG");
#ifdef NDEBUG
  if (!env) return;
#endif
  enableDebugOutput(env && std::strcmp(env, "2") == 0);
}

std::string contextDescription() {
  auto str = [](GLenum e) {
    const GLubyte* s = glGetString(e);
    return s ? std::string(reinterpret_cast<const char*>(s)) : std::string("?");
  };
  return str(GL_VENDOR) + " / " + str(GL_RENDERER) + " / " + str(GL_VERSION);
}

bool isSoftwareRenderer() {
  const GLubyte* r = glGetString(GL_RENDERER);
  if (!r) return false;
  const char* s = reinterpret_cast<const char*>(r);
  return std::strstr(s, "llvmpipe") || std::strstr(s, "softpipe") || std::strstr(s, "Software");
}

}  // namespace penumbra::gpu
