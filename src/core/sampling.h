// Random numbers and stratified sample sets: deterministic for a given seed.
#pragma once
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

namespace penumbra {

// PCG32 (O'Neill 2014): small, fast, and the same sequence on every platform for a seed.
class Rng {
 public:
  explicit Rng(uint64_t seed = 0x853c49e6748fea9bULL, uint64_t stream = 0xda3e39cb94b95bdbULL);
  uint32_t nextU32();
  // Uniform in [0, 1), never 1.
  float uniform();

 private:
  uint64_t state_ = 0;
  uint64_t inc_ = 0;
};

// n points in [0, 1)^2, correlated multi-jittered (Kensler 2013): stratified in a near-square
// grid of m x k = n cells (m the smallest divisor of n >= sqrt(n); a prime n gives n x 1)
// and in both 1-D projections, for any n >= 1. Deterministic for (n, seed).
// jitter = false puts each point at its cell's centre (n = 1 gives (0.5, 0.5)).
std::vector<glm::vec2> multiJitteredSamples(int n, uint32_t seed, bool jitter = true);

// k x k jittered grid over [0, 1)^2, row-major: one uniformly jittered sample per cell.
std::vector<glm::vec2> jitteredGrid(int k, uint32_t seed);

// Maps a point of [0, 1)^2 to the unit disk, preserving area and strata (Shirley-Chiu 1997).
glm::vec2 squareToDiskConcentric(const glm::vec2& u);

}  // namespace penumbra
