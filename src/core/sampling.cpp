// Rng and stratified sample sets.
#include "core/sampling.h"

#include <cmath>

#include "core/math.h"

namespace penumbra {

Rng::Rng(uint64_t seed, uint64_t stream) {
  inc_ = (stream << 1u) | 1u;
  nextU32();
  state_ += seed;
  nextU32();
}

uint32_t Rng::nextU32() {
  uint64_t old = state_;
  state_ = old * 6364136223846793005ULL + inc_;
  auto xorshifted = static_cast<uint32_t>(((old >> 18u) ^ old) >> 27u);
  auto rot = static_cast<uint32_t>(old >> 59u);
  return (xorshifted >> rot) | (xorshifted << ((~rot + 1u) & 31));
}

float Rng::uniform() { return std::min(0x1.fffffep-1f, nextU32() * 0x1p-32f); }

namespace {

// Kensler's hash-based permutation of [0, l) and random float, both keyed by p.
uint32_t permute(uint32_t i, uint32_t l, uint32_t p) {
  uint32_t w = l - 1;
  w |= w >> 1; w |= w >> 2; w |= w >> 4; w |= w >> 8; w |= w >> 16;
  do {
    i ^= p; i *= 0xe170893d; i ^= p >> 16; i ^= (i & w) >> 4; i ^= p >> 8; i *= 0x0929eb3f;
    i ^= p >> 23; i ^= (i & w) >> 1; i *= 1 | p >> 27; i *= 0x6935fa69; i ^= (i & w) >> 11;
    i *= 0x74dcb303; i ^= (i & w) >> 2; i *= 0x9e501cc3; i ^= (i & w) >> 2; i *= 0xc860a3df;
    i &= w; i ^= i >> 5;
  } while (i >= l);
  return (i + p) % l;
}

float randfloat(uint32_t i, uint32_t p) {
  i ^= p; i ^= i >> 17; i ^= i >> 10; i *= 0xb36534e5; i ^= i >> 12; i ^= i >> 21;
  i *= 0x93fc4795; i ^= 0xdf6e307f; i ^= i >> 17; i *= 1 | p >> 18;
  return std::min(0x1.fffffep-1f, i * (1.0f / 4294967808.0f));
}

}  // namespace

std::vector<glm::vec2> multiJitteredSamples(int n, uint32_t seed, bool jitter) {
  std::vector<glm::vec2> out;
  if (n <= 0) return out;
  if (n == 1) {
    out.push_back(jitter ? glm::vec2(randfloat(0, seed * 0x51633e2d + 1),
                                     randfloat(0, seed * 0x68bc21eb + 1))
                         : glm::vec2(0.5f));
    return out;
  }
  // Grid of m columns x k rows with m*k == n exactly, as square as n's divisors allow (a
  // partly filled grid would leave part of the square unsampled and bias every estimate).
  auto m = static_cast<uint32_t>(std::ceil(std::sqrt(static_cast<double>(n))));
  while (n % m != 0) ++m;
  uint32_t k = static_cast<uint32_t>(n) / m;
  out.reserve(n);
  for (uint32_t s = 0; s < static_cast<uint32_t>(n); ++s) {
    uint32_t sx = permute(s % m, m, seed * 0xa511e9b3);
    uint32_t sy = permute(s / m, k, seed * 0x63d83595);
    float jx = jitter ? randfloat(s, seed * 0xa399d265) : 0.5f;
    float jy = jitter ? randfloat(s, seed * 0x711ad6a5) : 0.5f;
    out.emplace_back((s % m + (sy + jx) / k) / m, (s / m + (sx + jy) / m) / k);
  }
  return out;
}

std::vector<glm::vec2> jitteredGrid(int k, uint32_t seed) {
  std::vector<glm::vec2> out;
  Rng rng(seed);
  out.reserve(static_cast<size_t>(k) * k);
  for (int y = 0; y < k; ++y)
    for (int x = 0; x < k; ++x) out.emplace_back((x + rng.uniform()) / k, (y + rng.uniform()) / k);
  return out;
}

glm::vec2 squareToDiskConcentric(const glm::vec2& u) {
  glm::vec2 o = 2.0f * u - 1.0f;
  if (o.x == 0.0f && o.y == 0.0f) return glm::vec2(0.0f);
  float r, theta;
  if (std::abs(o.x) > std::abs(o.y)) {
    r = o.x;
    theta = (kPi / 4.0f) * (o.y / o.x);
  } else {
    r = o.y;
    theta = (kPi / 2.0f) - (kPi / 4.0f) * (o.x / o.y);
  }
  return r * glm::vec2(std::cos(theta), std::sin(theta));
}

}  // namespace penumbra
