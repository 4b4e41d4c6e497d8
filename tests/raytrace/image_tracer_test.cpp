// Depth images and the image-based tracer: geometry of the views, and light leaks per ray
// against Embree on the test scenes.
#include "raytrace/image_tracer.h"

#include <gtest/gtest.h>

#include "raytrace/light_cells.h"
#include "raytrace/primary_hits.h"
#include "scene/load.h"
#include "scene/shapes.h"
#include "test_scenes.h"

namespace penumbra::raytrace {
namespace {

TEST(DepthImages, ViewpointsSitAtCornerCellCentres) {
  auto v = depthViewpoints(4, 16, 1);
  ASSERT_EQ(v.size(), 4u);
  EXPECT_EQ(v[0], glm::vec2(1.0f / 32));
  EXPECT_EQ(v[1], glm::vec2(31.0f / 32));
  EXPECT_EQ(depthViewpoints(1, 16, 1)[0], glm::vec2(0.5f));
  auto many = depthViewpoints(9, 16, 1);
  ASSERT_EQ(many.size(), 9u);
  for (const glm::vec2& u : many) EXPECT_TRUE(u.x > 0 && u.x < 1 && u.y > 0 && u.y < 1);
}

TEST(DepthImages, StoreLinearDepthAlongTheLightAxisAsExactPlanes) {
  testing::TestScene t = testing::squareOccluderScene(32);
  EmbreeScene embree(t.scene);
  DepthImageSettings ds;
  ds.resolution = 128;
  std::vector<DepthImage> images = buildDepthImages(embree, t.scene, t.light, t.receivers, ds, {});
  ASSERT_EQ(images.size(), 4u);
  for (const DepthImage& img : images) {
    ASSERT_FALSE(img.empty);
    EXPECT_NEAR(img.zNear, 0.02f * 3.0f, 1e-3f);
    int floor = 0, occluder = 0;
    for (int j = 0; j < img.resolution; ++j)
      for (int i = 0; i < img.resolution; ++i) {
        float z = img.depth(i, j);
        if (std::abs(z - 3.0f) < 1e-4f) ++floor;  // light at y = 3 looking down: floor at z = 3
        else if (std::abs(z - 2.0f) < 1e-4f) ++occluder;
        else ADD_FAILURE() << "unexpected depth " << z;
        // Planar geometry seen straight down: no gradient in 1/z.
        EXPECT_NEAR(img.texel(i, j).gx, 0.0f, 1e-6f);
      }
    EXPECT_GT(occluder, 100);
    EXPECT_GT(floor, occluder);
    // The frustum covers every receiver.
    for (const glm::vec3& p : t.receivers.position) {
      glm::vec3 q = img.toView(p);
      EXPECT_GE(q.x / q.z, img.tanLo.x);
      EXPECT_LE(q.x / q.z, img.tanHi.x);
    }
    // Pyramid: the top node bounds everything; planar floor nodes exist.
    const DepthImage::Node& top = img.node(img.levelCount() - 1, 0, 0);
    EXPECT_NEAR(top.range.minW, 1.0f / 3.0f, 1e-5f);
    EXPECT_NEAR(top.range.maxW, 1.0f / 2.0f, 1e-5f);
  }
}

// Per ray: the image tracer against Embree on the same (receiver, cell) pairs. A leak is a ray
// Embree finds blocked that the images let through.
TEST(ImageTracer, LightLeaksAgainstEmbree) {
  for (auto make : {testing::squareOccluderScene, testing::wireScene, testing::leafScene,
                    testing::boxOnPlaneScene, testing::widePenumbraScene}) {
    testing::TestScene t = make(48);
    EmbreeScene embree(t.scene);
    ImageTracer image(buildDepthImages(embree, t.scene, t.light, t.receivers, DepthImageSettings{}, {}));
    EmbreeTracer exact(embree);
    LightCells cells(t.light, 16, 1);
    long rays = 0, blocked = 0, leaks = 0, falseBlocks = 0;
    for (size_t k = 0; k < t.receivers.pixelCount(); ++k) {
      if (!t.receivers.covered[k] || !inFrontOfLight(t.light, t.receivers.position[k])) continue;
      glm::vec3 o = shadowRayOrigin(t.receivers, k);
      for (const glm::vec3& l : cells.points()) {
        if (belowSurface(t.receivers.position[k], t.receivers.normal[k], l)) continue;  // never traced
        bool e = exact.occluded(o, l), i = image.occluded(o, l);
        ++rays;
        blocked += e;
        leaks += e && !i;
        falseBlocks += i && !e;
      }
    }
    double leakRate = static_cast<double>(leaks) / rays, falseRate = static_cast<double>(falseBlocks) / rays;
    std::printf("[%s] %ld rays, %ld blocked: leaks %ld (%.4f%% of rays, %.3f%% of blocked), false blocks %ld (%.4f%%)\n",
                t.name.c_str(), rays, blocked, leaks, 100 * leakRate, 100.0 * leaks / std::max(blocked, 1L), falseBlocks,
                100 * falseRate);
    EXPECT_LE(leakRate, 0.002) << t.name;
    EXPECT_LE(static_cast<double>(leaks) / std::max(blocked, 1L), 0.02) << t.name;
    EXPECT_LE(falseRate, 0.002) << t.name;
  }
}

// scenes/room.json (a closed room under a 0.8 m ceiling panel: walls up to the ceiling, a
// shelf and a box beside the light) seen from its camera: receivers on every wall.
struct RoomCase {
  scene::Scene scene;
  Receivers receivers;
};
RoomCase roomCase(int w, int h) {
  RoomCase c{scene::loadScene(std::string(PENUMBRA_SOURCE_DIR) + "/scenes/room.json"), {}};
  c.receivers = primaryHits(EmbreeScene(c.scene), c.scene.camera, w, h);
  return c;
}

// Leaks and false blocks of `image` against Embree over every traced (receiver, cell) pair.
struct RayErrors {
  long rays = 0, blocked = 0, leaks = 0, falseBlocks = 0;
};
RayErrors rayErrors(const ShadowTracer& image, const EmbreeScene& embree, const scene::Light& light,
                    const Receivers& recv, int cellsPerSide) {
  EmbreeTracer exact(embree);
  LightCells cells(light, cellsPerSide, 1);
  RayErrors r;
  for (size_t k = 0; k < recv.pixelCount(); ++k) {
    if (!recv.covered[k] || !inFrontOfLight(light, recv.position[k])) continue;
    glm::vec3 o = shadowRayOrigin(recv, k);
    for (const glm::vec3& l : cells.points()) {
      if (belowSurface(recv.position[k], recv.normal[k], l)) continue;  // never traced
      bool e = exact.occluded(o, l), i = image.occluded(o, l);
      ++r.rays;
      r.blocked += e;
      r.leaks += e && !i;
      r.falseBlocks += i && !e;
    }
  }
  return r;
}

// In a room each viewpoint looks through the five faces of the hemicube around the light's
// normal (the render plan's rule), each window inside the face's own cone, and the faces share
// the viewpoint's texel budget; --single-view keeps one image per viewpoint.
TEST(DepthImages, ARoomSplitsEachViewpointIntoHemicubeFacesWithinItsTexelBudget) {
  RoomCase room = roomCase(80, 60);
  const scene::Light& light = room.scene.lights[0];
  EmbreeScene embree(room.scene);
  DepthImageSettings ds;
  ds.resolution = 256;
  std::vector<DepthImage> images = buildDepthImages(embree, room.scene, light, room.receivers, ds, {});
  ASSERT_EQ(images.size(), 20u);
  for (int g = 0; g < 4; ++g) {
    long texels = 0;
    int seen = 0;
    for (int f = 0; f < 5; ++f) {
      const DepthImage& img = images[5 * g + f];
      EXPECT_EQ(img.group, g);
      EXPECT_EQ(img.viewpoint, images[5 * g].viewpoint);
      EXPECT_NE(img.face, shadow::FaceKind::kSingle);
      if (img.empty) continue;
      ++seen;
      texels += static_cast<long>(img.resolution) * img.resolution;
      // The window lies in the face's cone, up to its two texels of padding.
      const glm::vec2 lo = img.face == shadow::FaceKind::kFront ? glm::vec2(-1.0f) : glm::vec2(-1.0f, 0.0f);
      const glm::vec2 pad = 3.0f * (img.tanHi - img.tanLo) / static_cast<float>(img.resolution);
      EXPECT_GE(img.tanLo.x, lo.x - pad.x);
      EXPECT_GE(img.tanLo.y, lo.y - pad.y);
      EXPECT_LE(img.tanHi.x, 1.0f + pad.x);
      EXPECT_LE(img.tanHi.y, 1.0f + pad.y);
      EXPECT_NEAR(glm::length(img.forward), 1.0f, 1e-5f);
      EXPECT_NEAR(glm::dot(img.forward, img.up), 0.0f, 1e-5f);
      EXPECT_NEAR(glm::dot(img.forward, img.right), 0.0f, 1e-5f);
      EXPECT_NEAR(glm::dot(img.up, img.right), 0.0f, 1e-5f);
    }
    // Walls all round: every face sees something; the budget is one 256^2 image's (rounding).
    EXPECT_EQ(seen, 5) << "viewpoint " << g;
    EXPECT_NEAR(static_cast<double>(texels), 256.0 * 256.0, 0.03 * 256.0 * 256.0) << "viewpoint " << g;
  }
  ds.singleView = true;
  std::vector<DepthImage> single = buildDepthImages(embree, room.scene, light, room.receivers, ds, {});
  ASSERT_EQ(single.size(), 4u);
  for (const DepthImage& img : single) EXPECT_EQ(img.face, shadow::FaceKind::kSingle);
  // An open scene keeps one image per viewpoint.
  testing::TestScene open = testing::boxOnPlaneScene(16);
  EmbreeScene openEmbree(open.scene);
  EXPECT_EQ(buildDepthImages(openEmbree, open.scene, open.light, open.receivers, DepthImageSettings{}, {}).size(), 4u);
}

// Per ray in the room, against Embree: through the faces, leaks and false blocks stay as rare
// as in the open test scenes; one image per viewpoint (its texels stretched over walls seen
// from the light's plane) lets far more through.
TEST(ImageTracer, InARoomTheFacesKeepLeaksRare) {
  RoomCase room = roomCase(96, 72);
  const scene::Light& light = room.scene.lights[0];
  EmbreeScene embree(room.scene);
  DepthImageSettings ds;
  ImageTracer faces(buildDepthImages(embree, room.scene, light, room.receivers, ds, {}));
  ds.singleView = true;
  ImageTracer single(buildDepthImages(embree, room.scene, light, room.receivers, ds, {}));
  const RayErrors f = rayErrors(faces, embree, light, room.receivers, 8);
  const RayErrors s = rayErrors(single, embree, light, room.receivers, 8);
  for (auto [name, r] : {std::pair{"faces", f}, std::pair{"single view", s}})
    std::printf("[room, %s] %ld rays, %ld blocked: leaks %ld (%.4f%%), false blocks %ld (%.4f%%)\n", name, r.rays,
                r.blocked, r.leaks, 100.0 * r.leaks / r.rays, r.falseBlocks, 100.0 * r.falseBlocks / r.rays);
  ASSERT_GT(f.blocked, f.rays / 20);  // the room shadows a fair part of its rays (8%)
  EXPECT_LE(static_cast<double>(f.leaks) / f.rays, 0.002);
  EXPECT_LE(static_cast<double>(f.falseBlocks) / f.rays, 0.002);
  EXPECT_LT(f.leaks + f.falseBlocks, (s.leaks + s.falseBlocks) / 4);
}

TEST(ImageTracer, SegmentsOutsideEveryFrustumAreUnblocked) {
  testing::TestScene t = testing::squareOccluderScene(16);
  EmbreeScene embree(t.scene);
  ImageTracer image(buildDepthImages(embree, t.scene, t.light, t.receivers, DepthImageSettings{}, {}));
  // Far to the side of everything the images saw, and a segment under the occluder.
  EXPECT_FALSE(image.occluded({40, 0.1f, 0}, {40.2f, 2.9f, 0}));
  EXPECT_TRUE(image.occluded({0, 1e-3f, 0}, {0, 2.999f, 0}));
  EXPECT_FALSE(image.occluded({1.9f, 1e-3f, 1.9f}, {0.5f, 2.999f, 0.5f}));
}

}  // namespace
}  // namespace penumbra::raytrace
