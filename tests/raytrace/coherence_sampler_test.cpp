// sampleLight's batched rays (candidates as one batch, contradictions propagated in waves)
// against the one-ray-at-a-time sampler they replaced (queue_sampler.h): identical outputs.
#include "raytrace/coherence_sampler.h"

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstdio>

#include "queue_sampler.h"
#include "raytrace/embree_scene.h"
#include "raytrace/image_tracer.h"
#include "scene/shapes.h"
#include "test_scenes.h"

namespace penumbra::raytrace {
namespace {

using testing::TestScene;

// Counts the pixels whose channel c differs in any bit between a and b (same size).
int differingPixels(const Image& a, const Image& b, int c) {
  int n = 0;
  for (int y = 0; y < a.height(); ++y)
    for (int x = 0; x < a.width(); ++x) n += a.at(x, y, c) != b.at(x, y, c);
  return n;
}

// Both samplers on the same tracer, cells and settings; every output must be the same.
void expectSameAsQueueSampler(const ShadowTracer& tracer, const TestScene& t, int cellsPerSide,
                              const CoherenceSettings& settings, const std::string& what) {
  LightCells cells(t.light, cellsPerSide, 1);
  VisibilityResult batched, queued;
  sampleLight(tracer, cells, t.receivers, 1.0f, settings, batched, {});
  testing::queueSampleLight(tracer, cells, t.receivers, 1.0f, settings, queued, {});
  std::printf("[%s %s, %d^2 cells] rays/pixel %.2f (queue sampler %.2f)\n", t.name.c_str(), what.c_str(), cellsPerSide,
              batched.stats.raysPerPixelMean, queued.stats.raysPerPixelMean);
  EXPECT_EQ(batched.stats.raysTotal, queued.stats.raysTotal) << t.name << " " << what;
  EXPECT_EQ(batched.stats.raysPerPixelMax, queued.stats.raysPerPixelMax) << t.name << " " << what;
  EXPECT_EQ(batched.stats.shadedPixels, queued.stats.shadedPixels) << t.name << " " << what;
  for (int c = 0; c < 2; ++c) {
    EXPECT_EQ(differingPixels(batched.attenuation, queued.attenuation, c), 0) << t.name << " " << what << " ATT " << c;
    EXPECT_EQ(differingPixels(batched.irradianceRatio, queued.irradianceRatio, c), 0)
        << t.name << " " << what << " ratio " << c;
  }
  EXPECT_EQ(differingPixels(batched.raysPerPixel, queued.raysPerPixel, 0), 0) << t.name << " " << what << " rays";
}

// The sampler's variants: the default, the paper's rule, a boundary stride, small tiles (many
// restarts), brute force.
std::vector<std::pair<std::string, CoherenceSettings>> variants() {
  std::vector<std::pair<std::string, CoherenceSettings>> v;
  v.push_back({"default", CoherenceSettings{}});
  CoherenceSettings paper;
  paper.borderRule = BorderRule::kAll;
  paper.twoNeighbourPrediction = false;
  v.push_back({"paper rule", paper});
  CoherenceSettings boundary;
  boundary.boundaryStride = 3;
  v.push_back({"boundary stride 3", boundary});
  CoherenceSettings tiles;
  tiles.tileSize = 5;
  v.push_back({"5 x 5 tiles", tiles});
  CoherenceSettings brute;
  brute.enabled = false;
  v.push_back({"brute force", brute});
  return v;
}


class BatchedSampler : public ::testing::TestWithParam<testing::SceneCase> {};

// Through Embree: the batched sampler's rays go as packets (occludedMany), the queue sampler's
// one by one (occluded), so this also holds Embree's packets to its single rays.
TEST_P(BatchedSampler, MatchesTheQueueSamplerOnEmbree) {
  TestScene t = GetParam().make(48);
  EmbreeScene embree(t.scene);
  EmbreeTracer tracer(embree);
  for (const auto& [name, settings] : variants())
    for (int cellsPerSide : {16, 7}) expectSameAsQueueSampler(tracer, t, cellsPerSide, settings, name);
}

INSTANTIATE_TEST_SUITE_P(Scenes, BatchedSampler,
                         ::testing::ValuesIn(testing::kSceneCases),
                         [](const ::testing::TestParamInfo<testing::SceneCase>& i) { return std::string(i.param.name); });

// Shaft culling (the tracer holding an OccluderBvh) against the same sampler without it and
// against brute force: a pixel either comes out bit for bit as without culling, or it was
// answered by culling, with no ray, and then bit for bit as brute force (every cell traced).
struct CullingRun {
  VisibilityResult culled, unculled, brute;
  int answeredByCulling = 0;  // pixels with rays without culling and none with it
};
CullingRun runWithAndWithoutCulling(const TestScene& t, int cellsPerSide) {
  EmbreeScene embree(t.scene);
  EmbreeTracer plain(embree), culling(embree, &embree.occluders());
  LightCells cells(t.light, cellsPerSide, 1);
  CullingRun r;
  CoherenceSettings on, off, brute;
  off.shaftCulling = false;
  brute.enabled = false;
  sampleLight(culling, cells, t.receivers, 1.0f, on, r.culled, {});
  sampleLight(culling, cells, t.receivers, 1.0f, off, r.unculled, {});
  sampleLight(plain, cells, t.receivers, 1.0f, brute, r.brute, {});
  const Image &a = r.culled.attenuation, &b = r.unculled.attenuation, &f = r.brute.attenuation;
  for (int y = 0; y < a.height(); ++y)
    for (int x = 0; x < a.width(); ++x) {
      bool asWithout = r.culled.raysPerPixel.at(x, y, 0) == r.unculled.raysPerPixel.at(x, y, 0);
      bool asBrute = r.culled.raysPerPixel.at(x, y, 0) == 0.0f;
      for (int c = 0; c < 2; ++c) {
        asWithout = asWithout && a.at(x, y, c) == b.at(x, y, c) &&
                    r.culled.irradianceRatio.at(x, y, c) == r.unculled.irradianceRatio.at(x, y, c);
        asBrute = asBrute && a.at(x, y, c) == f.at(x, y, c) &&
                  r.culled.irradianceRatio.at(x, y, c) == r.brute.irradianceRatio.at(x, y, c);
      }
      EXPECT_TRUE(asWithout || asBrute) << t.name << " pixel " << x << ", " << y << ": ATT " << a.at(x, y, 0)
                                        << " (without culling " << b.at(x, y, 0) << ", brute force "
                                        << f.at(x, y, 0) << ")";
      r.answeredByCulling += r.culled.raysPerPixel.at(x, y, 0) == 0.0f && r.unculled.raysPerPixel.at(x, y, 0) > 0.0f;
    }
  EXPECT_LE(r.answeredByCulling, r.culled.stats.unblockedPixels) << t.name;
  EXPECT_LE(r.culled.stats.unblockedPixels, r.culled.stats.shadedPixels) << t.name;
  EXPECT_EQ(r.unculled.stats.unblockedPixels, 0) << t.name;
  std::printf("[%s, %d^2 cells] shaft culling: %lld of %lld shaded pixels without rays; rays/pixel %.2f (without "
              "culling %.2f)\n",
              t.name.c_str(), cellsPerSide, static_cast<long long>(r.culled.stats.unblockedPixels),
              static_cast<long long>(r.culled.stats.shadedPixels), r.culled.stats.raysPerPixelMean,
              r.unculled.stats.raysPerPixelMean);
  return r;
}

TEST_P(BatchedSampler, ShaftCullingAnswersExactlyWhereItAnswers) {
  for (int cellsPerSide : {16, 7}) runWithAndWithoutCulling(GetParam().make(64), cellsPerSide);
}

// Where the floor around a shadow is lit, culling answers its tiles: on the square occluder's
// floor (4 x 4 m around a 1 m shadow), most of it, with fewer rays in all.
TEST(BatchedSampler, ShaftCullingAnswersTheLitFloorWithoutRays) {
  CullingRun r = runWithAndWithoutCulling(testing::squareOccluderScene(64), 16);
  EXPECT_GT(r.culled.stats.unblockedPixels, r.culled.stats.shadedPixels / 3);
  EXPECT_LT(r.culled.stats.raysTotal, r.unculled.stats.raysTotal);
}

// A plate just past the shadow rays' ends, under a light 3 m up: Embree's float ray (its
// direction q - o rounded, its hit distance within ulps) still hits a plate one float step past
// the exact end o + kSegmentEnd (q - o), so the shaft must reach past it (a red-team pass found
// y = 2.9997, written as 0.9999 of the light's height, answered lit by culling where brute force
// saw the plate). Each height from the float nearest the rays' end upwards must come out as
// brute force's wherever culling answered; a plate halfway between the rays' ends and the light
// (which no ray reaches, like a lamp's own housing) must still be culled.
TEST(BatchedSampler, ShaftCullingSeesAPlateJustPastTheRaysEnds) {
  const float end = EmbreeScene::kSegmentEnd * 3.0f;
  std::vector<float> heights{2.9997f};
  for (float y = end, k = 0; k < 4; ++k, y = std::nextafter(y, 4.0f)) heights.push_back(y);
  const float halfway = 0.5f * (end + 3.0f);
  heights.push_back(halfway);
  for (float y : heights) {
    TestScene t = testing::squareOccluderScene(8);
    t.name = "plate at y = " + std::to_string(y);
    t.scene.meshes.push_back(scene::makePlane(4, 4, glm::translate(glm::mat4(1.0f), glm::vec3(0, y, 0))));
    t.receivers = testing::gridReceivers(-3, 3, -3, 3, 0, 96, 96);  // tiles of 0.5 m: most clear the square
    CullingRun r = runWithAndWithoutCulling(t, 16);
    if (y == halfway) {
      EXPECT_GT(r.culled.stats.unblockedPixels, r.culled.stats.shadedPixels / 2) << t.name;
    }
  }
}

// The widest visibility images (64 cells per row: every bit of a CellRow) and a single cell.
TEST(BatchedSampler, MatchesTheQueueSamplerAtTheCellLimits) {
  TestScene t = testing::widePenumbraScene(24);
  EmbreeScene embree(t.scene);
  EmbreeTracer tracer(embree);
  for (int cellsPerSide : {64, 1}) expectSameAsQueueSampler(tracer, t, cellsPerSide, CoherenceSettings{}, "default");
}

// The image tracer has no packets (ShadowTracer's default occludedMany, one by one): the
// batched sampler takes its batches through it to the same result.
TEST(BatchedSampler, MatchesTheQueueSamplerOnTheImageTracer) {
  TestScene t = testing::widePenumbraScene(48);
  EmbreeScene embree(t.scene);
  DepthImageSettings ds;
  ds.resolution = 256;
  ImageTracer tracer(buildDepthImages(embree, t.scene, t.light, t.receivers, ds, {}));
  expectSameAsQueueSampler(tracer, t, 16, CoherenceSettings{}, "image tracer");
}

// A tracer that counts its calls: the candidates and every wave are one occludedMany each, so
// the coherent sampler makes no single-ray calls.
class CountingTracer final : public ShadowTracer {
 public:
  explicit CountingTracer(const EmbreeScene& scene) : exact_(scene) {}
  bool occluded(const glm::vec3& origin, const glm::vec3& lightPoint) const override {
    ++singles;
    return exact_.occluded(origin, lightPoint);
  }
  void occludedMany(const glm::vec3& origin, std::span<const glm::vec3> lightPoints,
                    std::span<uint8_t> out) const override {
    ++batches;
    rays += lightPoints.size();
    exact_.occludedMany(origin, lightPoints, out);
  }
  mutable std::atomic<long> singles{0}, batches{0}, rays{0};

 private:
  EmbreeTracer exact_;
};

TEST(BatchedSampler, TracesInBatches) {
  TestScene t = testing::widePenumbraScene(48);
  EmbreeScene embree(t.scene);
  CountingTracer tracer(embree);
  LightCells cells(t.light, 16, 1);
  VisibilityResult out;
  sampleLight(tracer, cells, t.receivers, 1.0f, CoherenceSettings{}, out, {});
  std::printf("%ld rays in %ld batches (%.1f per batch, %.2f batches per pixel), %ld single rays\n", tracer.rays.load(),
              tracer.batches.load(), static_cast<double>(tracer.rays) / tracer.batches,
              static_cast<double>(tracer.batches) / out.stats.shadedPixels, tracer.singles.load());
  EXPECT_EQ(tracer.singles, 0);
  EXPECT_EQ(static_cast<uint64_t>(tracer.rays), out.stats.raysTotal);
  EXPECT_LT(tracer.rays, 40 * out.stats.shadedPixels);  // coherent: far below 256 rays per pixel
}

}  // namespace
}  // namespace penumbra::raytrace
