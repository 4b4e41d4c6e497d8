// Headless OpenGL 4.5 core through EGL: device platform first (hardware before software, or
// the device asked for), Mesa surfaceless second.
#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <optional>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/text.h"
#include "platform/context.h"
#include "platform/device_choice.h"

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

struct Egl {
  PFNEGLGETPLATFORMDISPLAYEXTPROC getPlatformDisplay = nullptr;
  PFNEGLQUERYDEVICESEXTPROC queryDevices = nullptr;
  PFNEGLQUERYDEVICESTRINGEXTPROC queryDeviceString = nullptr;
  std::vector<EGLDeviceEXT> devices;
  std::vector<DeviceInfo> infos;
};

bool hasExtension(const char* list, const char* name) {
  if (!list) return false;
  const size_t n = std::strlen(name);
  for (const char* p = list; (p = std::strstr(p, name)) != nullptr; p += n)
    if ((p == list || p[-1] == ' ') && (p[n] == ' ' || p[n] == '\0')) return true;
  return false;
}

// The entry points and every device with its strings (none when EGL_EXT_device_enumeration
// is missing).
Egl loadEgl() {
  Egl e;
  e.getPlatformDisplay =
      reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(eglGetProcAddress("eglGetPlatformDisplayEXT"));
  e.queryDevices = reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(eglGetProcAddress("eglQueryDevicesEXT"));
  e.queryDeviceString =
      reinterpret_cast<PFNEGLQUERYDEVICESTRINGEXTPROC>(eglGetProcAddress("eglQueryDeviceStringEXT"));
  if (!e.getPlatformDisplay) throw InternalError("EGL: eglGetPlatformDisplayEXT is missing");
  if (!e.queryDevices) return e;
  EGLint count = 0;
  if (!e.queryDevices(0, nullptr, &count) || count <= 0) return e;
  e.devices.resize(static_cast<size_t>(count));
  if (!e.queryDevices(count, e.devices.data(), &count)) count = 0;
  e.devices.resize(static_cast<size_t>(std::max(count, 0)));
  for (EGLint i = 0; i < count; ++i) {
    DeviceInfo info;
    info.index = i;
    if (e.queryDeviceString) {
      auto str = [&](EGLint name) {
        const char* s = e.queryDeviceString(e.devices[i], name);
        return s ? std::string(s) : std::string();
      };
      const char* ext = e.queryDeviceString(e.devices[i], EGL_EXTENSIONS);
      info.software = hasExtension(ext, "EGL_MESA_device_software");
      if (hasExtension(ext, "EGL_EXT_device_drm")) info.drmFile = str(EGL_DRM_DEVICE_FILE_EXT);
      if (hasExtension(ext, "EGL_EXT_device_drm_render_node")) info.renderNode = str(EGL_DRM_RENDER_NODE_FILE_EXT);
      if (hasExtension(ext, "EGL_EXT_device_query_name")) {
        info.vendor = str(EGL_VENDOR);
        info.renderer = str(EGL_RENDERER_EXT);
      }
    }
    e.infos.push_back(std::move(info));
  }
  return e;
}

std::optional<DeviceRequest>& requested() {
  static std::optional<DeviceRequest> r;
  return r;
}

std::optional<DeviceRequest> currentRequest() {
  if (requested()) return requested();
  if (const char* v = std::getenv(kGpuDeviceVariable)) return DeviceRequest{v, kGpuDeviceVariable};
  return std::nullopt;
}

std::string deviceName(const Egl& e, int i) {
  return "EGL device " + std::to_string(i) + " of " + std::to_string(e.infos.size()) + " (" +
         describeDevice(e.infos[static_cast<size_t>(i)]) + ")";
}

std::unique_ptr<Context> tryDevice(const Egl& e, int i) {
  EGLDisplay d = e.getPlatformDisplay(EGL_PLATFORM_DEVICE_EXT, e.devices[static_cast<size_t>(i)], nullptr);
  return tryDisplay(d, deviceName(e, i));
}

// The default choice: the first device in deviceOrder that works, else surfaceless.
std::unique_ptr<Context> defaultContext(const Egl& e) {
  for (int i : deviceOrder(e.infos, std::nullopt))
    if (auto ctx = tryDevice(e, i)) return ctx;
  EGLDisplay d = e.getPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
  return tryDisplay(d, "EGL surfaceless");
}

bool verbose() {
  const char* v = std::getenv("PENUMBRA_VERBOSE");
  if (v && *v && std::strcmp(v, "0") != 0) return true;
  return isatty(STDERR_FILENO) == 1;
}

// GL_RENDERER of the current context, without GL headers (the platform library needs none).
std::string glRenderer() {
  using GetString = const unsigned char* (*)(unsigned int);
  auto get = reinterpret_cast<GetString>(eglGetProcAddress("glGetString"));
  const unsigned char* s = get ? get(0x1F01 /* GL_RENDERER */) : nullptr;
  return s ? std::string(reinterpret_cast<const char*>(s)) : std::string();
}

}  // namespace

void requestGpuDevice(const std::string& value, const std::string& source) {
  DeviceRequest r{value, source};
  parseDeviceIndex(r);  // not a number: an InputError now, before any work
  requested() = r;
}

std::unique_ptr<Context> createHeadlessContext() {
  const std::optional<DeviceRequest> request = currentRequest();
  if (request) parseDeviceIndex(*request);  // not a number: say so before touching EGL
  const Egl e = loadEgl();
  std::unique_ptr<Context> ctx;
  if (request) {
    if (!e.queryDevices)
      throw InputError(request->label() + ": this EGL has no EGL_EXT_device_enumeration, no devices to pick from");
    const int i = deviceOrder(e.infos, request).front();  // InputError when out of range
    ctx = tryDevice(e, i);
    if (!ctx) throw InputError(request->label() + ": " + deviceName(e, i) + " gives no OpenGL 4.5 core context");
  } else {
    ctx = defaultContext(e);
    if (!ctx)
      throw InternalError("EGL: no display gives an OpenGL 4.5 core context (device and surfaceless platforms tried)");
  }
  if (verbose()) {
    const std::string gl = glRenderer();
    std::fprintf(stderr, "penumbra: device: %s\n",
                 printable(ctx->description() + (gl.empty() ? "" : ", OpenGL renderer " + gl)).c_str());
  }
  return ctx;
}

std::string formatEglDevices() {
  const Egl e = loadEgl();
  std::string out;
  if (!e.queryDevices) out += "EGL has no EGL_EXT_device_enumeration: no devices listed\n";
  std::vector<bool> works(e.infos.size());
  std::vector<std::string> renderers(e.infos.size());
  for (size_t i = 0; i < e.infos.size(); ++i) {
    auto ctx = tryDevice(e, static_cast<int>(i));
    works[i] = ctx != nullptr;
    if (ctx) renderers[i] = glRenderer();
  }
  int chosen = -1;
  for (int i : deviceOrder(e.infos, std::nullopt))
    if (works[static_cast<size_t>(i)]) {
      chosen = i;
      break;
    }
  for (size_t i = 0; i < e.infos.size(); ++i) {
    out += std::to_string(i) + ": " + describeDevice(e.infos[i]) +
           (works[i] ? "; OpenGL 4.5 core: yes" : "; OpenGL 4.5 core: no") +
           (renderers[i].empty() ? "" : ", renderer " + printable(renderers[i])) +
           (static_cast<int>(i) == chosen ? "  (default)" : "") + "\n";
  }
  if (chosen < 0) {
    EGLDisplay d = e.getPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    const bool surfaceless = tryDisplay(d, "EGL surfaceless") != nullptr;
    out += surfaceless ? "default: EGL surfaceless (no device gives a 4.5 core context)\n"
                       : "default: none (no device and no surfaceless display gives a 4.5 core context)\n";
  } else {
    out += "default: device " + std::to_string(chosen) + " (pick another with " + kGpuDeviceVariable +
           "=I or --gpu-device I)\n";
  }
  return out;
}

}  // namespace penumbra::platform
