// shadow/shadow_region's promise, checked by brute force: a point of any surface that some
// point of the light cannot see (the independent double-precision tracer says so) lies inside
// the light's region. Scenes where a planar mesh casts only part of its footprint: boxes sunk
// into a floor, a table over a stool, a tilted floor a box pokes through, a closed room.
#include <gtest/gtest.h>

#include <random>

#include "double_tracer.h"
#include "scene/shapes.h"
#include "shadow/plan.h"
#include "shadow/shadow_region.h"

namespace penumbra::shadow {
namespace {

glm::mat4 at(const glm::vec3& t, float tiltDeg = 0.0f, const glm::vec3& axis = {1, 0, 0}) {
  return glm::rotate(glm::translate(glm::mat4(1.0f), t), glm::radians(tiltDeg), axis);
}

scene::Light areaLight(scene::LightType type, const glm::vec3& pos, float size) {
  scene::Light l;
  l.type = type;
  l.position = pos;
  l.direction = {0, -1, 0};
  l.up = {0, 0, -1};
  l.size = {size, size};
  l.radius = 0.5f * size;
  return l;
}

struct Coverage {
  int shadowed = 0;  // surface points some light point cannot see
  int outside = 0;   // of those, outside the region
  std::string firstOutside;
};

// Samples every triangle (its corners and 12 random points) and 17 points of the light (a 4 x
// 4 stratified grid and the centre); a point some light point cannot see must be in `region`
// (grown by 1e-5 of the scene's size for the region's float rounding).
Coverage coverage(const scene::Scene& s, const scene::Light& light, const Bounds3& region) {
  const raytrace::testing::DoubleTracer tracer(s);
  const float slack = 1e-5f * s.bounds().diagonal();
  std::vector<glm::dvec3> lightPts = {glm::dvec3(light.position)};
  if (light.isArea())
    for (int i = 0; i < 16; ++i)
      lightPts.push_back(glm::dvec3(light.pointAt({(i % 4 + 0.5f) / 4.0f, (i / 4 + 0.5f) / 4.0f})));
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Coverage c;
  int tri = 0;
  for (const scene::Mesh& m : s.meshes)
    for (size_t k = 0; k + 2 < m.indices.size(); k += 3, ++tri) {
      const glm::dvec3 a(m.positions[m.indices[k]]), b(m.positions[m.indices[k + 1]]), e(m.positions[m.indices[k + 2]]);
      std::vector<glm::dvec3> pts = {a, b, e};
      for (int j = 0; j < 12; ++j) {
        double r1 = u(rng), r2 = u(rng);
        if (r1 + r2 > 1.0) r1 = 1.0 - r1, r2 = 1.0 - r2;
        pts.push_back(a + r1 * (b - a) + r2 * (e - a));
      }
      for (const glm::dvec3& p : pts) {
        // Behind a one-sided light's plane a point gets no light, so has no shadow.
        if (light.isArea() && glm::dot(glm::dvec3(light.direction), p - glm::dvec3(light.position)) <= 0.0) continue;
        bool blocked = false;
        for (const glm::dvec3& l : lightPts) {
          const glm::dvec3 d = l - p;
          // Hits within 1e-4 of either end (0.3 mm at 3 m) are the point's own surface, a
          // neighbour meeting it at a seam (the room's corners, their quads rotated in float),
          // or the light's.
          if (tracer.occluded(p, d, 1e-4, 1.0 - 1e-4, tri)) blocked = true;
        }
        if (!blocked) continue;
        ++c.shadowed;
        const glm::vec3 q(p);
        if (glm::any(glm::lessThan(q, region.lo - slack)) || glm::any(glm::greaterThan(q, region.hi + slack))) {
          if (c.outside++ == 0)
            c.firstOutside = "(" + std::to_string(q.x) + ", " + std::to_string(q.y) + ", " + std::to_string(q.z) + ")";
        }
      }
    }
  return c;
}

void expectCovered(const scene::Scene& s, const std::string& name, int minShadowed) {
  for (const scene::Light& light : s.lights) {
    const Bounds3 region = shadowRegion(s, light);
    const Coverage c = coverage(s, light, region);
    EXPECT_GE(c.shadowed, minShadowed) << name << ": too few shadowed points to test";
    EXPECT_EQ(c.outside, 0) << name << ": " << c.outside << " of " << c.shadowed
                            << " shadowed points lie outside the region, first " << c.firstOutside;
  }
}

scene::Scene sunkBoxes(scene::LightType type) {
  scene::Scene s;
  s.meshes.push_back(scene::makePlane(10.0f, 10.0f));
  s.meshes.push_back(scene::makeBox(glm::vec3(0.3f), at({0.0f, 0.0f, 0.0f})));
  s.meshes.push_back(scene::makeBox(glm::vec3(0.4f), at({0.6f, -0.1f, 0.3f}, 20.0f, {0, 1, 1})));
  s.lights.push_back(areaLight(type, {0.1f, 1.0f, 0.0f}, 0.4f));
  return s;
}

}  // namespace

// A 1 m box (top at 1 m) under a 1 m square light at 4 m, on a 20 m scene 1 m high: its
// shadow reaches the floor 1/3 m past the box on each side (similar triangles), exactly.
TEST(Footprint, ABoxUnderASquareLightReachesItsPenumbrasOuterEdge) {
  Bounds3 box{{-0.5f, 0.0f, -0.5f}, {0.5f, 1.0f, 0.5f}}, light{{-0.5f, 4.0f, -0.5f}, {0.5f, 4.0f, 0.5f}};
  Bounds3 all{{-10.0f, 0.0f, -10.0f}, {10.0f, 1.0f, 10.0f}};
  const Bounds3 f = footprint(box, light, all);
  EXPECT_NEAR(f.lo.x, -0.5f - 1.0f / 3.0f, 1e-6f);
  EXPECT_NEAR(f.hi.z, 0.5f + 1.0f / 3.0f, 1e-6f);
  EXPECT_EQ(f.lo.y, 0.0f);
  EXPECT_EQ(f.hi.y, 1.0f);
  // A shade around the lamp (the light's box inside the caster's): the whole scene.
  const Bounds3 shade = footprint({{-1.0f, 0.5f, -1.0f}, {1.0f, 1.0f, 1.0f}}, {{-0.1f, 0.8f, -0.1f}, {0.1f, 0.8f, 0.1f}}, all);
  EXPECT_TRUE(glm::all(glm::lessThanEqual(shade.lo, all.lo)) && glm::all(glm::greaterThanEqual(shade.hi, all.hi)));
}

// Random boxes and lights: every point of a ray from the light's box through the caster's,
// past it and within the scene's bounds, lies in the footprint. The corner rays alone (the
// rule before) miss the floor under a roof as wide as the scene: checked here too.
TEST(Footprint, HoldsEveryRayPastTheCaster) {
  std::mt19937 rng(9);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  auto randomBox = [&](glm::vec3 lo, glm::vec3 span) {
    glm::vec3 a = lo + span * glm::vec3(u(rng), u(rng), u(rng)), b = lo + span * glm::vec3(u(rng), u(rng), u(rng));
    return Bounds3{glm::min(a, b), glm::max(a, b)};
  };
  const Bounds3 all{{-5.0f, 0.0f, -5.0f}, {5.0f, 3.0f, 5.0f}};
  int checked = 0;
  for (int trial = 0; trial < 200; ++trial) {
    Bounds3 b = trial == 0 ? Bounds3{{-5.0f, 2.8f, -5.0f}, {5.0f, 3.0f, 5.0f}} : randomBox({-4.0f, 0.0f, -4.0f}, {8.0f, 3.0f, 8.0f});
    Bounds3 l = randomBox({-2.0f, 3.2f, -2.0f}, {4.0f, 1.0f, 4.0f});
    if (trial % 4 == 1) l.lo.y = l.hi.y;  // a level light
    const Bounds3 f = footprint(b, l, all);
    for (int k = 0; k < 400; ++k) {
      const glm::vec3 p = b.lo + (b.hi - b.lo) * glm::vec3(u(rng), u(rng), u(rng));
      const glm::vec3 q = l.lo + (l.hi - l.lo) * glm::vec3(u(rng), u(rng), u(rng));
      const glm::vec3 x = p + 4.0f * u(rng) * (p - q);
      if (glm::any(glm::lessThan(x, all.lo)) || glm::any(glm::greaterThan(x, all.hi))) continue;
      ++checked;
      ASSERT_TRUE(glm::all(glm::greaterThanEqual(x, f.lo)) && glm::all(glm::lessThanEqual(x, f.hi)))
          << "trial " << trial << ": (" << x.x << ", " << x.y << ", " << x.z << ") outside";
    }
  }
  EXPECT_GT(checked, 10000);
  // The roof: its shadow fills the scene below it.
  const Bounds3 roof = footprint({{-5.0f, 2.8f, -5.0f}, {5.0f, 3.0f, 5.0f}}, {{-0.5f, 4.0f, -0.5f}, {0.5f, 4.0f, 0.5f}}, all);
  EXPECT_EQ(roof.lo.y, 0.0f);
}

// The finding that asked for this rule (docs/findings/sunk_box.json): a box half sunk into a
// floor made the floor a caster, whose footprint spans the whole 10 m floor, and the light a
// five-face hemicube (320 views, 317 MiB). The floor shadows only the sunk half: the region
// is the box's, and the light looks through one face.
TEST(ShadowRegion, ABoxSunkIntoTheFloorKeepsTheRegionAtTheBox) {
  for (scene::LightType type : {scene::LightType::kRect, scene::LightType::kDisk, scene::LightType::kPoint}) {
    scene::Scene s = sunkBoxes(type);
    s.meshes.pop_back();
    const LightRegion r = lightRegion(s, s.lights[0]);
    EXPECT_TRUE(r.casters);
    EXPECT_LT(r.bounds.extent().x, 2.0f) << "the floor's whole footprint is in the region";
    EXPECT_LT(r.bounds.extent().z, 2.0f);
    EXPECT_LE(r.bounds.lo.y, -0.15f + 1e-6f) << "the sunk half, which the floor shadows, is left out";
    if (type != scene::LightType::kPoint) {
      const RenderPlan p = makePlan(s, ShadowSettings{});
      ASSERT_EQ(p.lights.size(), 1u);
      EXPECT_EQ(p.lights[0].faces.size(), 1u) << p.lights[0].facesWhy;
    }
  }
}

// A 2 m quad tilted 30 degrees with a box through it, on a floor (found by a red-team pass):
// the crossings of the rays to the box's part past the quad were once taken from the corners
// of that part's box, some of them on the light's side, and extrapolated along the plane to
// the floor's far edges: the light got four hemicube faces (a 16x slower precompute) for
// nothing. The region stays within the quad's and the box's own footprints, in one face.
TEST(ShadowRegion, ATiltedQuadThroughABoxKeepsItsOneFace) {
  scene::Scene s;
  s.meshes.push_back(scene::makePlane(8.0f, 8.0f));
  s.meshes.push_back(scene::makePlane(2.0f, 2.0f, at({0.0f, 0.8f, 0.0f}, 30.0f, {0, 0, 1})));
  s.meshes.push_back(scene::makeBox({0.4f, 0.6f, 0.4f}, at({0.3f, 0.7f, 0.2f})));
  s.lights.push_back(areaLight(scene::LightType::kRect, {0.2f, 3.0f, 0.0f}, 0.5f));
  const Bounds3 region = shadowRegion(s, s.lights[0]);
  Bounds3 own;
  for (size_t i = 1; i < 3; ++i) {
    Bounds3 b;
    for (const glm::vec3& p : s.meshes[i].positions) b.extend(p);
    own.extend(footprint(b, s.lights[0].bounds(), s.bounds()));
  }
  EXPECT_TRUE(glm::all(glm::greaterThanEqual(region.lo, own.lo - 1e-5f)) && glm::all(glm::lessThanEqual(region.hi, own.hi + 1e-5f)))
      << "region z " << region.lo.z << " .. " << region.hi.z << ", footprints' z " << own.lo.z << " .. " << own.hi.z;
  const RenderPlan p = makePlan(s, ShadowSettings{});
  ASSERT_EQ(p.lights.size(), 1u);
  EXPECT_EQ(p.lights[0].faces.size(), 1u) << p.lights[0].facesWhy;
}

TEST(ShadowRegion, HoldsEveryShadowedPointWhereAPlaneCastsPartOfItsFootprint) {
  for (scene::LightType type : {scene::LightType::kRect, scene::LightType::kDisk, scene::LightType::kPoint}) {
    const std::string kind = type == scene::LightType::kRect ? "rect" : type == scene::LightType::kDisk ? "disk" : "point";
    expectCovered(sunkBoxes(type), "sunk boxes, " + kind, 20);

    // A table top (one quad) over a stool, on a floor, under a light to one side.
    scene::Scene table;
    table.meshes.push_back(scene::makePlane(8.0f, 8.0f));
    table.meshes.push_back(scene::makePlane(1.2f, 0.8f, at({0.0f, 0.8f, 0.0f})));
    table.meshes.push_back(scene::makeBox({0.3f, 0.4f, 0.3f}, at({0.2f, 0.2f, 0.1f})));
    table.lights.push_back(areaLight(type, {0.8f, 2.5f, 0.3f}, 0.6f));
    expectCovered(table, "table, " + kind, 20);

    // A floor tilted 3 degrees that a box pokes through by centimetres.
    scene::Scene tilted;
    tilted.meshes.push_back(scene::makePlane(6.0f, 6.0f, at({0, 0, 0}, 3.0f, {1, 0, 0})));
    tilted.meshes.push_back(scene::makeBox({0.5f, 0.5f, 0.5f}, at({0.0f, 0.2f, 1.0f})));
    tilted.lights.push_back(areaLight(type, {-0.5f, 2.0f, 0.5f}, 0.5f));
    expectCovered(tilted, "tilted floor, " + kind, 20);

    // A closed room of six quads lit by a ceiling panel, a box in it, and a crate half through
    // the floor into the room below.
    scene::Scene room;
    room.meshes.push_back(scene::makePlane(4.0f, 4.0f));                                           // floor
    room.meshes.push_back(scene::makePlane(4.0f, 4.0f, at({0, 3, 0}, 180.0f)));                  // ceiling
    room.meshes.push_back(scene::makePlane(4.0f, 3.0f, at({0, 1.5f, -2}, 90.0f)));               // back wall
    room.meshes.push_back(scene::makePlane(4.0f, 3.0f, at({0, 1.5f, 2}, -90.0f)));               // front wall
    room.meshes.push_back(scene::makePlane(3.0f, 4.0f, at({-2, 1.5f, 0}, -90.0f, {0, 0, 1})));   // left wall
    room.meshes.push_back(scene::makePlane(3.0f, 4.0f, at({2, 1.5f, 0}, 90.0f, {0, 0, 1})));     // right wall
    room.meshes.push_back(scene::makeBox({0.6f, 0.9f, 0.6f}, at({0.7f, 0.45f, -0.5f})));
    room.meshes.push_back(scene::makeBox({0.5f, 0.6f, 0.5f}, at({-0.8f, 0.0f, 0.6f})));
    room.lights.push_back(areaLight(type, {0.0f, 2.95f, 0.0f}, 0.8f));
    expectCovered(room, "room, " + kind, 20);

    // A light through the floor (docs/findings/graze_close_2.json): a panel standing 4 m from
    // a wall, a third of it below the floor's plane. The floor hides that third from all above
    // it, the wall included: the floor casts, though its plane has the light's centre on one
    // side. (A small box by the wall is the only other caster.)
    if (type != scene::LightType::kPoint) {
      scene::Scene through;
      through.meshes.push_back(scene::makePlane(8.0f, 8.0f));
      through.meshes.push_back(scene::makePlane(2.0f, 8.0f, at({4.0f, 1.0f, 0.0f}, 90.0f, {0, 0, 1})));  // wall
      through.meshes.push_back(scene::makeBox(glm::vec3(0.1f), at({3.8f, 0.05f, 3.5f})));
      scene::Light panel = areaLight(type, {0.0f, 0.1f, 0.0f}, 0.6f);
      panel.direction = {1, 0, 0};
      panel.up = {0, 1, 0};
      ASSERT_TRUE(panel.orthonormalize());
      through.lights.push_back(panel);
      expectCovered(through, "light through the floor, " + kind, 20);
    }

    // The same room over a cellar: its floor (a receiver only) lies past the room's floor,
    // which shadows all of it.
    room.meshes.push_back(scene::makePlane(4.0f, 4.0f, at({0, -2.5f, 0})));
    expectCovered(room, "room over a cellar, " + kind, 40);
  }
}

// Random shelves, tiles, tilted quads, boxes and sunk boxes, lights anywhere above.
TEST(ShadowRegion, HoldsEveryShadowedPointOnRandomScenes) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  for (int trial = 0; trial < 24; ++trial) {
    const scene::LightType type = trial % 3 == 0 ? scene::LightType::kRect
                                  : trial % 3 == 1 ? scene::LightType::kDisk
                                                   : scene::LightType::kPoint;
    scene::Scene s;
    s.meshes.push_back(scene::makePlane(12.0f, 12.0f));
    for (int k = 0; k < 8; ++k) {
      const glm::vec3 p(3.0f * u(rng), 1.2f + u(rng), 3.0f * u(rng));
      switch (k % 5) {
        case 0: s.meshes.push_back(scene::makePlane(0.8f, 0.8f, at(p))); break;
        case 1: s.meshes.push_back(scene::makePlane(0.8f, 0.8f, at(p, 50.0f * u(rng), {1, 0, 1}))); break;
        case 2: s.meshes.push_back(scene::makeBox(glm::vec3(0.4f), at(p))); break;
        case 3: s.meshes.push_back(scene::makeBox(glm::vec3(0.5f), at({p.x, 0.15f * u(rng), p.z}, 30.0f * u(rng)))); break;
        default: s.meshes.push_back(scene::makePlane(0.8f, 0.8f, at({p.x, 0.0f, p.z}))); break;  // a tile
      }
    }
    s.lights.push_back(areaLight(type, {1.5f * u(rng), 3.5f + 0.5f * u(rng), 1.5f * u(rng)}, 0.3f + 0.3f * (u(rng) + 1.0f)));
    expectCovered(s, "trial " + std::to_string(trial), 20);
  }
}

}  // namespace penumbra::shadow
