// penumbra's command line, run as a user would: exit codes, one-line errors, output files.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "cli_run.h"
#include "core/image_io.h"

namespace fs = std::filesystem;

using namespace penumbra::test;

TEST(Cli, HelpExitsZero) {
  CliRun r = runPenumbra("--help");
  EXPECT_EQ(r.code, 0);
  EXPECT_NE(r.out.find("render"), std::string::npos);
  CliRun rr = runPenumbra("render --help");
  EXPECT_EQ(rr.code, 0);
  EXPECT_NE(rr.out.find("--light-samples"), std::string::npos);
}

TEST(Cli, MissingSceneIsExitTwoWithOneLineNamingIt) {
  CliRun r = runPenumbra("render /nonexistent/scene.json --out x.png");
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(lineCount(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("/nonexistent/scene.json"), std::string::npos) << r.err;
}

TEST(Cli, MalformedSceneIsExitTwo) {
  fs::path bad = tempDir() / "bad.json";
  std::ofstream(bad) << "{\"models\": [ {\"path\": 3 ";
  CliRun r = runPenumbra("render '" + bad.string() + "' --out x.png");
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(lineCount(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("bad.json"), std::string::npos) << r.err;
}

TEST(Cli, BrokenGltfIsExitTwo) {
  CliRun r = runPenumbra("render /usr/share/assimp/models/glTF2/BoxWithInfinites-glTF-Binary/BoxWithInfinites.glb --out x.png");
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_EQ(lineCount(r.err), 1) << r.err;
  EXPECT_FALSE(fs::exists(tempDir() / "x.png"));
}

TEST(Cli, BadFlagsAreExitTwo) {
  EXPECT_EQ(runPenumbra("render " + scenePath("boxes.json") + " --out x.png --method bogus").code, 2);
  EXPECT_EQ(runPenumbra("render " + scenePath("boxes.json") + " --out x.png --light-samples 0").code, 2);
  EXPECT_EQ(runPenumbra("render " + scenePath("boxes.json") + " --out x.png --light-samples 2000").code, 2);
  EXPECT_EQ(runPenumbra("render " + scenePath("boxes.json") + " --out x.txt").code, 2);
  EXPECT_EQ(runPenumbra("render " + scenePath("boxes.json") + " --out x.png --width -4").code, 2);
}

TEST(Cli, UnwritableOutputLeavesNoFile) {
  fs::path out = tempDir() / "missing_dir" / "x.exr";
  CliRun r = runPenumbra("render " + scenePath("boxes.json") + " --width 32 --height 24 --out '" + out.string() + "'");
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_FALSE(fs::exists(out));
  EXPECT_FALSE(fs::exists(out.parent_path()));
}

TEST(Cli, AttenuationExrHasYAndCoverage) {
  fs::path out = tempDir() / "att.exr";
  CliRun r = runPenumbra("render " + scenePath("boxes.json") + " --width 80 --height 60 --light-samples 16 --output attenuation --out '" +
                   out.string() + "'");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find(out.string()), std::string::npos);  // prints the path
  penumbra::Image img = penumbra::readExr(out.string());
  int y = img.channelIndex("Y"), a = img.channelIndex("A");
  ASSERT_GE(y, 0);
  ASSERT_GE(a, 0);
  int covered = 0, shadowed = 0;
  for (int j = 0; j < img.height(); ++j)
    for (int i = 0; i < img.width(); ++i) {
      float v = img.at(i, j, y), c = img.at(i, j, a);
      ASSERT_TRUE(c == 0.0f || c == 1.0f);
      ASSERT_TRUE(std::isfinite(v) && v >= 0.0f && v <= 1.0f);
      if (c == 0.0f) {
        ASSERT_EQ(v, 0.0f);  // background
      }
      covered += c == 1.0f;
      shadowed += c == 1.0f && v < 0.5f;
    }
  EXPECT_GT(covered, 1000);
  EXPECT_GT(shadowed, 10);
}

TEST(Cli, AttenuationPngIsSixteenBitGrey) {
  fs::path out = tempDir() / "att.png";
  CliRun r = runPenumbra("render " + scenePath("boxes.json") + " --width 40 --height 30 --light-samples 4 --output attenuation --out '" +
                   out.string() + "'");
  ASSERT_EQ(r.code, 0) << r.err;
  std::ifstream f(out, std::ios::binary);
  unsigned char head[26];
  f.read(reinterpret_cast<char*>(head), 26);
  EXPECT_EQ(head[24], 16);  // IHDR bit depth
  EXPECT_EQ(head[25], 0);   // colour type grey
}

TEST(Cli, StatsJsonNamesWhatRan) {
  fs::path out = tempDir() / "c.exr", stats = tempDir() / "s.json";
  CliRun r = runPenumbra("render " + scenePath("boxes.json") + " --width 64 --height 48 --light-samples 8 --frames 3 --out '" +
                   out.string() + "' --stats '" + stats.string() + "'");
  ASSERT_EQ(r.code, 0) << r.err;
  nlohmann::json j = nlohmann::json::parse(slurp(stats));
  EXPECT_EQ(j["method"], "lam");
  EXPECT_EQ(j["width"], 64);
  EXPECT_EQ(j["height"], 48);
  EXPECT_GT(j["scene"]["triangles"].get<int>(), 0);
  EXPECT_EQ(j["scene"]["lights"], 1);
  for (const char* k : {"load", "precompute", "frame_median", "total"}) EXPECT_TRUE(j["timings_ms"].contains(k)) << k;
  EXPECT_EQ(j["timings_ms"]["frames"].size(), 3u);
  std::vector<std::string> passes = j["passes"];
  EXPECT_NE(std::find(passes.begin(), passes.end(), "lam_precompute"), passes.end());
  EXPECT_NE(std::find(passes.begin(), passes.end(), "shade"), passes.end());
  EXPECT_EQ(j["lam"]["views"], 8);
}

TEST(Cli, StatsNeverDoublesTheWorkUnlessAsked) {
  // --stats alone traces once; --compare-brute-force adds the measured brute-force pass.
  fs::path out = tempDir() / "b.exr", stats = tempDir() / "b.json";
  const std::string cmd = "render " + scenePath("boxes.json") + " --method cbrt --light-cells 8 --width 48 --height 32 --out '" +
                          out.string() + "' --stats '" + stats.string() + "'";
  CliRun plain = runPenumbra(cmd);
  ASSERT_EQ(plain.code, 0) << plain.err;
  nlohmann::json j = nlohmann::json::parse(slurp(stats));
  EXPECT_FALSE(j.contains("brute_force"));
  EXPECT_GT(j["rays"]["per_pixel_mean"].get<double>(), 0.0);
  // Shaft culling's count: some of boxes' lit floor, never more than the shaded pixels.
  const int64_t unblocked = j["rays"]["per_light"][0]["unblocked_pixels"].get<int64_t>();
  EXPECT_GT(unblocked, 0);
  EXPECT_LE(unblocked, j["rays"]["shaded_pixels"].get<int64_t>());
  CliRun compared = runPenumbra(cmd + " --compare-brute-force");
  ASSERT_EQ(compared.code, 0) << compared.err;
  j = nlohmann::json::parse(slurp(stats));
  ASSERT_TRUE(j.contains("brute_force"));
  // Brute force traces every cell above the receivers' planes: at least as many as coherence.
  EXPECT_GE(j["brute_force"]["rays_per_pixel_mean"].get<double>(), j["rays"]["per_pixel_mean"].get<double>());
  EXPECT_GT(j["brute_force"]["speedup"].get<double>(), 0.0);
}

TEST(Cli, ViewWithoutDisplayRendersHeadlessAndPrintsThePath) {
  CliRun r = runPenumbra("view " + scenePath("boxes.json") + " --width 64 --height 48 --light-samples 4");
  ASSERT_EQ(r.code, 0) << r.err;
  std::string path = r.out.substr(0, r.out.find('\n'));
  EXPECT_TRUE(fs::exists(path)) << r.out;
}

TEST(Cli, PlanOfAPointLightSceneRunsNoLam) {
  fs::path scene = tempDir() / "point.json";
  std::ofstream(scene) << R"({"models": [{"shape": "plane", "size": [4, 4]},
    {"shape": "box", "size": [1, 1, 1], "translation": [0, 0.5, 0]}],
    "lights": [{"type": "point", "position": [0, 3, 0], "intensity": 5}]})";
  CliRun r = runPenumbra("plan '" + scene.string() + "'");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("shadow map"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("no LAM precompute"), std::string::npos) << r.out;
  fs::path stats = tempDir() / "p.json";
  ASSERT_EQ(runPenumbra("render '" + scene.string() + "' --width 32 --height 24 --out p.png --stats '" + stats.string() + "'").code, 0);
  std::vector<std::string> passes = nlohmann::json::parse(slurp(stats))["passes"];
  EXPECT_EQ(std::find(passes.begin(), passes.end(), "lam_precompute"), passes.end());
  EXPECT_NE(std::find(passes.begin(), passes.end(), "hard_maps"), passes.end());
}

TEST(Cli, ShadowsFalseRunsNoShadowPass) {
  fs::path scene = tempDir() / "noshadow.json";
  std::ofstream(scene) << R"({"models": [{"shape": "plane", "size": [4, 4]}],
    "lights": [{"type": "rect", "position": [0, 3, 0], "direction": [0, -1, 0], "up": [0, 0, -1],
                "size": [1, 1], "shadows": false}]})";
  fs::path stats = tempDir() / "n.json";
  ASSERT_EQ(runPenumbra("render '" + scene.string() + "' --width 32 --height 24 --out n.png --stats '" + stats.string() + "'").code, 0);
  std::vector<std::string> passes = nlohmann::json::parse(slurp(stats))["passes"];
  EXPECT_EQ(passes, (std::vector<std::string>{"gbuffer", "shade"}));
}

// Several lights: --stats lists each light's pass and LAM; --light picks the attenuation
// written; a light index the scene does not have is exit 2 with one line.
TEST(Cli, EveryLightHasItsPassInStatsAndLightPicksTheAttenuation) {
  fs::path stats = tempDir() / "two.json";
  CliRun r = runPenumbra("render " + scenePath("two_lights.json") + " --width 64 --height 48 --light-samples 8 "
                         "--lam-size 128 --out two.png --stats '" + stats.string() + "'");
  ASSERT_EQ(r.code, 0) << r.err;
  nlohmann::json j = nlohmann::json::parse(slurp(stats));
  ASSERT_EQ(j["light_passes"].size(), 2u);
  for (int l = 0; l < 2; ++l) {
    EXPECT_EQ(j["light_passes"][l]["pass"], "lam") << j["light_passes"][l].dump();
    EXPECT_EQ(j["lams"][l]["views"].get<int>(), 8 * static_cast<int>(j["light_faces"][l].size()));
  }
  // Each light's attenuation differs (the shadows fall on different sides).
  CliRun r0 = runPenumbra("render " + scenePath("two_lights.json") +
                          " --width 64 --height 48 --light-samples 8 --lam-size 128 --output attenuation --out a0.exr");
  ASSERT_EQ(r0.code, 0) << r0.err;
  ASSERT_EQ(runPenumbra("render " + scenePath("two_lights.json") +
                        " --width 64 --height 48 --light-samples 8 --lam-size 128 --output attenuation --light 1 --out a1.exr")
                .code,
            0);
  penumbra::Image a0 = penumbra::readExr((tempDir() / "a0.exr").string());
  penumbra::Image a1 = penumbra::readExr((tempDir() / "a1.exr").string());
  const int c0 = a0.channelIndex("Y"), c1 = a1.channelIndex("Y");
  ASSERT_GE(c0, 0);
  ASSERT_GE(c1, 0);
  int differ = 0;
  for (int y = 0; y < 48; ++y)
    for (int x = 0; x < 64; ++x) differ += std::abs(a0.at(x, y, c0) - a1.at(x, y, c1)) > 0.5f;
  EXPECT_GT(differ, 20);
  for (const char* bad : {"--light 2", "--light-mode 2=hard", "--light-mode 1=bogus", "--light-mode x=soft"}) {
    CliRun b = runPenumbra("render " + scenePath("two_lights.json") + " --out bad.png " + bad);
    EXPECT_EQ(b.code, 2) << bad;
    EXPECT_EQ(lineCount(b.err), 1) << b.err;
    EXPECT_NE(b.err.find("--light"), std::string::npos) << b.err;
    EXPECT_FALSE(fs::exists(tempDir() / "bad.png"));
  }
}

// An offline colour EXR of a two-light scene carries Y (light --light's), Y0 and Y1.
TEST(Cli, OfflineStillsCarryOneAttenuationChannelPerLight) {
  CliRun r = runPenumbra("render " + scenePath("two_lights.json") +
                         " --method raytrace --light-cells 4 --width 48 --height 32 --out two.exr --light 1");
  ASSERT_EQ(r.code, 0) << r.err;
  penumbra::Image img = penumbra::readExr((tempDir() / "two.exr").string());
  const int y = img.channelIndex("Y"), y0 = img.channelIndex("Y0"), y1 = img.channelIndex("Y1");
  ASSERT_GE(y, 0);
  ASSERT_GE(y0, 0);
  ASSERT_GE(y1, 0);
  ASSERT_GE(img.channelIndex("rays"), 0);
  int differ = 0;
  for (int j = 0; j < 32; ++j)
    for (int i = 0; i < 48; ++i) {
      EXPECT_EQ(img.at(i, j, y), img.at(i, j, y1));
      differ += img.at(i, j, y0) != img.at(i, j, y1);
    }
  EXPECT_GT(differ, 10);
}

// A 1 mm light: its penumbra is under a pixel, so `hard` gets a shadow map and raytrace and
// cbrt trace one ray per pixel to its centre (they once returned 1 everywhere in their
// attenuation output, a red-team pass, then the map's factor). Their outputs are the same bits,
// one ray per shaded pixel, and the map's hard shadow but at its edges' texels.
TEST(Cli, ATinyLightUnderTheOfflineMethodsIsTracedByOneRayToItsCentre) {
  const fs::path scene = tempDir() / "tiny_light.json";
  std::ofstream(scene) << R"({"models": [{"shape": "plane", "size": [20, 20]},
      {"shape": "box", "size": [0.4, 0.4, 0.4], "translation": [-0.5, 0.2, 0]}],
    "lights": [{"type": "rect", "position": [0, 3, 0], "direction": [0, -1, 0], "up": [0, 0, -1],
                "size": [0.001, 0.001], "intensity": 1e7}],
    "camera": {"position": [2.2, 2.0, 2.8], "target": [0, 0.3, 0], "fov_y_deg": 50}})";
  std::map<std::string, penumbra::Image> att;
  for (const std::string m : {"hard", "raytrace", "cbrt"}) {
    const fs::path stats = tempDir() / ("tiny_" + m + ".json");
    CliRun r = runPenumbra("render '" + scene.string() + "' --method " + m + " --width 96 --height 64 --output attenuation --out tiny_" +
                           m + ".exr --stats '" + stats.string() + "'");
    ASSERT_EQ(r.code, 0) << m << ": " << r.err;
    const nlohmann::json j = nlohmann::json::parse(slurp(stats));
    EXPECT_EQ(j["light_passes"][0]["pass"], m == "hard" ? "shadow map" : "cpu trace") << m;
    if (m != "hard") {
      EXPECT_NE(j["light_passes"][0]["why"].get<std::string>().find("one ray per pixel"), std::string::npos) << m;
      EXPECT_EQ(j["rays"]["per_pixel_max"], 1) << m;
      EXPECT_EQ(j["rays"]["per_light"][0]["cells"], 1) << m;
    }
    att[m] = penumbra::readExr((tempDir() / ("tiny_" + m + ".exr")).string());
  }
  const penumbra::Image& hard = att["hard"];
  const int c = hard.channelIndex("Y");
  ASSERT_GE(c, 0);
  int shadowed = 0;
  for (int y = 0; y < hard.height(); ++y)
    for (int x = 0; x < hard.width(); ++x) shadowed += hard.at(x, y, c) < 0.5f;
  EXPECT_GT(shadowed, 20) << "the box casts no shadow map";
  EXPECT_EQ(att["raytrace"].data(), att["cbrt"].data()) << "the same rays";
  const penumbra::Image& traced = att["raytrace"];
  ASSERT_EQ(traced.data().size(), hard.data().size());
  int differ = 0;
  for (int y = 0; y < hard.height(); ++y)
    for (int x = 0; x < hard.width(); ++x) differ += std::abs(traced.at(x, y, c) - hard.at(x, y, c)) > 0.5f;
  EXPECT_LE(differ, shadowed / 10) << "the traced hard shadow is not the map's";
}
