// Numerical stability of every method through the renderer (the CPU tracers from the G-buffer
// as `penumbra render` runs them): the cube on a ground 10,000x its size and 10 to 100 km from
// the origin gives the image it gives near the origin on a small ground, and an unoccluded
// plane far out stays exactly lit.
#include <gtest/gtest.h>

#include <sstream>

#include "../raytrace/test_scenes.h"
#include "hard_cases_common.h"
#include "scene/scene_file.h"

namespace penumbra::test {
namespace {

constexpr int kW = 160, kH = 120;
using shadow::Method;

scene::Scene cubeScene(double ground, const glm::dvec3& offset) {
  return scene::parseSceneFile(raytrace::testing::cubeOnGroundJson(ground, offset), "stability.json");
}

shadow::ShadowSettings settings(Method m) {
  shadow::ShadowSettings s = hc::settingsFor(m);
  s.lightSamples = 64;
  s.lightCells = 16;
  return s;
}

// Every method's image of the hard scene against its own image of the easy one, and the GPU
// soft methods against raytrace on the hard scene.
void expectStable(const std::string& name, const scene::Scene& hard, const scene::Scene& easy) {
  hc::Frame ref = hc::renderAny(hard, settings(Method::kRaytrace), kW, kH);
  // cbrt shares raytrace's receivers and offsets (tests/raytrace/stability_test.cpp holds it).
  for (Method m : {Method::kLam, Method::kAccum, Method::kHard, Method::kPcss, Method::kRaytrace}) {
    hc::Frame a = m == Method::kRaytrace ? ref : hc::renderAny(hard, settings(m), kW, kH);
    hc::Frame b = hc::renderAny(easy, settings(m), kW, kH);
    std::string why;
    EXPECT_EQ(hc::countInvalid(a.att, &why), 0) << why;
    hc::Diff d = hc::diffImages(a.att, b.att);
    const double limit = m == Method::kRaytrace ? 0.003 : 0.005;
    std::ostringstream line;
    line << name << " " << hc::name(m) << ": mean |diff| against the easy scene " << d.mean << " over " << d.pixels
         << " px";
    if (m == Method::kLam || m == Method::kAccum) line << "; against raytrace " << hc::diffImages(a.att, ref.att).mean;
    hc::report("stability", line.str());
    EXPECT_GT(d.pixels, kW * kH / 2);
    EXPECT_LE(d.mean, limit) << name << " " << hc::name(m) << hc::diagnose("stability_" + name + "_" + hc::name(m), a.att, b.att);
    if (m == Method::kLam || m == Method::kAccum) {
      EXPECT_LE(hc::diffImages(a.att, ref.att).mean, 0.02) << name << " " << hc::name(m);
    }
  }
}

TEST(StabilityRender, SmallDetailOnABigGround) {
  const scene::Scene easy = cubeScene(10.0, glm::dvec3(0.0));
  for (double ground : {1e4}) expectStable("ground" + std::to_string(int(ground)), cubeScene(ground, {}), easy);
}

// A 1 cm die on a 10 km ground (10^6 its size) and on a 10 cm one: every method shadows it
// alike. The plan's planar test once allowed 1e-5 of the scene's size (14 cm here), so the
// die counted as a flat receiver, nothing cast, and every method drew it unshadowed.
TEST(StabilityRender, ADieOnABigGroundCastsItsShadow) {
  const scene::Scene easy = scene::parseSceneFile(raytrace::testing::cubeOnGroundJson(0.1, {}, 0.01), "die.json");
  const scene::Scene hard = scene::parseSceneFile(raytrace::testing::cubeOnGroundJson(1e4, {}, 0.01), "die.json");
  expectStable("die", hard, easy);
}

// A light 27 degrees off vertical: the sample views' window sees floor behind the shadow
// region, beyond the views' far plane. There the map holds nothing and the floor is lit; the
// accumulation's vote once compared a negative depth threshold with the cleared map and shadowed
// a band of it (mean |diff| 0.0015 against raytrace, max 1, at 320 x 180; a red-team pass).
TEST(StabilityRender, FloorBeyondTheViewsFarPlaneIsLit) {
  const scene::Scene s = scene::parseSceneFile(R"({"models": [{"shape": "plane", "size": [10, 10]},
      {"shape": "box", "size": [0.3, 0.3, 0.3], "translation": [0, 0.15, 0]}],
    "lights": [{"type": "rect", "position": [-2, 4, 0], "direction": [0.4472, -0.8944, 0], "up": [0, 0, -1],
                "size": [0.3, 0.3]}],
    "camera": {"position": [1.5, 1.5, 2.5], "target": [1, 0, 0], "fov_y_deg": 45}})",
                                               "tilted.json");
  const hc::Frame ref = hc::renderAny(s, settings(Method::kRaytrace), 320, 180);
  for (Method m : {Method::kAccum, Method::kLam}) {
    const hc::Frame f = hc::renderAny(s, settings(m), 320, 180);
    // Where raytrace sees the whole light (the lit floor), no method may see under half of it.
    const hc::Diff lit = hc::diffImages(f.att, ref.att, [&](int x, int y) { return ref.att.at(x, y, 0) == 1.0f; });
    const hc::Diff all = hc::diffImages(f.att, ref.att);
    hc::report("stability", std::string("tilted light, ") + hc::name(m) + ": mean |diff| against raytrace " +
                                std::to_string(all.mean) + ", lit floor pixels under 0.5: " + std::to_string(lit.over));
    EXPECT_GT(lit.pixels, 320 * 180 / 3);
    EXPECT_EQ(lit.over, 0) << hc::name(m) << hc::diagnose(std::string("tilted_") + hc::name(m), f.att, ref.att);
    EXPECT_LE(all.mean, 3e-4) << hc::name(m);
  }
}

// A panel standing on the floor, a third of it below the floor's plane, lights a box 1 m
// away. The floor hides that third from everything above it; when the region's one-side test
// looked at the light's centre only, the floor was left out of the light's views and `lam`
// and `accum` saw the whole panel (ATT 0.0085 and 0.0039 off raytrace on average; now about
// 0.001).
TEST(StabilityRender, ALightThroughTheFloorIsHiddenByIt) {
  const scene::Scene s = scene::parseSceneFile(R"({"models": [{"shape": "plane", "size": [8, 8]},
      {"shape": "box", "size": [0.4, 0.4, 0.4], "translation": [1.2, 0.2, 0]}],
    "lights": [{"type": "rect", "position": [0, 0.1, 0], "direction": [1, 0, 0], "up": [0, 1, 0],
                "size": [0.6, 0.6]}],
    "camera": {"position": [-0.5, 1.6, 2.5], "target": [1.5, 0.2, 0], "fov_y_deg": 50}})",
                                               "through.json");
  const hc::Frame ref = hc::renderAny(s, settings(Method::kRaytrace), 320, 180);
  for (Method m : {Method::kAccum, Method::kLam}) {
    const hc::Frame f = hc::renderAny(s, settings(m), 320, 180);
    const hc::Diff all = hc::diffImages(f.att, ref.att);
    hc::report("stability", std::string("light through the floor, ") + hc::name(m) + ": mean |diff| against raytrace " +
                                std::to_string(all.mean));
    EXPECT_LE(all.mean, 0.002) << hc::name(m) << hc::diagnose(std::string("through_") + hc::name(m), f.att, ref.att);
  }
}

// A 0.5 m trench under a 1 m gap between two ground quads, lit through the gap from above and
// the side, and a 0.2 m one lit by a panel 0.3 m over the ground, grazing: the quads shade part
// of the trench floor the camera sees. With 50 km quads, 1e-5 of their size (1.1 m) once
// counted the deep trench as in their plane ("nothing casts": every method, raytrace
// included, lit it all, 18% of the pixels off by up to 1) and the low panel as in it too (the
// quads cast as a whole, the views spanned 100 km, and lam lit the trench: 74% off). Each
// method's image with 50 km quads is its image with 1 km ones.
TEST(StabilityRender, ATrenchUnderAHugeGroundIsShadowed) {
  struct Case {
    const char* name;
    float depth;
    const char* light;
  };
  const Case cases[] = {
      {"light above", 0.5f, R"("position": [2.5, 3, 0], "direction": [0, -1, 0], "up": [0, 0, -1], "size": [0.6, 0.6])"},
      {"low panel", 0.2f, R"("position": [-3, 0.3, 0], "direction": [1, -0.1, 0], "up": [0, 1, 0], "size": [0.2, 0.2])"}};
  for (const Case& c : cases) {
    auto trench = [&](int half) {
      std::ostringstream j;
      j << R"({"models": [{"shape": "plane", "size": [)" << 2 * half << ", " << 4 * half << R"(], "translation": [)" << -half
        << R"(, 0, 0]}, {"shape": "plane", "size": [)" << 2 * half << ", " << 4 * half << R"(], "translation": [)" << half + 1
        << R"(, 0, 0]}, {"shape": "plane", "size": [7, 10], "translation": [0.5, )" << -c.depth << R"(, 0]}],
        "lights": [{"type": "rect", )" << c.light << R"(}],
        "camera": {"position": [0.5, 2.5, 0.2], "target": [0.5, -0.5, 0], "fov_y_deg": 30}})";
      return scene::parseSceneFile(j.str(), "trench.json");
    };
    const scene::Scene huge = trench(25000), small = trench(500);
    for (Method m : {Method::kRaytrace, Method::kLam}) {
      const hc::Frame a = hc::renderAny(huge, settings(m), 160, 120), b = hc::renderAny(small, settings(m), 160, 120);
      const hc::Diff d = hc::diffImages(a.att, b.att);
      int shaded = 0;
      for (int y = 0; y < b.att.height(); ++y)
        for (int x = 0; x < b.att.width(); ++x) shaded += b.att.at(x, y, 0) < 0.5f;
      hc::report("stability", std::string("trench under 50 km quads, ") + c.name + ", " + hc::name(m) +
                                  ": mean |diff| against 1 km quads " + std::to_string(d.mean) + ", shaded pixels " +
                                  std::to_string(shaded));
      EXPECT_GT(shaded, 160 * 120 / 20) << c.name << ", " << hc::name(m) << ": the trench floor should be partly shaded";
      EXPECT_LE(d.mean, 0.01) << c.name << ", " << hc::name(m)
                              << hc::diagnose(std::string("trench_") + hc::name(m), a.att, b.att);
    }
  }
}

// A panel standing on the ground beside a 1 m gap between two ground quads, a third of it below
// their plane, over a trench 0.5 m down: the quads hide the panel's upper part from the trench
// floor and its lower part from all above them. While the quads were casters as a whole
// (their footprint everything above them), the views spanned the ground, and `lam` and `accum`
// were 0.036 off `raytrace` with 1 km quads and 0.17-0.18 with 50 km ones. Now a plane the
// light reaches through casts, from each side, only what lies past it on the other.
TEST(StabilityRender, APanelThroughTheGroundShadowsATrenchAsTheTracerDoes) {
  auto scene = [](int half) {
    std::ostringstream j;
    j << R"({"models": [{"shape": "plane", "size": [)" << 2 * half << ", " << 4 * half << R"(], "translation": [)" << -half
      << R"(, 0, 0]}, {"shape": "plane", "size": [)" << 2 * half << ", " << 4 * half << R"(], "translation": [)" << half + 1
      << R"(, 0, 0]}, {"shape": "plane", "size": [7, 10], "translation": [0.5, -0.5, 0]}],
      "lights": [{"type": "rect", "position": [-1.5, 0.1, 0], "direction": [1, -0.15, 0], "up": [0, 1, 0], "size": [0.6, 0.6]}],
      "camera": {"position": [0.5, 3.0, 2.5], "target": [0.5, -0.5, 0], "fov_y_deg": 45}})";
    return scene::parseSceneFile(j.str(), "through_trench.json");
  };
  // With 50 km quads what is left (0.015 for `lam`, 0.010 for `accum`) is on the quads' own
  // surface beside the gap, seen at a few degrees from the panel's lower points: still open.
  const struct {
    int half;
    double bound;
  } grounds[] = {{500, 0.002}, {25000, 0.03}};
  for (const auto& g : grounds) {
    const scene::Scene s = scene(g.half);
    const hc::Frame ref = hc::renderAny(s, settings(Method::kRaytrace), 160, 120);
    int shaded = 0;
    for (int y = 0; y < ref.att.height(); ++y)
      for (int x = 0; x < ref.att.width(); ++x) shaded += ref.att.at(x, y, 0) < 0.5f;
    EXPECT_GT(shaded, 160 * 120 / 4) << "the trench floor should be mostly shaded";
    for (Method m : {Method::kLam, Method::kAccum}) {
      const hc::Frame f = hc::renderAny(s, settings(m), 160, 120);
      const hc::Diff d = hc::diffImages(f.att, ref.att);
      hc::report("stability", std::string("panel through ") + std::to_string(2 * g.half / 1000) + " km quads over a trench, " +
                                  hc::name(m) + ": mean |diff| against raytrace " + std::to_string(d.mean));
      EXPECT_LE(d.mean, g.bound) << hc::name(m) << ", " << 2 * g.half << " m quads"
                                 << hc::diagnose(std::string("through_trench_") + hc::name(m), f.att, ref.att);
    }
  }
}

TEST(StabilityRender, FarFromTheOrigin) {
  const scene::Scene easy = cubeScene(10.0, glm::dvec3(0.0));
  for (double far : {1e4, 1e5})
    expectStable("far" + std::to_string(int(far)), cubeScene(10.0, glm::dvec3(far + 0.37, 0.0, far - 0.61)), easy);
}

// A floor and light by the camera, and a box 1 to 100 km away: the scene's bounds are that wide,
// and the camera's near plane must still stay closer than the floor 2-5 m away (it was put
// at far / 1e4, 10 m at 100 km, and the image came out empty). Every pixel's coverage and
// shadow factor is the one the scene without the box gives.
TEST(StabilityRender, AFarObjectKeepsTheGeometryBesideTheCamera) {
  auto scene = [](double boxAt) {
    std::ostringstream j;
    j << R"({"models": [{"shape": "plane", "size": [6, 6]})";
    if (boxAt > 0) j << R"(, {"shape": "box", "size": [1, 0.02, 1], "translation": [)" << boxAt << ", 0, 0]}";
    j << R"(], "lights": [{"type": "rect", "position": [0, 3, 0], "direction": [0, -1, 0], "up": [0, 0, -1],)"
         R"( "size": [1, 1]}], "camera": {"position": [2.5, 2.5, 3.5], "target": [0, 0.4, 0]}})";
    return scene::parseSceneFile(j.str(), "far-box.json");
  };
  const scene::Scene near = scene(0);
  for (double boxAt : {1e3, 1e5}) {
    const scene::Scene far = scene(boxAt);
    for (Method m : {Method::kNone, Method::kHard}) {
      hc::Frame a = hc::renderAny(far, settings(m), 64, 48), b = hc::renderAny(near, settings(m), 64, 48);
      int coveredA = 0, coveredB = 0, differ = 0;
      for (int y = 0; y < 48; ++y)
        for (int x = 0; x < 64; ++x) {
          coveredA += a.att.at(x, y, 1) > 0.0f;
          coveredB += b.att.at(x, y, 1) > 0.0f;
          differ += std::abs(a.att.at(x, y, 0) - b.att.at(x, y, 0)) > 1e-6f;
        }
      EXPECT_GT(coveredB, 64 * 48 / 2) << "the floor fills most of the view";
      EXPECT_EQ(coveredA, coveredB) << boxAt << " m, " << hc::name(m);
      EXPECT_EQ(differ, 0) << boxAt << " m, " << hc::name(m);
    }
  }
}

TEST(StabilityRender, UnoccludedPlaneFarOutIsExactlyLit) {
  for (double far : {1e5 + 0.37}) {
    std::ostringstream j;
    j.precision(17);
    j << R"({"models": [{"shape": "plane", "size": [40, 40], "translation": [)" << far << ", 0, " << far
      << R"(]}], "lights": [{"type": "rect", "position": [)" << far + 1 << ", 5, " << far
      << R"(], "direction": [-0.2, -1, 0], "up": [0, 0, 1], "size": [1, 1]}], "camera": {"position": [)" << far - 3
      << ", 5, " << far + 4 << R"(], "target": [)" << far << ", 0, " << far << "]}}";
    const scene::Scene s = scene::parseSceneFile(j.str(), "plane.json");
    for (Method m : {Method::kLam, Method::kAccum, Method::kHard, Method::kPcss, Method::kRaytrace}) {
      hc::Frame f = hc::renderAny(s, settings(m), 64, 48);
      int covered = 0, dark = 0;
      for (int y = 0; y < 48; ++y)
        for (int x = 0; x < 64; ++x) {
          if (f.att.at(x, y, 1) <= 0.0f) continue;
          ++covered;
          dark += f.att.at(x, y, 0) != 1.0f;
        }
      EXPECT_GT(covered, 1000);
      EXPECT_EQ(dark, 0) << hc::name(m) << " at " << far << hc::diagnose(std::string("far_plane_") + hc::name(m), f.att);
    }
  }
}

}  // namespace
}  // namespace penumbra::test
