// A current OpenGL 4.5 core context: headless (EGL) or a window (GLFW), one interface.
#pragma once
#include <memory>
#include <string>

namespace penumbra::platform {

class Context {
 public:
  virtual ~Context() = default;
  virtual void makeCurrent() = 0;
  // Which platform and device: e.g. "EGL device (llvmpipe)".
  virtual std::string description() const = 0;
};

// A headless context with no default framebuffer: EGL_EXT_platform_device (the first
// device that gives a 4.5 core context), else EGL_MESA_platform_surfaceless. Needs no X
// server. Throws InternalError when neither works. Current on return.
std::unique_ptr<Context> createHeadlessContext();

}  // namespace penumbra::platform
