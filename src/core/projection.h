// Clip-space conventions for every view penumbra renders: OpenGL with
// glClipControl(GL_LOWER_LEFT, GL_ZERO_TO_ONE) and reversed Z (near -> 1, far -> 0), which
// keeps float depth precise over the whole range. View space looks down -z, metres.
#pragma once
#include <glm/glm.hpp>

namespace penumbra {

// Off-axis perspective frustum: [l, r] x [b, t] at distance n, far plane f (all metres).
inline glm::mat4 reversedZFrustum(float l, float r, float b, float t, float n, float f) {
  glm::mat4 p(0.0f);
  p[0][0] = 2.0f * n / (r - l);
  p[1][1] = 2.0f * n / (t - b);
  p[2][0] = (r + l) / (r - l);
  p[2][1] = (t + b) / (t - b);
  p[2][2] = n / (f - n);
  p[2][3] = -1.0f;
  p[3][2] = n * f / (f - n);
  return p;
}

inline glm::mat4 reversedZPerspective(float fovY, float aspect, float n, float f) {
  float t = n * std::tan(0.5f * fovY);
  return reversedZFrustum(-t * aspect, t * aspect, -t, t, n, f);
}

// View-space distance d (metres along the view axis) from a reversed-Z depth value z in [0, 1].
inline float linearDepth(float z, float n, float f) { return n * f / (z * (f - n) + n); }

}  // namespace penumbra
