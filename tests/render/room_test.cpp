// Lights in rooms: scenes/room.json, a closed room lit by a 0.8 m ceiling panel (walls up to
// the ceiling, a table under the light, a shelf near the ceiling, a cupboard, a box beside the
// light 80 degrees off its axis), the camera inside. Every method against the independent
// double-precision tracer (tests/raytrace/double_tracer.h) at K = 32, 320 x 240, and the
// facing rule checked analytically: a surface with the whole light below its horizon is dark.
#include <gtest/gtest.h>

#include <sstream>

#include "../raytrace/double_tracer.h"
#include "hard_cases_common.h"
#include "raytrace/embree_scene.h"
#include "raytrace/light_cells.h"
#include "render/renderer.h"
#include "scene/load.h"
#include "shadow/plan.h"

namespace penumbra::test {
namespace {

constexpr int kW = 320, kH = 240, kK = 32;
using shadow::Method;

scene::Scene room() { return scene::loadScene(std::string(PENUMBRA_SOURCE_DIR) + "/scenes/room.json"); }

// The light over the table in the open: the room's floor, table and crate, without the walls,
// the ceiling and what stands near them (scenes/room.json's models, in order: floor, ceiling,
// four walls, table top, four legs, shelf, box on the shelf, cupboard, box beside the light,
// crate).
scene::Scene openRoom() {
  scene::Scene s = room();
  EXPECT_EQ(s.meshes.size(), 16u);
  for (int i : {14, 13, 12, 11, 5, 4, 3, 2, 1}) s.meshes.erase(s.meshes.begin() + i);
  return s;
}

shadow::ShadowSettings settings(Method m) { return hc::accurateSettings(m, kK); }

// The exact attenuation at a scene's receivers (its G-buffer, re-intersected): the double
// tracer's at K x K light points.
Image exactAttenuation(const scene::Scene& s) {
  const raytrace::EmbreeScene embree(s);
  const raytrace::Receivers recv = hc::cpuReceivers(s, hc::renderAny(s, hc::settingsFor(Method::kNone), kW, kH), embree);
  raytrace::LightCells cells(s.lights[0], kK, 1);
  return raytrace::testing::referenceAttenuation(raytrace::testing::DoubleTracer(s), s.lights[0], recv, cells.points());
}

struct Errors {
  double mean = 0.0;      // over every covered pixel
  double penumbra = 0.0;  // over the pixels the reference has in penumbra (0.02 < ATT < 0.98)
};

Errors errors(const Image& att, const Image& exact) {
  Errors e;
  e.mean = hc::diffImages(att, exact).mean;
  e.penumbra = hc::diffImages(att, exact, [&](int x, int y) {
                 float v = exact.at(x, y, 0);
                 return v > 0.02f && v < 0.98f;
               }).mean;
  return e;
}

Errors measure(const scene::Scene& scene, const Image& exact, const shadow::ShadowSettings& s,
               const std::string& what) {
  hc::Frame f = hc::renderAny(scene, s, kW, kH);
  std::string why;
  EXPECT_EQ(hc::countInvalid(f.att, &why), 0) << what << ": " << why;
  Errors e = errors(f.att, exact);
  std::ostringstream line;
  line << what << ": mean " << e.mean << ", penumbra " << e.penumbra;
  hc::report("room", line.str());
  if (e.mean > 0.005) hc::diagnose("room_" + what, f.att, exact);
  return e;
}

TEST(Room, ThePlanSplitsTheCeilingPanelsViewsIntoHemicubeFaces) {
  const scene::Scene s = room();
  shadow::RenderPlan plan = shadow::makePlan(s, settings(Method::kLam));
  ASSERT_EQ(plan.lights[0].faces.size(), 5u) << plan.lights[0].facesWhy;
  // Open, the same light keeps one view per light point.
  shadow::RenderPlan open = shadow::makePlan(openRoom(), settings(Method::kLam));
  ASSERT_EQ(open.lights[0].faces.size(), 1u) << open.lights[0].facesWhy;
  EXPECT_EQ(open.lights[0].faces[0].kind, shadow::FaceKind::kSingle);
  // CBRT's depth images look through all five faces (each viewpoint's must hold every segment
  // from it); its Embree tracer renders no views.
  shadow::ShadowSettings images = settings(Method::kCbrt);
  images.embreeTracer = false;
  EXPECT_EQ(shadow::makePlan(s, images).lights[0].faces.size(), 5u);
  EXPECT_EQ(shadow::makePlan(openRoom(), images).lights[0].faces.size(), 1u);
  EXPECT_TRUE(shadow::makePlan(s, settings(Method::kCbrt)).lights[0].faces.empty());
}

// One test, so the exact image (the double tracer at K = 32: the slow part) is traced once.
TEST(Room, EveryMethodMatchesTheExactAttenuation) {
  const scene::Scene s = room();
  const Image exact = exactAttenuation(s);
  // raytrace first: it is the reference the open scene below is measured against.
  Errors rt = measure(s, exact, settings(Method::kRaytrace), "raytrace K=32");
  EXPECT_LE(rt.mean, 0.003);
  Errors cbrt = measure(s, exact, settings(Method::kCbrt), "cbrt (Embree)");
  EXPECT_LE(cbrt.mean, 0.003);
  // The paper's tracer: its depth images through each viewpoint's hemicube faces.
  shadow::ShadowSettings images = settings(Method::kCbrt);
  images.embreeTracer = false;
  Errors cbrtImages = measure(s, exact, images, "cbrt (depth images)");
  EXPECT_LE(cbrtImages.mean, 0.003);
  for (Method m : {Method::kLam, Method::kAccum}) {
    Errors e = measure(s, exact, settings(m), std::string(hc::name(m)) + " N=256");
    EXPECT_LE(e.mean, 0.005) << hc::name(m);
    EXPECT_LE(e.penumbra, 0.02) << hc::name(m);
  }
  // hard and pcss: no worse than in the open, the same light and furniture without the walls
  // (measured against raytrace there, which the room has just held to the double tracer).
  const scene::Scene open = openRoom();
  const Image openExact = hc::renderAny(open, settings(Method::kRaytrace), kW, kH).att;
  for (Method m : {Method::kHard, Method::kPcss}) {
    Errors closed = measure(s, exact, settings(m), std::string(hc::name(m)) + " in the room");
    Errors inOpen = measure(open, openExact, settings(m), std::string(hc::name(m)) + " in the open");
    EXPECT_LE(closed.mean, inOpen.mean * 1.25 + 0.002) << hc::name(m);
  }
}

// Every method, the camera looking at the box beside the light (80 degrees off the light's
// axis) and the walls near the ceiling: where the whole light is below a surface's horizon
// (its faces turned away from the light, the ceiling) the surface is exactly dark, and where
// raytrace finds a surface fully lit no method finds it dark.
TEST(Room, EveryMethodAgreesWithRaytraceOnWhichFacesAreDark) {
  constexpr int kW = 160, kH = 120;  // counts, not a mean: a smaller image serves
  scene::Scene s = room();
  s.camera.position = {-1.6f, 1.9f, 1.7f};
  s.camera.target = {1.3f, 2.5f, 0.4f};
  s.camera.fovY = glm::radians(60.0f);
  const std::vector<glm::vec3> corners = s.lights[0].outline();
  shadow::ShadowSettings rs = settings(Method::kRaytrace);
  rs.lightCells = 16;
  const hc::Frame ref = hc::renderAny(s, rs, kW, kH);
  int unlit = 0;
  for (Method m : hc::allMethods()) {
    shadow::ShadowSettings st = settings(m);
    st.lightCells = 16;
    const hc::Frame f = m == Method::kRaytrace ? ref : hc::renderAny(s, st, kW, kH);
    int wrongDark = 0, wrongLit = 0, lit = 0;
    unlit = 0;
    for (int y = 0; y < kH; ++y)
      for (int x = 0; x < kW; ++x) {
        if (!hc::covered(f.positions, x, y) || !hc::covered(ref.positions, x, y)) continue;
        const glm::vec3 p = hc::positionAt(f.positions, x, y);
        const glm::vec3 n(f.normals.at(x, y, 3), f.normals.at(x, y, 4), f.normals.at(x, y, 5));
        bool below = true;  // every corner of the light on or below p's tangent plane
        for (const glm::vec3& c : corners) below = below && glm::dot(n, c - p) <= 0.0f;
        below = below || glm::dot(p - s.lights[0].position, s.lights[0].direction) <= 0.0f;
        const float v = f.att.at(x, y, 0);
        if (below) {
          ++unlit;
          wrongLit += v != 0.0f;
        } else if (ref.att.at(x, y, 0) == 1.0f && hc::awayFromSilhouette(f.positions, x, y, 0.05f)) {
          ++lit;
          wrongDark += v < 0.5f;
        }
      }
    std::ostringstream line;
    line << hc::name(m) << ": " << wrongLit << " of " << unlit << " unlit-side pixels not dark, " << wrongDark
         << " of " << lit << " fully lit pixels dark";
    hc::report("room_facing", line.str());
    EXPECT_EQ(wrongLit, 0) << line.str() << hc::diagnose(std::string("room_facing_") + hc::name(m), f.att, ref.att);
    EXPECT_LE(wrongDark, lit / 200) << line.str();
    EXPECT_GT(lit, kW * kH / 50);
  }
  EXPECT_GT(unlit, kW * kH / 50);  // the view holds faces turned away from the light
}

// The previewer's progressive rebuild in the room: batch by batch on the face with the fewest
// views, so once every face has had one batch no face is still dark where the full build is
// lit; and the finished build is the full build's image.
TEST(Room, ProgressiveRebuildReachesEveryFaceEarlyAndConverges) {
  const scene::Scene s = room();
  shadow::ShadowSettings st = hc::settingsFor(Method::kLam);
  st.lightSamples = 64;
  st.lamSize = 256;
  constexpr int w = 160, h = 120;
  ensureContext();
  render::Renderer full(s);
  full.setSettings(st);
  full.renderFrame(s.camera, w, h);
  const Image reference = full.readShadow();
  ASSERT_EQ(full.lam()->faceCount(), 5);

  render::Renderer prog(s);
  prog.setSettings(st);
  for (int k = 0; k < 5; ++k) ASSERT_FALSE(prog.precompute(32));  // one batch per face
  prog.renderFrame(s.camera, w, h);
  const Image partial = prog.readShadow();
  int lit = 0, dark = 0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      if (reference.at(x, y, 0) > 0.5f) {
        ++lit;
        dark += partial.at(x, y, 0) < 0.1f;
      }
  EXPECT_GT(lit, w * h / 4);
  EXPECT_LE(dark, lit / 100) << dark << " of " << lit << " lit pixels still dark after a batch per face";
  while (!prog.precompute(32)) {
  }
  prog.renderFrame(s.camera, w, h);
  const Image done = prog.readShadow();
  for (size_t i = 0; i < done.data().size(); ++i) ASSERT_NEAR(done.data()[i], reference.data()[i], 1e-6f);
}

}  // namespace
}  // namespace penumbra::test
