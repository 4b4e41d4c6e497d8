// The EGL device of headless runs, as a user sees it: `penumbra devices`, PENUMBRA_GPU_DEVICE
// and --gpu-device (a bad one: exit 2, one line naming it, no file), the device line.
#include <gtest/gtest.h>

#include <filesystem>
#include <regex>
#include <string>

#include "cli_run.h"

namespace fs = std::filesystem;

using namespace penumbra::test;

namespace {

std::string render(const std::string& out, const std::string& extra = "") {
  return "render " + scenePath("boxes.json") + " --width 32 --height 24 --out " + out + extra;
}

// The index `penumbra devices` says the default choice takes, or -1 (surfaceless, none).
int listedDefault(const std::string& listing) {
  std::smatch m;
  if (!std::regex_search(listing, m, std::regex("default: device ([0-9]+)"))) return -1;
  return std::stoi(m[1].str());
}

void expectBadDevice(const CliRun& r, const std::string& named, const fs::path& out) {
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_EQ(lineCount(r.err), 1) << r.err;
  EXPECT_NE(r.err.find(named), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out));
}

}  // namespace

TEST(Devices, NoSuchDeviceIsExitTwoWithOneLineNamingIt) {
  const fs::path out = tempDir() / "dev999.png";
  CliRun r = runPenumbra(render("dev999.png"), "PENUMBRA_GPU_DEVICE=999");
  expectBadDevice(r, "PENUMBRA_GPU_DEVICE=999", out);
  EXPECT_NE(r.err.find("no EGL device 999"), std::string::npos) << r.err;
  expectBadDevice(runPenumbra(render("dev999.png", " --gpu-device 999")), "--gpu-device 999", out);
}

TEST(Devices, NotAnIndexIsExitTwoWithOneLineNamingIt) {
  const fs::path out = tempDir() / "devabc.png";
  expectBadDevice(runPenumbra(render("devabc.png"), "PENUMBRA_GPU_DEVICE=abc"), "PENUMBRA_GPU_DEVICE=abc", out);
  expectBadDevice(runPenumbra(render("devabc.png"), "PENUMBRA_GPU_DEVICE=-1"), "PENUMBRA_GPU_DEVICE=-1", out);
  expectBadDevice(runPenumbra(render("devabc.png", " --gpu-device abc")), "--gpu-device abc", out);
  // The option overrides the variable: a good variable does not rescue a bad option.
  expectBadDevice(runPenumbra(render("devabc.png", " --gpu-device abc"), "PENUMBRA_GPU_DEVICE=0"),
                  "--gpu-device abc", out);
}

TEST(Devices, ListsAtLeastOneDeviceAndTheDefault) {
  CliRun r = runPenumbra("devices");
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(r.err.empty()) << r.err;
  EXPECT_NE(r.out.find("0: "), std::string::npos) << r.out;
  EXPECT_TRUE(r.out.find("software") != std::string::npos || r.out.find("hardware") != std::string::npos) << r.out;
  EXPECT_NE(r.out.find("default: "), std::string::npos) << r.out;
  CliRun flag = runPenumbra("--devices");
  EXPECT_EQ(flag.code, 0) << flag.err;
  EXPECT_EQ(flag.out, r.out);
}

TEST(Devices, TheListedDefaultRendersWhenPicked) {
  CliRun list = runPenumbra("devices");
  ASSERT_EQ(list.code, 0) << list.err;
  const int dev = listedDefault(list.out);
  if (dev < 0) GTEST_SKIP() << "no EGL device gives a 4.5 core context here:\n" << list.out;
  const std::string i = std::to_string(dev);

  CliRun byEnv = runPenumbra(render("dev_env.png"), "PENUMBRA_GPU_DEVICE=" + i);
  EXPECT_EQ(byEnv.code, 0) << byEnv.err;
  EXPECT_TRUE(byEnv.err.empty()) << byEnv.err;  // stderr not a terminal: no device line
  EXPECT_TRUE(fs::exists(tempDir() / "dev_env.png"));

  CliRun byOpt = runPenumbra(render("dev_opt.png", " --gpu-device " + i));
  EXPECT_EQ(byOpt.code, 0) << byOpt.err;
  EXPECT_TRUE(fs::exists(tempDir() / "dev_opt.png"));
}

TEST(Devices, VerboseRunSaysWhichDeviceOnOneLine) {
  CliRun list = runPenumbra("devices");
  ASSERT_EQ(list.code, 0) << list.err;
  const int dev = listedDefault(list.out);
  CliRun r = runPenumbra(render("dev_verbose.png"), "PENUMBRA_VERBOSE=1");
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(lineCount(r.err), 1) << r.err;
  EXPECT_EQ(r.err.rfind("penumbra: device: ", 0), 0u) << r.err;
  if (dev >= 0) {
    EXPECT_NE(r.err.find("EGL device " + std::to_string(dev) + " of "), std::string::npos) << r.err;
  }
  // stdout is unchanged: the written path alone.
  EXPECT_EQ(lineCount(r.out), 1) << r.out;
}
