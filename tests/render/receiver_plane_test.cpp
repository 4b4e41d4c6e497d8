// The receiver-plane depth test of the sample views and hard maps (shaders/light_views.glsl
// planeDepthAt): `accum`, `lam` and `hard` against raytrace on the scenes where the normal
// offset it replaced leaked light into contact shadows (the room's foot of the walls, the
// engine's crevices, a huge light's grazing samples) or shrank hard shadows. A leak is a bias
// toward light: the tests hold the mean error and its sign. Also accum and lam under lights
// much wider than their height over the receivers, whose far points see the receivers beyond
// the views of the face owning them from the light's centre.
#include <gtest/gtest.h>

#include <functional>

#include "hard_cases_common.h"
#include "scene/load.h"
#include "scene/scene_file.h"

namespace penumbra::test {
namespace {

using shadow::Method;

struct Errors {
  double mean = 0.0;    // mean |ATT - raytrace's| over the covered pixels
  double signed_ = 0.0; // mean ATT - raytrace's: > 0 where light leaks
};

Errors against(const hc::Frame& f, const hc::Frame& ref) {
  Errors e;
  int n = 0;
  for (int y = 0; y < ref.att.height(); ++y)
    for (int x = 0; x < ref.att.width(); ++x) {
      if (ref.att.at(x, y, 1) == 0.0f) continue;
      const double d = double(f.att.at(x, y, 0)) - ref.att.at(x, y, 0);
      e.mean += std::abs(d);
      e.signed_ += d;
      ++n;
    }
  EXPECT_GT(n, ref.att.width() * ref.att.height() / 4);
  e.mean /= n;
  e.signed_ /= n;
  return e;
}

struct Limit {
  const char* scene;
  Method method;
  double mean, bias;  // largest mean |error| and |signed error|
};

}  // namespace

// 160 x 90, N = 64 at 512^2, raytrace K = 16. With the normal offset (one texel footprint off
// the surface, the rule before), on this machine: room accum 0.0016 mean, +0.0010 signed, lam
// 0.0017, +0.0010; default accum 0.0081, lam 0.0144. With the receiver-plane test: room 0.0010
// and 0.0009, signed 0.0000; default 0.0038 and 0.0106. The limits sit between.
TEST(ReceiverPlane, ContactShadowsDoNotLeak) {
  const Limit limits[] = {{"room", Method::kAccum, 0.0013, 0.0005},
                          {"room", Method::kLam, 0.0013, 0.0005},
                          {"default", Method::kAccum, 0.0055, 0.0030},
                          {"default", Method::kLam, 0.0125, 0.0080}};
  const int w = 160, h = 90;
  std::string loaded;
  scene::Scene s;
  hc::Frame ref;
  for (const Limit& l : limits) {
    if (loaded != l.scene) {
      s = scene::loadScene(std::string(PENUMBRA_SOURCE_DIR) + "/scenes/" + l.scene + ".json");
      shadow::ShadowSettings r = hc::settingsFor(Method::kRaytrace);
      r.lightCells = 16;
      ref = hc::renderAny(s, r, w, h);
      loaded = l.scene;
    }
    shadow::ShadowSettings set = hc::settingsFor(l.method);
    set.lightSamples = 64;
    set.lamSize = 512;
    const hc::Frame f = hc::renderAny(s, set, w, h);
    const Errors e = against(f, ref);
    hc::report("receiver-plane", std::string(l.scene) + " " + hc::name(l.method) + ": mean |diff| against raytrace " +
                                     std::to_string(e.mean) + ", signed " + std::to_string(e.signed_));
    EXPECT_LE(e.mean, l.mean) << l.scene << " " << hc::name(l.method)
                              << hc::diagnose(std::string("plane_") + l.scene + "_" + hc::name(l.method), f.att, ref.att);
    EXPECT_LE(std::abs(e.signed_), l.bias) << l.scene << " " << hc::name(l.method);
  }
}

// `accum` and `lam` (N = 64) against `raytrace` (K = 16) on `s` at 160 x 120, each reported as
// `what` and handed to `check` with its errors, its frame and the reference's.
void forSampledMethods(const scene::Scene& s, const std::string& what,
                       const std::function<void(Method, const Errors&, const hc::Frame&, const hc::Frame&)>& check) {
  shadow::ShadowSettings r = hc::settingsFor(Method::kRaytrace);
  r.lightCells = 16;
  const hc::Frame ref = hc::renderAny(s, r, 160, 120);
  for (Method m : {Method::kAccum, Method::kLam}) {
    shadow::ShadowSettings set = hc::settingsFor(m);
    set.lightSamples = 64;
    const hc::Frame f = hc::renderAny(s, set, 160, 120);
    const Errors e = against(f, ref);
    hc::report("receiver-plane", what + " " + hc::name(m) + ": mean |diff| against raytrace " +
                                     std::to_string(e.mean) + ", signed " + std::to_string(e.signed_));
    check(m, e, f, ref);
  }
}

// A 30 m light 1.5 m above a floor with a 0.4 m box (five hemicube faces; docs/findings/
// huge_light_close.json is the 100 m version): its samples far out see the floor a few degrees
// up, where one footprint of offset shortened the box's shadows by metres. Before: accum and
// lam 0.0357 and 0.0356 mean, +0.0347 and +0.0348 signed; now 0.0305 and 0.0303, +0.0247.
// Since both take each light point's vote from the face holding the receiver from that point
// (WideLights below), accum is 0.0104, +0.0006 and lam 0.0101, +0.0007.
TEST(ReceiverPlane, AHugeLightsGrazingSamplesLeakLess) {
  const scene::Scene s = scene::parseSceneFile(R"({"models": [{"shape": "plane", "size": [12, 12]},
      {"shape": "box", "size": [0.4, 0.4, 0.4], "translation": [0, 0.2, 0]}],
    "lights": [{"type": "rect", "position": [0, 1.5, 0], "direction": [0, -1, 0], "up": [0, 0, -1], "size": [30, 30]}],
    "camera": {"position": [2.5, 2.0, 2.5], "target": [0.3, 0, 0], "fov_y_deg": 50}})",
                                               "huge.json");
  forSampledMethods(s, "30 m light", [](Method m, const Errors& e, const hc::Frame& f, const hc::Frame& ref) {
    EXPECT_LE(e.signed_, 0.030) << hc::name(m) << hc::diagnose(std::string("plane_huge_") + hc::name(m), f.att, ref.att);
    EXPECT_LE(e.mean, 0.033) << hc::name(m);
  });
}

// docs/findings/huge_light_close.json (boxes and a pole 1.5 m under the light) with the light's
// side at 12, 30 and 100 m (all five hemicube faces). A sample whose view does not hold the
// receiver counts as lit. With every view of a face covering the directions the face owns from
// the light's centre, accum was (mean |error|, signed; 160 x 120, N = 64): 12 m 0.0135,
// -0.0005; 30 m 0.0337, +0.0247; 100 m 0.0437, +0.0395; lam 0.0135, -0.0001; 0.0335, +0.0249;
// 0.0435, +0.0395. The plan now takes each light point's vote from the face holding the
// receiver from that point (shadow::votesFromPointFaces: the light reaches farther from its
// centre than the front face's receivers lie, 1.1 m), with each light point's views covering
// the directions their faces own from it (accum_vote.comp, lam_vote.comp).
TEST(WideLights, AccumAndLamTakeEachLightPointsVoteFromTheFaceHoldingTheReceiver) {
  scene::Scene s = scene::loadScene(std::string(PENUMBRA_SOURCE_DIR) + "/docs/findings/huge_light_close.json");
  struct Case {
    float side;
    double mean, bias;
  };
  // Measured now: accum 12 m 0.0133, -0.0005; 30 m 0.0146, +0.0001; 100 m 0.0190, +0.0091;
  // lam 0.0133, +0.0002; 0.0140, +0.0003; 0.0186, +0.0093.
  for (const Case& c : {Case{12.0f, 0.016, 0.002}, Case{30.0f, 0.018, 0.004}, Case{100.0f, 0.024, 0.013}}) {
    s.lights.at(0).size = glm::vec2(c.side);
    const std::string what = std::to_string(static_cast<int>(c.side)) + " m light";
    forSampledMethods(s, what, [&](Method m, const Errors& e, const hc::Frame& f, const hc::Frame& ref) {
      EXPECT_LE(e.mean, c.mean) << what << " " << hc::name(m)
                                << hc::diagnose("wide_light_" + std::to_string(static_cast<int>(c.side)) + "_" + hc::name(m),
                                                f.att, ref.att);
      EXPECT_LE(std::abs(e.signed_), c.bias) << what << " " << hc::name(m);
    });
  }
}

// docs/findings/graze_close_2.json: a 0.2 x 0.1 m light 2 degrees up, 2 m from a 0.3 m box on a
// 40 m floor, its lowest 3 cm below the floor's plane (four hemicube faces). The receiver-plane
// test made it worse (README, "Epsilon and bias"): a floor texel spans tens of centimetres
// there, and where its centre ray meets the floor just in front of the box the receiver's own
// plane passes for floor the box hides. Measured: 0.0065 with the normal offset alone, 0.0084
// with the receiver-plane test (160 x 120, N = 64, both methods); 0.0076 since the plan takes
// each light point's vote from its own faces there (WideLights above: the floor's nearest
// receivers lie at the light's foot). The bound, 0.0082, sits between the two.
TEST(ReceiverPlane, AGrazingLightBesideABoxStaysWithinItsDocumentedError) {
  const scene::Scene s = scene::loadScene(std::string(PENUMBRA_SOURCE_DIR) + "/docs/findings/graze_close_2.json");
  forSampledMethods(s, "graze_close_2", [](Method m, const Errors& e, const hc::Frame& f, const hc::Frame& ref) {
    EXPECT_LE(e.mean, 0.0082) << hc::name(m) << hc::diagnose(std::string("plane_graze_") + hc::name(m), f.att, ref.att);
  });
}

// `hard` is the shadow of the light's centre: against raytrace of the same scene with a 2 mm
// light there, traced as a soft light with one cell (320 x 180). With the normal offset, on
// this machine: contact 0.0014 mean, room 0.0012 (the shadows shrunk, +0.0008 and +0.0010
// signed); with the receiver-plane test 0.0007 and 0.0006.
TEST(ReceiverPlane, HardShadowsKeepTheirSize) {
  struct Case {
    const char* scene;
    double mean, bias;
  };
  for (const Case& c : {Case{"contact", 0.0010, 0.0005}, Case{"room", 0.0009, 0.0005}}) {
    scene::Scene s = scene::loadScene(std::string(PENUMBRA_SOURCE_DIR) + "/scenes/" + c.scene + ".json");
    scene::Light& light = s.lights.at(0);
    light.size = glm::vec2(0.002f);
    light.radius = 0.001f;
    shadow::ShadowSettings r = hc::settingsFor(Method::kRaytrace);
    r.lightCells = 1;
    r.lightModes[0] = scene::ShadowMode::kSoft;
    const hc::Frame ref = hc::renderAny(s, r, 320, 180);
    shadow::ShadowSettings h = hc::settingsFor(Method::kHard);
    h.lightModes[0] = scene::ShadowMode::kHard;
    const hc::Frame f = hc::renderAny(s, h, 320, 180);
    const Errors e = against(f, ref);
    hc::report("receiver-plane", std::string(c.scene) + " hard, 2 mm light: mean |diff| against raytrace " +
                                     std::to_string(e.mean) + ", signed " + std::to_string(e.signed_));
    EXPECT_LE(e.mean, c.mean) << c.scene << hc::diagnose(std::string("plane_hard_") + c.scene, f.att, ref.att);
    EXPECT_LE(std::abs(e.signed_), c.bias) << c.scene;
  }
}

}  // namespace penumbra::test
