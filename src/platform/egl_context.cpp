// Headless OpenGL 4.5 core through EGL: device platform first, Mesa surfaceless second.
#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <string>
#include <vector>

#include "core/error.h"
#include "platform/context.h"

namespace penumbra::platform {

namespace {

class EglContext final : public Context {
 public:
  EglContext(EGLDisplay display, EGLContext context, std::string desc)
      : display_(display), context_(context), desc_(std::move(desc)) {}
  ~EglContext() override {
    eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    eglDestroyContext(display_, context_);
    eglTerminate(display_);
  }
  void makeCurrent() override {
    if (!eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_))
      throw InternalError("eglMakeCurrent failed");
  }
  std::string description() const override { return desc_; }

 private:
  EGLDisplay display_;
  EGLContext context_;
  std::string desc_;
};

// Initializes `display` and creates a current, config-less 4.5 core context on it.
std::unique_ptr<Context> tryDisplay(EGLDisplay display, const std::string& name) {
  if (display == EGL_NO_DISPLAY) return nullptr;
  EGLint major = 0, minor = 0;
  if (!eglInitialize(display, &major, &minor)) return nullptr;
  if (!eglBindAPI(EGL_OPENGL_API)) {
    eglTerminate(display);
    return nullptr;
  }
  const EGLint attribs[] = {EGL_CONTEXT_MAJOR_VERSION, 4, EGL_CONTEXT_MINOR_VERSION, 5,
                            EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                            EGL_NONE};
  EGLContext ctx = eglCreateContext(display, EGL_NO_CONFIG_KHR, EGL_NO_CONTEXT, attribs);
  if (ctx == EGL_NO_CONTEXT || !eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, ctx)) {
    if (ctx != EGL_NO_CONTEXT) eglDestroyContext(display, ctx);
    eglTerminate(display);
    return nullptr;
  }
  return std::make_unique<EglContext>(display, ctx, name);
}

}  // namespace

std::unique_ptr<Context> createHeadlessContext() {
  auto getPlatformDisplay = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
      eglGetProcAddress("eglGetPlatformDisplayEXT"));
  auto queryDevices =
      reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(eglGetProcAddress("eglQueryDevicesEXT"));
  if (!getPlatformDisplay) throw InternalError("EGL: eglGetPlatformDisplayEXT is missing");

  // 1. EGL_EXT_platform_device: a GPU (NVIDIA) or Mesa's software device.
  if (queryDevices) {
    EGLint count = 0;
    queryDevices(0, nullptr, &count);
    std::vector<EGLDeviceEXT> devices(static_cast<size_t>(std::max(count, 0)));
    if (count > 0 && queryDevices(count, devices.data(), &count)) {
      for (EGLint i = 0; i < count; ++i) {
        EGLDisplay d = getPlatformDisplay(EGL_PLATFORM_DEVICE_EXT, devices[i], nullptr);
        if (auto ctx = tryDisplay(d, "EGL device " + std::to_string(i))) return ctx;
      }
    }
  }
  // 2. EGL_MESA_platform_surfaceless.
  EGLDisplay d = getPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
  if (auto ctx = tryDisplay(d, "EGL surfaceless")) return ctx;
  throw InternalError("EGL: no display gives an OpenGL 4.5 core context (device and surfaceless platforms tried)");
}

}  // namespace penumbra::platform
