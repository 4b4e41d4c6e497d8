// Depth images and the image-based tracer: geometry of the views, and light leaks per ray
// against Embree on the test scenes.
#include "raytrace/image_tracer.h"

#include <gtest/gtest.h>

#include "raytrace/light_cells.h"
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
