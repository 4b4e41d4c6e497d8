// Levels of detail by meshoptimizer's simplifier.
#include "scene/lod.h"

#include <iterator>
#include <meshoptimizer.h>

namespace penumbra::scene {

namespace {
// meshoptimizer's error is a quadric estimate: the distance of a collapsed edge's kept vertex
// from the planes of the triangles it replaces. The true two-sided distance between a level and
// the mesh, measured in tests/scene/lod_test.cpp, was up to 2.5x that estimate (a UV sphere, a
// cylinder with hard edges, the engine's meshes), so a level states 3x it.
constexpr float kEstimateToError = 3.0f;
}  // namespace

std::vector<LodLevel> buildLods(const Mesh& mesh) {
  std::vector<LodLevel> levels;
  if (mesh.indices.size() < 3 || mesh.positions.empty()) return levels;
  const float* positions = &mesh.positions[0].x;
  const size_t count = mesh.positions.size();
  // meshoptimizer's errors are relative to this extent.
  const float scale = meshopt_simplifyScale(positions, count, sizeof(glm::vec3));
  if (!(scale > 0.0f)) return levels;
  constexpr float kFractions[] = {1.0f / 1024.0f, 1.0f / 256.0f, 1.0f / 64.0f};
  levels.reserve(std::size(kFractions));  // `previous` points into it
  const std::vector<uint32_t>* previous = &mesh.indices;
  for (float fraction : kFractions) {
    std::vector<uint32_t> out(previous->size());
    float relError = 0.0f;
    out.resize(meshopt_simplify(out.data(), previous->data(), previous->size(), positions, count,
                                sizeof(glm::vec3), 0, fraction, 0, &relError));
    if (out.empty() || out.size() * 5 > previous->size() * 4) continue;
    // Each level starts from the one before, so its error is at most the sum of theirs.
    const float before = levels.empty() ? 0.0f : levels.back().errorM;
    levels.push_back({std::move(out), before + kEstimateToError * relError * scale});
    previous = &levels.back().indices;
  }
  return levels;
}

int pickLod(const std::vector<float>& errorsM, float maxErrorM) {
  int pick = -1;
  for (int i = 0; i < static_cast<int>(errorsM.size()); ++i)
    if (errorsM[i] <= maxErrorM) pick = i;
  return pick;
}

}  // namespace penumbra::scene
