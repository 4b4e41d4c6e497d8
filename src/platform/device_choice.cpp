// The EGL device order: hardware before software, or the one the user asked for.
#include "platform/device_choice.h"

#include <charconv>

#include "core/error.h"
#include "core/text.h"

namespace penumbra::platform {

std::string describeDevice(const DeviceInfo& d) {
  std::string s = d.software ? "software" : "hardware";
  for (const std::string* part : {&d.vendor, &d.renderer, &d.drmFile, &d.renderNode})
    if (!part->empty()) s += ", " + printable(*part);
  return s;
}

std::string DeviceRequest::label() const {
  const std::string v = printable(value);
  return source == kGpuDeviceVariable ? source + "=" + v : source + " " + v;
}

int parseDeviceIndex(const DeviceRequest& r) {
  int index = -1;
  const char* begin = r.value.data();
  const char* end = begin + r.value.size();
  auto [ptr, ec] = std::from_chars(begin, end, index);
  if (r.value.empty() || ec != std::errc() || ptr != end || index < 0)
    throw InputError(r.label() + ": not a device index (a whole number from 0; `penumbra devices` lists them)");
  return index;
}

std::vector<int> deviceOrder(const std::vector<DeviceInfo>& devices, const std::optional<DeviceRequest>& request) {
  std::vector<int> order;
  if (request) {
    const int want = parseDeviceIndex(*request);
    for (const DeviceInfo& d : devices)
      if (d.index == want) return {want};
    throw InputError(request->label() + ": no EGL device " + std::to_string(want) + " (there " +
                     (devices.size() == 1 ? "is 1" : "are " + std::to_string(devices.size())) +
                     "; `penumbra devices` lists them)");
  }
  for (const DeviceInfo& d : devices)
    if (!d.software) order.push_back(d.index);
  for (const DeviceInfo& d : devices)
    if (d.software) order.push_back(d.index);
  return order;
}

}  // namespace penumbra::platform
