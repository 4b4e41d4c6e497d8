// The previewer in a real window (a private Xvfb server, llvmpipe), driven by synthetic keys
// and mouse motion: panels and shadows on screen, camera and light controls, precompute only
// where settings change, settings persistence, errors in the window, screenshots, stills.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <thread>

#include "core/image_io.h"
#include "core/math.h"
#include "x_session.h"

namespace fs = std::filesystem;
using penumbra::Image;
using penumbra::test::Viewer;
using penumbra::test::XSession;
using Json = nlohmann::json;

namespace {

std::string scene(const std::string& name) { return std::string(PENUMBRA_SOURCE_DIR) + "/scenes/" + name; }

// Small and quick on llvmpipe: an 800 x 600 window, N = 16.
const std::string kSmall = "--width 800 --height 600 --set light-samples=16";
const int kPanelBg[3] = {15, 15, 15};  // ImGui's dark style, opaque (ui/imgui_backend.cpp)

// How long a window test waits for the LAM (seconds): a budget, not a speed claim. Alone the
// small window's LAM completes in a few seconds, but under `ctest -j2` the quick-bench test's
// bench child can hold both cores for minutes (a 40 s wait once ran out that way).
constexpr double kLamWaitS = 120;
bool lamComplete(const Json& j) { return j.contains("lam") && j["lam"].is_object() && j["lam"].value("complete", false); }

glm::vec3 vec(const Json& v) { return {v[0].get<float>(), v[1].get<float>(), v[2].get<float>()}; }

void sleepS(double s) { std::this_thread::sleep_for(std::chrono::duration<double>(s)); }

// Left drag in the 3-D view (right of the panels), in steps so several frames see motion.
void orbitDrag(const Viewer& v) {
  v.xdo("mousemove --window %W 600 450");
  v.xdo("mousedown 1");
  for (int i = 1; i <= 4; ++i) {
    v.xdo("mousemove --window %W " + std::to_string(600 + 25 * i) + " " + std::to_string(450 - 5 * i));
    sleepS(0.05);
  }
  v.xdo("mouseup 1");
}

class WindowTest : public ::testing::Test {
 protected:
  void SetUp() override {
    // Reported as skipped (ctest: "Skipped"), never passed silently.
    if (const std::string missing = penumbra::test::missingWindowTools(); !missing.empty())
      GTEST_SKIP() << "window test skipped: not installed: " << missing;
    x_ = std::make_unique<XSession>();
    ASSERT_TRUE(x_->ok()) << "Xvfb did not start";
  }
  std::unique_ptr<XSession> x_;
};

}  // namespace

TEST_F(WindowTest, PanelsAndTheShadowedSceneAreOnScreen) {
  Viewer v(*x_, scene("boxes.json"), kSmall);
  ASSERT_TRUE(v.hasWindow());
  ASSERT_TRUE(v.waitFor(lamComplete, kLamWaitS));
  ASSERT_TRUE(v.waitFrames(3, 20));
  Image img = v.screenshot("panels");
  ASSERT_EQ(img.width(), 800);
  ASSERT_EQ(img.height(), 600);
  // The left panel: mostly its flat background; the 3-D view beside it: hardly any of it.
  EXPECT_GT(penumbra::test::fractionNear(img, 12, 30, 340, 580, kPanelBg, 3), 0.25);
  EXPECT_LT(penumbra::test::fractionNear(img, 450, 300, 790, 590, kPanelBg, 3), 0.02);
  // The box's shadow: a dark patch on the lit ground (boxes.json's camera, 800 x 600).
  double shadow = penumbra::test::meanOver(img, 410, 345, 440, 375);
  double lit = penumbra::test::meanOver(img, 630, 430, 680, 470);
  EXPECT_LT(shadow, 0.25) << "shadow " << shadow;
  EXPECT_GT(lit, 0.5) << "lit " << lit;
  // H hides the panels: the scene shows where they were.
  v.xdo("key h");
  ASSERT_TRUE(v.waitFor([](const Json& j) { return !j["settings"]["panels"].get<bool>(); }, 10));
  ASSERT_TRUE(v.waitFrames(3, 20));
  Image hidden = v.screenshot("hidden");
  EXPECT_LT(penumbra::test::fractionNear(hidden, 12, 30, 340, 580, kPanelBg, 3), 0.02);
  EXPECT_EQ(v.quit(), 0);
}

TEST_F(WindowTest, DragAndKeysMoveTheCamera) {
  Viewer v(*x_, scene("boxes.json"), kSmall);
  ASSERT_TRUE(v.hasWindow());
  ASSERT_TRUE(v.waitFor(lamComplete, kLamWaitS));
  ASSERT_TRUE(v.waitFrames(3, 20));
  const Json c0 = v.stats()["camera"];
  Image before = v.screenshot("before");

  orbitDrag(v);  // orbit: the position moves, the target and the distance stay
  ASSERT_TRUE(v.sync());
  const Json c1 = v.stats()["camera"];
  EXPECT_NE(c1["position"], c0["position"]);
  EXPECT_EQ(c1["target"], c0["target"]);
  EXPECT_NEAR(glm::length(vec(c1["position"]) - vec(c1["target"])),
              glm::length(vec(c0["position"]) - vec(c0["target"])), 1e-3);

  v.xdo("keydown w");  // walk: position and target move together
  sleepS(0.6);
  v.xdo("keyup w");
  ASSERT_TRUE(v.sync());
  const Json c2 = v.stats()["camera"];
  EXPECT_GT(glm::length(vec(c2["target"]) - vec(c1["target"])), 0.01);

  v.xdo("mousemove --window %W 600 450");  // right drag: look around, the position stays
  v.xdo("mousedown 3");
  v.xdo("mousemove --window %W 660 450");
  sleepS(0.1);
  v.xdo("mousemove --window %W 700 440");
  v.xdo("mouseup 3");
  ASSERT_TRUE(v.sync());
  EXPECT_NE(v.stats()["camera"]["target"], c2["target"]);
  EXPECT_EQ(v.stats()["camera"]["position"], c2["position"]);

  ASSERT_TRUE(v.waitFrames(5, 20));
  Image after = v.screenshot("after");
  EXPECT_GT(penumbra::test::meanDifference(before, after), 0.01);

  v.xdo("key r");  // reset: back to the scene's camera
  ASSERT_TRUE(v.waitFor([&](const Json& j) { return j["camera"] == c0; }, 10));
  EXPECT_EQ(v.quit(), 0);
}

TEST_F(WindowTest, MovingTheCameraRunsNoPrecomputeChangingNAndTheLightDo) {
  Viewer v(*x_, scene("boxes.json"), kSmall);
  ASSERT_TRUE(v.hasWindow());
  ASSERT_TRUE(v.waitFor(lamComplete, kLamWaitS));
  const int starts = v.stats()["precompute_starts"].get<int>();
  EXPECT_EQ(starts, 1);
  const Json c0 = v.stats()["camera"];

  orbitDrag(v);
  v.xdo("keydown d");
  sleepS(0.4);
  v.xdo("keyup d");
  ASSERT_TRUE(v.sync());
  EXPECT_NE(v.stats()["camera"]["target"], c0["target"]);
  ASSERT_TRUE(v.waitFrames(5, 20));
  EXPECT_EQ(v.stats()["precompute_starts"].get<int>(), starts) << "a camera move re-ran the precompute";
  EXPECT_TRUE(lamComplete(v.stats()));

  v.xdo("key bracketright");  // N x 2
  ASSERT_TRUE(v.waitFor([](const Json& j) { return j["settings"]["light-samples"] == 32; }, 10));
  ASSERT_TRUE(v.waitFor(lamComplete, kLamWaitS));
  EXPECT_EQ(v.stats()["precompute_starts"].get<int>(), starts + 1);

  ASSERT_TRUE(v.sync());
  const Json l0 = v.stats()["light"];  // hold L and drag: the light moves in its plane
  const Json cBefore = v.stats()["camera"];
  v.xdo("mousemove --window %W 600 450");
  v.xdo("keydown l");
  v.xdo("mousedown 1");
  v.xdo("mousemove --window %W 650 450");
  sleepS(0.1);
  v.xdo("mousemove --window %W 700 450");
  v.xdo("mouseup 1");
  v.xdo("keyup l");
  ASSERT_TRUE(v.sync());
  const Json l1 = v.stats()["light"];
  EXPECT_NE(l1["position"], l0["position"]);
  EXPECT_NEAR(vec(l1["position"]).y, vec(l0["position"]).y, 1e-4) << "left the light's (horizontal) plane";
  EXPECT_EQ(v.stats()["camera"], cBefore) << "the camera moved with the light";
  ASSERT_TRUE(v.waitFor(lamComplete, kLamWaitS));
  EXPECT_GE(v.stats()["precompute_starts"].get<int>(), starts + 2);
  EXPECT_EQ(v.quit(), 0);
}

// Moving, the engine is drawn at its levels of detail (under half a pixel off), and at rest in
// full again (Renderer::setGeometryDetail).
TEST_F(WindowTest, WalkingThroughTheEngineDrawsFewerTrianglesAndAtRestAllOfThem) {
  Viewer v(*x_, scene("default.json"), "--width 800 --height 600 --set light-samples=4 --set lam-size=128");
  ASSERT_TRUE(v.hasWindow());
  ASSERT_TRUE(v.waitFor(lamComplete, kLamWaitS));
  ASSERT_TRUE(v.waitFrames(3, 20));
  const size_t all = v.stats()["triangles"].get<size_t>();
  EXPECT_GT(all, 100000u);
  EXPECT_EQ(v.stats()["triangles_drawn"].get<size_t>(), all) << "at rest: every triangle";
  v.xdo("keydown s");  // walk back: every frame moves
  const bool fewer = v.waitFor([&](const Json& j) { return j["triangles_drawn"].get<size_t>() < all * 3 / 4; }, 20);
  v.xdo("keyup s");
  EXPECT_TRUE(fewer) << "moving drew " << v.stats()["triangles_drawn"] << " of " << all;
  EXPECT_TRUE(v.waitFor([&](const Json& j) { return j["triangles_drawn"].get<size_t>() == all; }, 20))
      << "at rest again: " << v.stats()["triangles_drawn"];
  EXPECT_EQ(v.quit(), 0);
}

// The room: the previewer builds the ceiling panel's five hemicube faces and walks through the
// room with its soft shadows, no precompute re-run by the walk.
TEST_F(WindowTest, TheRoomBuildsItsFacesAndWalksWithoutAPrecompute) {
  Viewer v(*x_, scene("room.json"), kSmall);
  ASSERT_TRUE(v.hasWindow());
  ASSERT_TRUE(v.waitFor(lamComplete, 90));
  const Json lam = v.stats()["lam"];
  EXPECT_EQ(lam["views_total"].get<int>(), 5 * 16) << lam.dump();
  const int starts = v.stats()["precompute_starts"].get<int>();
  ASSERT_TRUE(v.waitFrames(3, 20));
  Image before = v.screenshot("room_before");
  v.xdo("keydown w");
  sleepS(0.5);
  v.xdo("keyup w");
  ASSERT_TRUE(v.sync());
  ASSERT_TRUE(v.waitFrames(5, 30));
  Image after = v.screenshot("room_after");
  EXPECT_GT(penumbra::test::meanDifference(before, after), 0.005);
  EXPECT_EQ(v.stats()["precompute_starts"].get<int>(), starts) << "walking re-ran the precompute";
  EXPECT_EQ(v.quit(), 0);
}

TEST_F(WindowTest, SettingsPersistAcrossRunsAndFlagsOverrideThem) {
  const std::string config = x_->dir() + "/persist";
  {
    Viewer v(*x_, scene("boxes.json"), "--width 640 --height 480 --set light-samples=8 --set exposure=2", config);
    ASSERT_TRUE(v.hasWindow());
    ASSERT_TRUE(v.waitFrames(2, 20));
    EXPECT_EQ(v.quit(), 0);
  }
  ASSERT_TRUE(fs::exists(config + "/penumbra/settings.json"));
  {
    Viewer v(*x_, scene("boxes.json"), "", config);
    ASSERT_TRUE(v.hasWindow());
    ASSERT_TRUE(v.waitFrames(1, 20));
    Json s = v.stats()["settings"];
    EXPECT_EQ(s["light-samples"], 8);
    EXPECT_EQ(s["exposure"], 2.0);
    EXPECT_EQ(v.stats()["window"], Json::array({640, 480}));
    EXPECT_EQ(v.quit(), 0);
  }
  {
    Viewer v(*x_, scene("boxes.json"), "--light-samples 4", config);
    ASSERT_TRUE(v.hasWindow());
    ASSERT_TRUE(v.waitFrames(1, 20));
    EXPECT_EQ(v.stats()["settings"]["light-samples"], 4);
    EXPECT_EQ(v.quit(), 0);
  }
}

TEST_F(WindowTest, ABadSceneShowsItsErrorAndTheViewerKeepsRunning) {
  const std::string bad = x_->dir() + "/broken.json";
  std::ofstream(bad) << "{ \"models\": [ nope";
  Viewer v(*x_, scene("boxes.json"), kSmall);
  ASSERT_TRUE(v.hasWindow());
  ASSERT_TRUE(v.waitFor(lamComplete, kLamWaitS));  // short frames from here: no key is held through a long one
  Json rect = v.stats()["widgets"]["scene path"];
  ASSERT_TRUE(rect.is_array());
  const int cx = static_cast<int>(rect[0].get<float>() + rect[2].get<float>() / 2);
  const int cy = static_cast<int>(rect[1].get<float>() + rect[3].get<float>() / 2);
  v.xdo("mousemove --window %W " + std::to_string(cx) + " " + std::to_string(cy));
  v.xdo("click 1");
  sleepS(0.3);
  // ImGui 1.86 samples key state once a frame (no event queue before 1.87): hold keys across
  // frames, counted by the stats file (a loaded machine's frame may outlast any fixed sleep).
  v.xdo("keydown ctrl");
  v.xdo("keydown a");
  ASSERT_TRUE(v.waitFrames(2, 10));
  v.xdo("keyup a");
  v.xdo("keyup ctrl");
  v.xdo("type --delay 20 '" + bad + "'");
  v.xdo("keydown Return");
  ASSERT_TRUE(v.waitFrames(2, 10));
  v.xdo("keyup Return");
  ASSERT_TRUE(v.waitFor([](const Json& j) { return !j["load_error"].get<std::string>().empty(); }, 15));
  Json s = v.stats();
  EXPECT_NE(s["load_error"].get<std::string>().find("broken.json"), std::string::npos) << s["load_error"];
  EXPECT_NE(s["scene"].get<std::string>().find("boxes.json"), std::string::npos);  // the old scene stays
  EXPECT_TRUE(v.waitFrames(3, 20)) << "the window stopped drawing";
  v.xdo("mousemove --window %W 780 580");
  EXPECT_EQ(v.quit(), 0);
}

TEST_F(WindowTest, F12WritesAPngAndAnExrNextToTheConfiguredFolder) {
  const std::string shots = x_->dir() + "/shots";
  Viewer v(*x_, scene("boxes.json"), kSmall + " --set screenshot-dir=" + shots);
  ASSERT_TRUE(v.hasWindow());
  ASSERT_TRUE(v.waitFor(lamComplete, kLamWaitS));
  v.xdo("key F12");
  ASSERT_TRUE(v.waitFor([](const Json& j) { return j["screenshots"].size() == 1; }, 10));
  std::string png = v.stats()["screenshots"][0];
  EXPECT_EQ(fs::path(png).parent_path(), fs::path(shots));
  ASSERT_TRUE(fs::exists(png));
  std::string exr = png.substr(0, png.size() - 4) + ".exr";
  ASSERT_TRUE(fs::exists(exr));
  Image p = penumbra::readPng(png);
  EXPECT_EQ(p.width(), 800);
  Image e = penumbra::readExr(exr);
  EXPECT_GE(e.channelIndex("Y"), 0) << "the EXR carries ATT";
  EXPECT_NE(v.stats()["message"].get<std::string>().find(png), std::string::npos);  // shown in the window
  EXPECT_EQ(v.quit(), 0);
}

// Moving at a reduced resolution, the view is presented at its own size and the copy to the
// window scales it up (Viewer::present): what the window shows is the reduced frame's colour,
// sRGB-encoded and bilinearly filtered up to the window. F12 during a drag saves both: the PNG
// is the window as shown, the EXR the frame as rendered.
TEST_F(WindowTest, MovingAtAReducedResolutionTheWindowShowsThatFrameScaledUp) {
  const std::string shots = x_->dir() + "/moving";
  Viewer v(*x_, scene("boxes.json"), kSmall + " --set render-scale=0.5 --set screenshot-dir=" + shots);
  ASSERT_TRUE(v.hasWindow());
  ASSERT_TRUE(v.waitFor(lamComplete, kLamWaitS));
  v.xdo("mousemove --window %W 600 450");
  v.xdo("mousedown 1");
  v.xdo("mousemove --window %W 620 446");
  sleepS(0.05);
  v.xdo("mousemove --window %W 640 442 key F12");  // the key in the same frame as motion
  sleepS(0.05);
  v.xdo("mousemove --window %W 660 438");
  v.xdo("mouseup 1");
  ASSERT_TRUE(v.waitFor([](const Json& j) { return j["screenshots"].size() == 1; }, 20));
  const std::string png = v.stats()["screenshots"][0];
  const Image shown = penumbra::readPng(png);
  const Image frame = penumbra::readExr(png.substr(0, png.size() - 4) + ".exr");
  EXPECT_EQ(v.quit(), 0);
  ASSERT_EQ(shown.width(), 800);
  ASSERT_EQ(shown.height(), 600);
  ASSERT_LE(frame.width(), 400) << "the frame was not at the reduced resolution";
  ASSERT_LE(frame.height(), 300);
  const int rgb[3] = {frame.channelIndex("R"), frame.channelIndex("G"), frame.channelIndex("B")};
  ASSERT_TRUE(rgb[0] >= 0 && rgb[1] >= 0 && rgb[2] >= 0);
  // The frame as the window should show it: exposure 1 over a black background, sRGB, then
  // filtered bilinearly at each window pixel's centre (clamped at the edges), as GL's blit.
  auto encoded = [&](int x, int y, int c) {
    x = std::clamp(x, 0, frame.width() - 1);
    y = std::clamp(y, 0, frame.height() - 1);
    return penumbra::linearToSrgb(std::clamp(frame.at(x, y, rgb[c]), 0.0f, 1.0f));
  };
  double sum = 0.0, spread = 0.0;
  Image expected(shown.width(), shown.height(), {"R", "G", "B"});
  const double sx = double(frame.width()) / shown.width(), sy = double(frame.height()) / shown.height();
  for (int y = 0; y < shown.height(); ++y)
    for (int x = 0; x < shown.width(); ++x) {
      const double u = (x + 0.5) * sx - 0.5, w = (y + 0.5) * sy - 0.5;
      const int x0 = static_cast<int>(std::floor(u)), y0 = static_cast<int>(std::floor(w));
      const double fx = u - x0, fy = w - y0;
      for (int c = 0; c < 3; ++c) {
        const double want = (1 - fy) * ((1 - fx) * encoded(x0, y0, c) + fx * encoded(x0 + 1, y0, c)) +
                            fy * ((1 - fx) * encoded(x0, y0 + 1, c) + fx * encoded(x0 + 1, y0 + 1, c));
        expected.at(x, y, c) = static_cast<float>(want);
        sum += std::abs(shown.at(x, y, c) - want);
        spread += std::abs(shown.at(x, y, c) - 0.5);
      }
    }
  const double mean = sum / (3.0 * shown.width() * shown.height());
  std::printf("[window] moving at %d x %d: window against the frame scaled up, mean |difference| %.5f\n",
              frame.width(), frame.height(), mean);
  // Measured on llvmpipe: 0.0007 (8-bit rounding); the full-size present, which filters before
  // the sRGB curve, 0.0013. The frame one pixel off gives 0.0024, unscaled 0.18, flipped 0.59.
  constexpr double kBound = 0.0016;
  EXPECT_LT(mean, kBound);
  if (mean >= kBound) {  // diagnostics: the window as shown and as expected, side by side
    const fs::path dir = fs::temp_directory_path() / "penumbra-test-diagnostics";  // as the render tests'
    fs::create_directories(dir);
    fs::copy_file(png, dir / "window_moving_shown.png", fs::copy_options::overwrite_existing);
    penumbra::writePng((dir / "window_moving_expected.png").string(), expected, penumbra::PngEncoding::kDisplayColor);
    ADD_FAILURE() << "wrote " << (dir / "window_moving_shown.png") << " and " << (dir / "window_moving_expected.png");
  }
  EXPECT_GT(spread / (3.0 * shown.width() * shown.height()), 0.1) << "a flat image";
}

TEST_F(WindowTest, AStillCancelsRendersAndMatchesTheInteractiveImage) {
  // First a slow still (4096 Embree rays per pixel), cancelled; then a quick cbrt one.
  Viewer v(*x_, scene("boxes.json"), kSmall + " --set still-method=raytrace --set light-cells=64");
  ASSERT_TRUE(v.hasWindow());
  ASSERT_TRUE(v.waitFor(lamComplete, kLamWaitS));
  v.xdo("key space");
  ASSERT_TRUE(v.waitFor([](const Json& j) { return j["still"]["running"].get<bool>(); }, 10));
  v.xdo("key space");
  ASSERT_TRUE(v.waitFor([](const Json& j) { return !j["still"]["running"].get<bool>(); }, 10)) << "cancel ignored";
  EXPECT_FALSE(v.stats()["still"]["available"].get<bool>());
  EXPECT_NE(v.stats()["message"].get<std::string>().find("cancelled"), std::string::npos);
  EXPECT_EQ(v.quit(), 0);

  Viewer w(*x_, scene("boxes.json"), kSmall + " --set still-method=cbrt --set light-cells=8 --set view=error");
  ASSERT_TRUE(w.hasWindow());
  ASSERT_TRUE(w.waitFor(lamComplete, kLamWaitS));
  w.xdo("key space");
  ASSERT_TRUE(w.waitFor([](const Json& j) { return j["still"]["available"].get<bool>(); }, 50));
  ASSERT_TRUE(w.waitFor([](const Json& j) { return j["still"]["error_valid"].get<bool>(); }, 10));
  Json s = w.stats()["still"];
  EXPECT_TRUE(s["at_this_view"].get<bool>());
  // LAM N = 16 against cbrt K = 8 (both estimates of the same ATT, from different light
  // samples): they agree outside the penumbrae and differ by sampling noise inside them, about
  // a tenth of the boxes' covered pixels. Measured on llvmpipe (800 x 600): mean 0.0028, max
  // 0.156. The bound 0.01 leaves 3.5x for other drivers, while a shadow missing from either
  // image costs about 0.04 (the still's umbrae alone are 4% of the pixels) and an all-dark
  // image about 0.9 (measured below on the still); the floors fail if the two images compared
  // were the same (identical, or both black): their sample sets differ, so they cannot agree
  // everywhere, and a single light sample's step in cbrt K = 8 is 1/64.
  const double errorMean = s["error_mean"].get<double>(), errorMax = s["error_max"].get<double>();
  EXPECT_LT(errorMean, 0.01) << "LAM N=16 against cbrt K=8";
  EXPECT_GT(errorMean, 1e-4) << "the interactive image and the still agree everywhere: the same image compared?";
  EXPECT_GE(errorMax, 1.0 / 64.0);
  w.xdo("key F9");  // save it: EXR with colour, ATT and rays, and a PNG beside it
  ASSERT_TRUE(w.waitFor([](const Json& j) { return j["stills_saved"].size() == 1; }, 15));
  const std::string exr = w.stats()["stills_saved"][0];
  ASSERT_TRUE(fs::exists(exr));
  EXPECT_TRUE(fs::exists(exr.substr(0, exr.size() - 4) + ".png"));
  Image still = penumbra::readExr(exr);
  EXPECT_EQ(still.width(), 800);
  EXPECT_GE(still.channelIndex("Y"), 0);
  EXPECT_GE(still.channelIndex("rays"), 0);
  EXPECT_EQ(w.quit(), 0);

  // The same comparison computed here, independently of the viewer: `penumbra render` of the
  // interactive method (LAM, N = 16, the same view and size) against the saved still's ATT,
  // which must itself be a shadowed scene: mostly lit floor, dark umbrae and soft penumbrae
  // (measured: 84%, 4.3% and 10% of the covered pixels), not black, white or binary. The
  // headless LAM and the window's are the same pixels (measured: the same mean to 5 digits),
  // so the viewer's mean must match this one; 10% allows for a driver that rounds differently.
  const std::string lamExr = x_->dir() + "/lam16.exr";
  const std::string render = "'" PENUMBRA_BINARY_DIR "/penumbra' render '" + scene("boxes.json") +
                             "' --width 800 --height 600 --method lam --light-samples 16 --output attenuation --out '" +
                             lamExr + "' >/dev/null 2>&1";
  ASSERT_EQ(std::system(render.c_str()), 0) << render;
  Image lam = penumbra::readExr(lamExr);
  ASSERT_EQ(lam.width(), still.width());
  ASSERT_EQ(lam.height(), still.height());
  const int ly = lam.channelIndex("Y"), la = lam.channelIndex("A");
  const int sy = still.channelIndex("Y"), sa = still.channelIndex("A");
  ASSERT_TRUE(ly >= 0 && la >= 0 && sy >= 0 && sa >= 0);
  double sum = 0.0, worst = 0.0;
  int both = 0, stillLit = 0, stillDark = 0, stillPenumbra = 0;
  for (int y = 0; y < still.height(); ++y)
    for (int x = 0; x < still.width(); ++x) {
      if (lam.at(x, y, la) <= 0.0f || still.at(x, y, sa) <= 0.0f) continue;
      ++both;
      const float v = still.at(x, y, sy);
      const double e = std::abs(double(lam.at(x, y, ly)) - v);
      sum += e;
      worst = std::max(worst, e);
      stillLit += v == 1.0f;
      stillDark += v < 0.05f;
      stillPenumbra += v > 0.05f && v < 0.95f;
    }
  const double mine = both ? sum / both : 0.0;
  std::printf("[window] still error: viewer mean %.5f max %.4f; headless lam vs still: mean %.5f max %.4f over %d px; "
              "still lit %d, dark %d, penumbra %d\n",
              errorMean, errorMax, mine, worst, both, stillLit, stillDark, stillPenumbra);
  EXPECT_GT(both, 800 * 600 / 2);
  EXPECT_GT(stillLit, both / 2) << "the still is not a lit scene";
  EXPECT_GT(stillDark, both / 100) << "the still has no umbra";
  EXPECT_GT(stillPenumbra, both / 50) << "the still has no penumbra";
  EXPECT_NEAR(errorMean, mine, 0.1 * mine + 1e-5) << "the viewer's error is not |LAM - still|";
}

TEST_F(WindowTest, TheWindowResizesAndTheViewFollows) {
  Viewer v(*x_, scene("boxes.json"), kSmall);
  ASSERT_TRUE(v.hasWindow());
  ASSERT_TRUE(v.waitFrames(2, 20));
  v.xdo("windowsize --sync %W 640 400");
  ASSERT_TRUE(v.waitFor([](const Json& j) { return j["window"] == Json::array({640, 400}); }, 15));
  ASSERT_TRUE(v.waitFor([](const Json& j) { return j["render"] == Json::array({640, 400}); }, 15));
  Image img = v.screenshot("resized");
  EXPECT_EQ(img.width(), 640);
  EXPECT_EQ(img.height(), 400);
  EXPECT_EQ(v.quit(), 0);
}

TEST_F(WindowTest, TheQuickBenchRunsInTheBackgroundAndFillsTheTable) {
  Viewer v(*x_, scene("boxes.json"), kSmall);
  ASSERT_TRUE(v.hasWindow());
  ASSERT_TRUE(v.waitFrames(2, 20));
  v.xdo("key b");
  ASSERT_TRUE(v.waitFor([](const Json& j) { return j["bench"]["running"].get<bool>(); }, 10));
  const int frames = v.stats()["frames"];
  // The quick bench times every run five times, interleaved (README, Benchmarks): 35-45 s on
  // an idle 2-core VM, so the wait allows for a loaded one.
  ASSERT_TRUE(v.waitFor([](const Json& j) { return !j["bench"]["running"].get<bool>(); }, 150));
  Json b = v.stats()["bench"];
  EXPECT_GT(b["rows"].get<int>(), 3) << b["status"];
  EXPECT_NE(b["status"].get<std::string>().find("bench done"), std::string::npos) << b["status"];
  EXPECT_GT(v.stats()["frames"].get<int>(), frames + 10) << "the window froze while the bench ran";
  EXPECT_EQ(v.quit(), 0);
}

TEST(ViewCommand, BadSetExitsTwoWithOneLine) {
  for (const std::string arg : {"nope=1", "light-samples=0", "method=cbrt", "lam-size=abc", "bias"}) {
    const std::string err = (fs::temp_directory_path() / "penumbra_ui_set_err.txt").string();
    const std::string cmd = "env -u DISPLAY XDG_CONFIG_HOME=/nonexistent '" PENUMBRA_BINARY_DIR "/penumbra' view '" +
                            scene("boxes.json") + "' --set " + arg + " >/dev/null 2>'" + err + "'";
    int status = std::system(cmd.c_str());
    ASSERT_TRUE(WIFEXITED(status));
    EXPECT_EQ(WEXITSTATUS(status), 2) << arg;
    std::ifstream in(err);
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 1) << text;
    EXPECT_NE(text.find("--set " + arg), std::string::npos) << text;
  }
}
