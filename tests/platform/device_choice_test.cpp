// The EGL device order: hardware before software, a request honoured alone, bad requests named.
#include <gtest/gtest.h>

#include "core/error.h"
#include "platform/device_choice.h"

using namespace penumbra;
using namespace penumbra::platform;

namespace {

DeviceInfo dev(int index, bool software, std::string vendor = "", std::string renderer = "") {
  DeviceInfo d;
  d.index = index;
  d.software = software;
  d.vendor = std::move(vendor);
  d.renderer = std::move(renderer);
  return d;
}

DeviceRequest env(const std::string& v) { return {v, kGpuDeviceVariable}; }

std::string errorOf(const std::vector<DeviceInfo>& devices, const DeviceRequest& r) {
  try {
    deviceOrder(devices, r);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(DeviceChoice, HardwareBeforeSoftwareInEglOrder) {
  // Mesa's software device listed first, then two GPUs, then another software device.
  std::vector<DeviceInfo> d = {dev(0, true, "Mesa", "llvmpipe"), dev(1, false, "NVIDIA Corporation"),
                               dev(2, false), dev(3, true)};
  EXPECT_EQ(deviceOrder(d, std::nullopt), (std::vector<int>{1, 2, 0, 3}));
}

TEST(DeviceChoice, OnlySoftwareOrNoDevices) {
  EXPECT_EQ(deviceOrder({dev(0, true)}, std::nullopt), (std::vector<int>{0}));
  EXPECT_TRUE(deviceOrder({}, std::nullopt).empty());
}

TEST(DeviceChoice, RequestedIndexAloneWithNoFallback) {
  std::vector<DeviceInfo> d = {dev(0, true), dev(1, false)};
  EXPECT_EQ(deviceOrder(d, env("0")), (std::vector<int>{0}));  // software, though hardware exists
  EXPECT_EQ(deviceOrder(d, env("1")), (std::vector<int>{1}));
  EXPECT_EQ(deviceOrder(d, DeviceRequest{"1", "--gpu-device"}), (std::vector<int>{1}));
}

TEST(DeviceChoice, OutOfRangeRequestIsAnErrorNamingIt) {
  std::vector<DeviceInfo> d = {dev(0, true)};
  const std::string e = errorOf(d, env("999"));
  EXPECT_NE(e.find("PENUMBRA_GPU_DEVICE=999"), std::string::npos) << e;
  EXPECT_NE(e.find("no EGL device 999"), std::string::npos) << e;
  EXPECT_NE(e.find("there is 1"), std::string::npos) << e;
  EXPECT_NE(errorOf({}, env("0")).find("there are 0"), std::string::npos);
  const std::string o = errorOf(d, DeviceRequest{"7", "--gpu-device"});
  EXPECT_NE(o.find("--gpu-device 7"), std::string::npos) << o;
}

TEST(DeviceChoice, NotAnIndexIsAnError) {
  std::vector<DeviceInfo> d = {dev(0, true), dev(1, false)};
  for (const char* bad : {"abc", "", "-1", "1x", " 1", "1.0", "99999999999999999999"}) {
    const std::string e = errorOf(d, env(bad));
    EXPECT_NE(e.find("not a device index"), std::string::npos) << bad << ": " << e;
    EXPECT_NE(e.find("PENUMBRA_GPU_DEVICE="), std::string::npos) << e;
    EXPECT_THROW(parseDeviceIndex(env(bad)), InputError) << bad;
  }
  EXPECT_EQ(parseDeviceIndex(env("12")), 12);
  // A hostile value is quoted printable, on one line.
  EXPECT_EQ(errorOf(d, env("a\nb")).find('\n'), std::string::npos);
}

TEST(DeviceChoice, DescriptionSaysSoftwareOrHardwareAndTheNames) {
  DeviceInfo d = dev(0, true, "Mesa", "llvmpipe");
  EXPECT_EQ(describeDevice(d), "software, Mesa, llvmpipe");
  DeviceInfo g = dev(1, false);
  g.drmFile = "/dev/dri/card0";
  EXPECT_EQ(describeDevice(g), "hardware, /dev/dri/card0");
}
