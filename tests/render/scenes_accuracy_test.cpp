// LAM accuracy on the scenes a user opens (scenes/*.json), N = 256 and a 512 x 512 LAM,
// against the Embree reference traced from the same G-buffer points: mean |ATT error| over
// pixels away from silhouettes <= 0.01, and <= 0.03 over penumbra pixels.
#include <gtest/gtest.h>

#include "hard_cases_common.h"
#include "scene/load.h"

namespace penumbra::test {

namespace {

// A pixel away from silhouettes: its 3 x 3 neighbours are covered and lie on its surface's
// tangent plane within a quarter of the distance to them (no depth jump, no crease).
bool awayFromSilhouettes(const Image& pos, const Image& nrm, int x, int y) {
  if (x < 1 || y < 1 || x + 1 >= pos.width() || y + 1 >= pos.height()) return false;
  glm::vec3 p(pos.at(x, y, 0), pos.at(x, y, 1), pos.at(x, y, 2));
  glm::vec3 n(nrm.at(x, y, 3), nrm.at(x, y, 4), nrm.at(x, y, 5));
  for (int dy = -1; dy <= 1; ++dy)
    for (int dx = -1; dx <= 1; ++dx) {
      if (pos.at(x + dx, y + dy, 3) == 0.0f) return false;
      glm::vec3 q(pos.at(x + dx, y + dy, 0), pos.at(x + dx, y + dy, 1), pos.at(x + dx, y + dy, 2));
      float dist = glm::length(q - p);
      if (std::abs(glm::dot(n, q - p)) > 0.25f * dist + 1e-7f) return false;
    }
  return true;
}

class SceneAccuracy : public ::testing::TestWithParam<const char*> {};

}  // namespace

TEST_P(SceneAccuracy, LamMatchesTheReferenceAwayFromSilhouettes) {
  scene::Scene s = scene::loadScene(std::string(PENUMBRA_SOURCE_DIR) + "/scenes/" + GetParam() + ".json");
  shadow::ShadowSettings lam = hc::settingsFor(shadow::Method::kLam);
  lam.lightSamples = 256;
  lam.lamSize = 512;
  shadow::ShadowSettings ref = hc::settingsFor(shadow::Method::kRaytrace);
  ref.lightCells = 16;
  const int w = 160, h = 90;
  hc::Frame a = hc::renderAny(s, lam, w, h);
  hc::Frame r = hc::renderAny(s, ref, w, h);
  double sum = 0.0, penSum = 0.0;
  int n = 0, pen = 0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      if (!awayFromSilhouettes(r.positions, r.normals, x, y)) continue;
      double ref0 = r.att.at(x, y, 0), err = std::abs(a.att.at(x, y, 0) - ref0);
      sum += err;
      ++n;
      if (ref0 > 0.02 && ref0 < 0.98) {
        penSum += err;
        ++pen;
      }
    }
  ASSERT_GT(n, w * h / 5);
  double mean = sum / n, penMean = pen ? penSum / pen : 0.0;
  std::printf("[scenes] %s: lam N=256 512^2 vs raytrace K=16: mean %.4f over %d px, penumbra %.4f over %d px\n",
              GetParam(), mean, n, penMean, pen);
  EXPECT_LE(mean, 0.01) << hc::diagnose(std::string("scene_") + GetParam(), a.att, r.att);
  EXPECT_LE(penMean, 0.03) << hc::diagnose(std::string("scene_") + GetParam(), a.att, r.att);
}

INSTANTIATE_TEST_SUITE_P(Scenes, SceneAccuracy, ::testing::Values("default", "boxes", "contact", "textured"));

}  // namespace penumbra::test
