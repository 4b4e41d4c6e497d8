// Which EGL device to try for a headless context, and in what order: pure, no EGL or GL, so
// that the choice is unit-tested (tests/platform). egl_context.cpp gathers the DeviceInfo.
#pragma once
#include <optional>
#include <string>
#include <vector>

namespace penumbra::platform {

// One device from eglQueryDevicesEXT, described by whatever strings EGL gives (empty when not
// queryable: EGL_EXT_device_query, EGL_EXT_device_drm, EGL_EXT_device_drm_render_node,
// EGL_EXT_device_query_name).
struct DeviceInfo {
  int index = 0;
  bool software = false;  // the device lists EGL_MESA_device_software
  std::string drmFile, renderNode, vendor, renderer;
};

// "software" or "hardware", then the name strings: e.g. "hardware, NVIDIA Corporation,
// /dev/dri/card0", "software, Mesa, llvmpipe".
std::string describeDevice(const DeviceInfo& d);

// The environment variable that picks a device: PENUMBRA_GPU_DEVICE=I.
inline constexpr const char* kGpuDeviceVariable = "PENUMBRA_GPU_DEVICE";

// A device request as the user typed it, and where (the variable, or --gpu-device), for the
// error messages.
struct DeviceRequest {
  std::string value, source;
  std::string label() const;  // "PENUMBRA_GPU_DEVICE=abc" or "--gpu-device abc"
};

// The request's index: a decimal integer >= 0, else InputError naming the request.
int parseDeviceIndex(const DeviceRequest& r);

// The device indices to try, in order. With a request: that index only (no fallback), or
// InputError naming the request and the devices there are when it is out of range. Without:
// every hardware device first, then the software ones, each group in EGL's order.
std::vector<int> deviceOrder(const std::vector<DeviceInfo>& devices, const std::optional<DeviceRequest>& request);

}  // namespace penumbra::platform
