// A current OpenGL 4.5 core context: headless (EGL) or a window (GLFW), one interface.
#pragma once
#include <memory>
#include <string>

namespace penumbra::platform {

class Context {
 public:
  virtual ~Context() = default;
  virtual void makeCurrent() = 0;
  // Which platform and device: e.g. "EGL device 0 of 2 (hardware, NVIDIA Corporation,
  // /dev/dri/card0)", "EGL surfaceless".
  virtual std::string description() const = 0;
};

// A headless context with no default framebuffer, on EGL_EXT_platform_device, else
// EGL_MESA_platform_surfaceless. Needs no X server. The device: the one requested
// (requestGpuDevice, else PENUMBRA_GPU_DEVICE=I), with no fallback; otherwise the first
// hardware device that gives a 4.5 core context, then software devices (Mesa's
// EGL_MESA_device_software), then surfaceless. A bad request (not an index, no such device,
// no 4.5 core context there) throws InputError naming it; nothing working throws
// InternalError. Current on return. Prints "penumbra: device: ..." on stderr when stderr is a
// terminal or PENUMBRA_VERBOSE is set (not empty, not 0).
std::unique_ptr<Context> createHeadlessContext();

// --gpu-device I: overrides PENUMBRA_GPU_DEVICE for every later createHeadlessContext.
// Throws InputError at once when `value` is not an index.
void requestGpuDevice(const std::string& value, const std::string& source = "--gpu-device");

// `penumbra devices`: one line per EGL device (index, software or hardware, EGL's name
// strings, whether it gives a 4.5 core context), and which one the default choice takes.
std::string formatEglDevices();

}  // namespace penumbra::platform
