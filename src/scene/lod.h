// Levels of detail: coarser index lists over a mesh's own vertices, each with its error in
// metres, for views in which the difference is under a pixel (the previewer while moving).
#pragma once
#include <cstdint>
#include <vector>

#include "scene/scene.h"

namespace penumbra::scene {

struct LodLevel {
  std::vector<uint32_t> indices;  // triangles over the mesh's vertices (a subset of them)
  // metres: how far the level's surface may lie from the mesh's: 3x meshoptimizer's quadric
  // estimate, which the true distance exceeded by up to 2.5x (tests/scene/lod_test.cpp
  // measures it on a sphere, a cylinder and the engine's meshes)
  float errorM = 0.0f;
};

// The levels of `mesh` coarser than it, finest first, each simplified from the one before
// with meshoptimizer (edge collapses that keep the mesh's borders, seams and topology) towards
// 1/1024, 1/256 and 1/64 of the mesh's largest extent. A level that keeps more than 80% of
// the previous one's triangles is left out: drawing it saves too little. Empty for a mesh
// that does not simplify (a box, a quad).
std::vector<LodLevel> buildLods(const Mesh& mesh);

// The coarsest of the levels with errors `errorsM` (metres, ascending) whose error is at most
// maxErrorM; -1 for the full mesh (maxErrorM below every level's, or no levels).
int pickLod(const std::vector<float>& errorsM, float maxErrorM);

}  // namespace penumbra::scene
