// Tests for shadow/light_view's faces: clipBox against analytic polytopes, which faces a
// region calls for, and that every point in front of a light belongs to exactly one face whose
// views (from the light's centre and from every sample point) hold it.
#include <gtest/gtest.h>

#include <random>

#include "shadow/light_view.h"

namespace penumbra::shadow {
namespace {

scene::Light ceilingPanel() {
  scene::Light l;
  l.type = scene::LightType::kRect;
  l.position = {0.0f, 2.78f, 0.0f};
  l.direction = {0.0f, -1.0f, 0.0f};
  l.up = {0.0f, 0.0f, -1.0f};
  l.size = {0.8f, 0.8f};
  return l;
}

Bounds3 box(glm::vec3 lo, glm::vec3 hi) {
  Bounds3 b;
  b.lo = lo;
  b.hi = hi;
  return b;
}

Bounds3 boundsOf(const std::vector<glm::vec3>& pts) {
  Bounds3 b;
  for (const glm::vec3& p : pts) b.extend(p);
  return b;
}

TEST(ClipBox, AHalfSpaceCutsTheUnitCubeAtItsPlane) {
  std::vector<glm::vec3> pts = clipBox(box({0, 0, 0}, {1, 1, 1}), {{{1, 0, 0}, {0.25f, 0, 0}}});
  Bounds3 b = boundsOf(pts);
  EXPECT_FLOAT_EQ(b.lo.x, 0.25f);
  EXPECT_FLOAT_EQ(b.hi.x, 1.0f);
  EXPECT_FLOAT_EQ(b.lo.y, 0.0f);
  EXPECT_FLOAT_EQ(b.hi.z, 1.0f);
}

TEST(ClipBox, ACornerCutIsATetrahedron) {
  // x + y + z <= 0.5 in the unit cube: the tetrahedron (0,0,0), (0.5,0,0), (0,0.5,0), (0,0,0.5).
  glm::vec3 n = -glm::normalize(glm::vec3(1));
  std::vector<glm::vec3> pts = clipBox(box({0, 0, 0}, {1, 1, 1}), {{n, glm::vec3(0.5f / 3.0f)}});
  ASSERT_FALSE(pts.empty());
  for (const glm::vec3& p : pts) EXPECT_LE(p.x + p.y + p.z, 0.5f + 1e-5f);
  Bounds3 b = boundsOf(pts);
  EXPECT_NEAR(b.hi.x, 0.5f, 1e-5f);
  EXPECT_NEAR(b.hi.y, 0.5f, 1e-5f);
  EXPECT_NEAR(b.hi.z, 0.5f, 1e-5f);
}

TEST(ClipBox, ThreePlanesMeetingInsideTheBoxGiveTheirVertex) {
  // A cone apex strictly inside the box: the vertex is on no face of the box.
  glm::vec3 a(0.5f);
  std::vector<HalfSpace> hs = {{{1, 0, 0}, a}, {{0, 1, 0}, a}, {{0, 0, 1}, a}};
  std::vector<glm::vec3> pts = clipBox(box({0, 0, 0}, {1, 1, 1}), hs);
  Bounds3 b = boundsOf(pts);
  EXPECT_NEAR(b.lo.x, 0.5f, 1e-6f);
  EXPECT_NEAR(b.lo.y, 0.5f, 1e-6f);
  EXPECT_NEAR(b.lo.z, 0.5f, 1e-6f);
}

TEST(ClipBox, DisjointHalfSpaceLeavesNothing) {
  EXPECT_TRUE(clipBox(box({0, 0, 0}, {1, 1, 1}), {{{1, 0, 0}, {2, 0, 0}}}).empty());
}

TEST(LightFaces, AnOpenRegionBelowTheLightKeepsOneFace) {
  scene::Light l = ceilingPanel();
  std::vector<LightFace> f = lightFaces(l, box({-2, 0, -2}, {2, 1, 2}));
  ASSERT_EQ(f.size(), 1u);
  EXPECT_EQ(f[0].kind, FaceKind::kSingle);
  EXPECT_NEAR(regionTan(l, box({-2, 0, -2}, {2, 1, 2})), 2.0f / 1.78f, 1e-4f);
}

TEST(LightFaces, ARoomReachingTheLightsPlaneGetsTheHemicube) {
  scene::Light l = ceilingPanel();
  const Bounds3 room = box({-2.5f, 0, -2}, {2.5f, 2.8f, 2});
  EXPECT_TRUE(std::isinf(regionTan(l, room)));
  std::vector<LightFace> f = lightFaces(l, room);
  ASSERT_EQ(f.size(), 5u);
  EXPECT_EQ(f[0].kind, FaceKind::kFront);
  // A region only on the light's +right side beside it: the front face and the right face.
  const glm::vec3 r = l.right();
  Bounds3 side = box(glm::min(r * 0.6f, r * 2.0f) + glm::vec3(0, 1.0f, 0) - glm::vec3(0, 0, 0.2f),
                     glm::max(r * 0.6f, r * 2.0f) + glm::vec3(0, 2.7f, 0) + glm::vec3(0, 0, 0.2f));
  std::vector<LightFace> g = lightFaces(l, side);
  ASSERT_EQ(g.size(), 2u);
  EXPECT_EQ(g[0].kind, FaceKind::kFront);
  EXPECT_EQ(g[1].kind, FaceKind::kRight);
}

// Every random point of a room in front of the light is owned by exactly one face (by its
// cone), and lies inside that face's views from the centre and from every light sample.
TEST(LightFaces, EveryPointInFrontOfTheLightIsInExactlyOneFaceAndItsViews) {
  scene::Light l = ceilingPanel();
  const Bounds3 room = box({-2.5f, 0, -2}, {2.5f, 2.8f, 2});
  std::vector<LightFace> faces = lightFaces(l, room);
  std::vector<glm::vec3> eyes = scene::lightSamples(l, 16, 1);
  std::vector<LightView> centres;
  std::vector<std::vector<LightView>> views;
  for (const LightFace& f : faces) {
    centres.push_back(fitLightView(l, f, l.position, room, 256));
    views.push_back(fitLightViews(l, f, eyes, room, 256));
  }
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  int tested = 0;
  for (int i = 0; i < 4000; ++i) {
    glm::vec3 p = room.lo + (room.hi - room.lo) * glm::vec3(u(rng), u(rng), u(rng));
    // Points within the light's size of it are near-field: the sample views may not hold them.
    if (glm::dot(p - l.position, l.direction) < 0.05f || glm::length(p - l.position) < 1.0f) continue;
    ++tested;
    int owners = 0, owner = -1;
    for (size_t f = 0; f < faces.size(); ++f) {
      bool in = true;
      for (const glm::vec3& m : faces[f].cone) in = in && glm::dot(m, p - l.position) >= 0.0f;
      if (in) owners += 1, owner = static_cast<int>(f);
    }
    // A point exactly on a boundary plane belongs to two; random points never are.
    ASSERT_EQ(owners, 1) << p.x << " " << p.y << " " << p.z;
    auto inside = [&](const LightView& v) {
      glm::vec4 c = v.viewProj * glm::vec4(p, 1.0f);
      return c.w > 0.0f && std::abs(c.x) <= c.w * (1.0f + 1e-5f) && std::abs(c.y) <= c.w * (1.0f + 1e-5f) &&
             c.z >= 0.0f && c.z <= c.w;
    };
    EXPECT_TRUE(inside(centres[owner])) << faceName(faces[owner].kind);
    for (const LightView& v : views[owner]) EXPECT_TRUE(inside(v)) << faceName(faces[owner].kind);
  }
  EXPECT_GT(tested, 2000);
}

// Under a light much wider than its height over the receivers (30 m, 1.5 m up: all five
// faces), a light point sees many receivers in other directions than those of the face owning
// them from the light's centre. Views fitted with ConeApex::kFromEye hold every (receiver,
// light point) pair in the first face whose cone from that point holds it, which is where
// accumulation looks it up (accum_vote.comp); with the centre's cones (the LAM's), two pairs in
// five are in no view of the receiver's face, and count as lit.
TEST(LightFaces, ViewsFittedToTheirEyesConesHoldEveryReceiverFromEveryLightPoint) {
  scene::Light l = ceilingPanel();
  l.position = {0.0f, 1.5f, 0.0f};
  l.size = {30.0f, 30.0f};
  const Bounds3 floor = box({-6.0f, 0.0f, -6.0f}, {6.0f, 0.4f, 6.0f});
  const std::vector<LightFace> faces = lightFaces(l, floor);
  ASSERT_EQ(faces.size(), 5u);
  const std::vector<glm::vec3> eyes = scene::lightSamples(l, 16, 1);
  std::vector<std::vector<LightView>> fromEye, fromCentre;
  for (const LightFace& f : faces) {
    fromEye.push_back(fitLightViews(l, f, eyes, floor, 256, ConeApex::kFromEye));
    fromCentre.push_back(fitLightViews(l, f, eyes, floor, 256));
  }
  auto inside = [](const LightView& v, const glm::vec3& p) {
    glm::vec4 c = v.viewProj * glm::vec4(p, 1.0f);
    return c.w > 0.0f && std::abs(c.x) <= c.w * (1.0f + 1e-5f) && std::abs(c.y) <= c.w * (1.0f + 1e-5f) &&
           c.z >= 0.0f && c.z <= c.w;
  };
  auto owner = [&](const glm::vec3& apex, const glm::vec3& p) {  // the first face whose cone holds p
    for (size_t f = 0; f < faces.size(); ++f) {
      bool in = true;
      for (const glm::vec3& m : faces[f].cone) in = in && glm::dot(m, p - apex) >= 0.0f;
      if (in) return static_cast<int>(f);
    }
    return -1;
  };
  std::mt19937 rng(11);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  int pairs = 0, missedFromCentre = 0;
  for (int i = 0; i < 1000; ++i) {
    const glm::vec3 p = floor.lo + (floor.hi - floor.lo) * glm::vec3(u(rng), u(rng), u(rng));
    const int centreOwner = owner(l.position, p);
    ASSERT_GE(centreOwner, 0);
    for (size_t e = 0; e < eyes.size(); ++e) {
      const int f = owner(eyes[e], p);
      ASSERT_GE(f, 0) << "no face owns the point from light point " << e;
      ++pairs;
      EXPECT_TRUE(inside(fromEye[f][e], p)) << faceName(faces[f].kind) << " view " << e << " at " << p.x << " "
                                            << p.y << " " << p.z;
      missedFromCentre += !inside(fromCentre[centreOwner][e], p);
    }
  }
  EXPECT_GT(missedFromCentre, pairs / 3);  // measured: 6,643 of the 16,000 pairs
}

// crossFacePoints bounds where one face's receivers can take another face's votes: every
// random point of the region in a face's centre view that some light point sees in another
// face's cone (the cube map's choice, as shaders/light_views.glsl kindOf makes it) projects into
// the texel rectangle of that pair's points in the face's centre view (Lam::voteRects_).
TEST(LightFaces, CrossFacePointsBoundWhereALightPointSeesAReceiverInAnotherFace) {
  struct Setup {
    scene::Light light;
    Bounds3 region;
    std::vector<Bounds3> boxes;
  };
  scene::Light wide = ceilingPanel();
  wide.position = {0.0f, 1.5f, 0.0f};
  wide.size = {30.0f, 30.0f};
  const Bounds3 floor = box({-6.0f, 0.0f, -6.0f}, {6.0f, 0.4f, 6.0f});
  const Bounds3 room = box({-2.5f, 0, -2}, {2.5f, 2.8f, 2});
  const std::vector<Bounds3> walls = {box({-2.5f, 0, -2}, {2.5f, 0, 2}),   box({-2.5f, 0, -2}, {-2.5f, 2.8f, 2}),
                                      box({2.5f, 0, -2}, {2.5f, 2.8f, 2}), box({-2.5f, 0, -2}, {2.5f, 2.8f, -2}),
                                      box({-2.5f, 0, 2}, {2.5f, 2.8f, 2})};
  int crossing = 0, outside = 0;  // pairs that cross; random points beyond their pair's rectangle
  for (const Setup& su : {Setup{wide, floor, {floor}}, Setup{ceilingPanel(), room, walls}}) {
    const scene::Light& l = su.light;
    const std::vector<LightFace> faces = lightFaces(l, su.region, su.boxes);
    const std::vector<glm::vec3> eyes = scene::lightSamples(l, 16, 1);
    const glm::vec3 r = l.right(), up = l.upOrtho(), n = l.direction;
    auto kindFrom = [&](const glm::vec3& eye, const glm::vec3& p) {
      const glm::vec3 d(glm::dot(r, p - eye), glm::dot(up, p - eye), glm::dot(n, p - eye));
      const float ax = std::abs(d.x), ay = std::abs(d.y);
      if (d.z < 0.0f) return FaceKind::kSingle;  // behind the light's plane: no face's
      if (d.z >= std::max(ax, ay)) return FaceKind::kFront;
      if (ax >= ay) return d.x >= 0.0f ? FaceKind::kRight : FaceKind::kLeft;
      return d.y >= 0.0f ? FaceKind::kUp : FaceKind::kDown;
    };
    std::mt19937 rng(5);
    std::uniform_real_distribution<float> u(0.0f, 1.0f);
    for (const LightFace& f : faces) {
      const LightView centre = fitLightView(l, f, l.position, su.region, 256);
      auto texel = [&](const glm::vec3& p) {
        const glm::vec4 c = centre.viewProj * glm::vec4(p, 1.0f);
        return (glm::vec2(c) / c.w * 0.5f + 0.5f) * 256.0f;
      };
      for (const LightFace& g : faces) {
        if (&f == &g) continue;
        glm::vec2 lo(kInfinity), hi(-kInfinity);
        for (const glm::vec3& p : crossFacePoints(l, centre, g.kind, su.boxes, su.region.diagonal()))
          lo = glm::min(lo, texel(p)), hi = glm::max(hi, texel(p));
        for (int i = 0; i < 2000; ++i) {
          const Bounds3& b = su.boxes[i % su.boxes.size()];  // points on the receivers
          const glm::vec3 p = b.lo + (b.hi - b.lo) * glm::vec3(u(rng), u(rng), u(rng));
          const glm::vec4 c = centre.viewProj * glm::vec4(p, 1.0f);
          if (!(c.w > 0.0f && std::abs(c.x) <= c.w && std::abs(c.y) <= c.w && c.z >= 0.0f && c.z <= c.w)) continue;
          const glm::vec2 t = texel(p);
          const bool inRect = t.x >= lo.x - 1e-3f && t.x <= hi.x + 1e-3f && t.y >= lo.y - 1e-3f && t.y <= hi.y + 1e-3f;
          outside += !inRect;
          for (const glm::vec3& e : eyes) {
            if (kindFrom(e, p) != g.kind) continue;
            ++crossing;
            EXPECT_TRUE(inRect) << faceName(f.kind) << " <- " << faceName(g.kind) << " at " << p.x << " " << p.y
                                << " " << p.z;
            break;
          }
        }
      }
    }
  }
  EXPECT_GT(crossing, 500);
  EXPECT_GT(outside, 5000);  // the rectangles leave most of the room's faces out
}

// The plan takes votes from each light point's faces only where the light reaches farther
// from its centre than the front face's nearest receivers: under the 30 m light 1.5 m over a
// floor, not under the room's 0.8 m panel (walls 2.5 m off, floor 2.78 m down), and never with
// one face.
TEST(LightFaces, VotesComeFromEachLightPointsFacesOnlyUnderALightWiderThanItsDistance) {
  scene::Light wide = ceilingPanel();
  wide.position = {0.0f, 1.5f, 0.0f};
  wide.size = {30.0f, 30.0f};
  const Bounds3 floor = box({-6.0f, 0.0f, -6.0f}, {6.0f, 0.4f, 6.0f});
  EXPECT_TRUE(votesFromPointFaces(wide, lightFaces(wide, floor), floor));
  wide.size = {0.8f, 0.8f};  // the same region under a small light: its receivers 1.1 m away
  EXPECT_FALSE(votesFromPointFaces(wide, lightFaces(wide, floor), floor));
  const scene::Light panel = ceilingPanel();
  const Bounds3 room = box({-2.5f, 0, -2}, {2.5f, 2.8f, 2});
  const std::vector<Bounds3> walls = {box({-2.5f, 0, -2}, {2.5f, 0, 2}),      box({-2.5f, 0, -2}, {-2.5f, 2.8f, 2}),
                                      box({2.5f, 0, -2}, {2.5f, 2.8f, 2}),    box({-2.5f, 0, -2}, {2.5f, 2.8f, -2}),
                                      box({-2.5f, 0, 2}, {2.5f, 2.8f, 2})};  // floor and walls
  const std::vector<LightFace> faces = lightFaces(panel, room, walls);
  ASSERT_GT(faces.size(), 1u);
  EXPECT_FALSE(votesFromPointFaces(panel, faces, room));  // the walls' feet in its cone: 2.5 m down
  const Bounds3 below = box({-0.5f, 0.0f, -0.5f}, {0.5f, 0.5f, 0.5f});
  EXPECT_FALSE(votesFromPointFaces(panel, lightFaces(panel, below), below));  // one face
}

// The texel budget by footprint: the face whose texels are widest on its farthest receivers
// keeps the resolution, the others get the same footprint there (worked by hand), with a floor.
TEST(FaceResolutions, GiveEveryFaceTheWidestFacesFootprintOnItsFarthestReceivers) {
  auto view = [](float texelAngle, float far) {
    LightView v;
    v.texelAngle = texelAngle;
    v.farPlane = far;
    return v;
  };
  // Footprints 0.0112, 0.008 and 0.001 m: 512, 512 * 0.008 / 0.0112 = 365.7 -> 366, and
  // 45.7 -> the floor of 64.
  EXPECT_EQ(faceResolutions({view(0.004f, 2.8f), view(0.004f, 2.0f), view(0.001f, 1.0f)}, 512),
            (std::vector<int>{512, 366, 64}));
  // Order does not matter; equal footprints keep the resolution; one face keeps it.
  EXPECT_EQ(faceResolutions({view(0.002f, 2.0f), view(0.004f, 2.0f)}, 256), (std::vector<int>{128, 256}));
  EXPECT_EQ(faceResolutions({view(0.004f, 1.0f), view(0.002f, 2.0f)}, 100), (std::vector<int>{100, 100}));
  EXPECT_EQ(faceResolutions({view(0.01f, 3.0f)}, 512), (std::vector<int>{512}));
  // Below the floor the resolution itself is the most a face gets.
  EXPECT_EQ(faceResolutions({view(0.01f, 3.0f), view(0.001f, 1.0f)}, 32), (std::vector<int>{32, 32}));
}

// In the room the faces' footprints follow their receivers: walls nearer the light than the
// floor get fewer texels than the front face, none more than the LAM size.
TEST(FaceResolutions, InARoomTheFrontFaceKeepsTheSizeAndTheNearWallsGetLess) {
  scene::Light l = ceilingPanel();
  const Bounds3 room = box({-2.6f, -0.1f, -2.1f}, {2.6f, 2.9f, 2.1f});
  std::vector<LightFace> f = lightFaces(l, room);
  ASSERT_EQ(f.size(), 5u);
  std::vector<LightView> centres;
  for (const LightFace& face : f) centres.push_back(fitLightView(l, face, l.position, room, 512));
  std::vector<int> r = faceResolutions(centres, 512);
  ASSERT_EQ(r.size(), 5u);
  EXPECT_EQ(r[0], 512);  // the floor, 2.8 m below: the widest footprint
  // up / down face the walls 2.1 m away (z), right / left those 2.6 m away (x): nearer walls,
  // smaller footprints, fewer texels; symmetric pairs equal.
  EXPECT_EQ(r[1], r[2]);
  EXPECT_EQ(r[3], r[4]);
  EXPECT_LT(r[3], r[1]);
  EXPECT_LT(r[1], 512);
}

TEST(LightFaces, APointLightKeepsOneFace) {
  scene::Light l = ceilingPanel();
  l.type = scene::LightType::kPoint;
  EXPECT_EQ(lightFaces(l, box({-2.5f, 0, -2}, {2.5f, 2.8f, 2})).size(), 1u);
}

}  // namespace
}  // namespace penumbra::shadow
