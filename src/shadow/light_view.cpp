// fitLightView: off-axis frusta around a region, from points on a light.
#include "shadow/light_view.h"

#include "core/projection.h"

namespace penumbra::shadow {

namespace {

// glm::lookAt(eye, eye + dir, up) without forming eye + dir, which loses the direction's
// precision when |eye| is large (at 1e4 m a float's ulp is 1 mm: a 1e-3 rad error).
glm::mat4 lookAlong(const glm::vec3& eye, const glm::vec3& dir, const glm::vec3& up) {
  const glm::vec3 f = glm::normalize(dir);
  const glm::vec3 s = glm::normalize(glm::cross(f, up));
  const glm::vec3 u = glm::cross(s, f);
  glm::mat4 m(1.0f);
  m[0][0] = s.x; m[1][0] = s.y; m[2][0] = s.z;
  m[0][1] = u.x; m[1][1] = u.y; m[2][1] = u.z;
  m[0][2] = -f.x; m[1][2] = -f.y; m[2][2] = -f.z;
  m[3][0] = -glm::dot(s, eye);
  m[3][1] = -glm::dot(u, eye);
  m[3][2] = glm::dot(f, eye);
  return m;
}

// The region's corners, and where its edges cross the plane d = dMin, keeping only the
// points with view depth d >= dMin: the clipped box's vertices.
std::vector<glm::vec3> clippedCorners(const Bounds3& b, const glm::vec3& eye, const glm::vec3& dir,
                                      float dMin) {
  glm::vec3 c[8];
  for (int i = 0; i < 8; ++i)
    c[i] = {(i & 1) ? b.hi.x : b.lo.x, (i & 2) ? b.hi.y : b.lo.y, (i & 4) ? b.hi.z : b.lo.z};
  auto depth = [&](const glm::vec3& p) { return glm::dot(p - eye, dir); };
  std::vector<glm::vec3> out;
  for (const glm::vec3& p : c)
    if (depth(p) >= dMin) out.push_back(p);
  for (int i = 0; i < 8; ++i)
    for (int bit = 1; bit < 8; bit <<= 1) {
      int j = i | bit;
      if (j == i) continue;
      float di = depth(c[i]) - dMin, dj = depth(c[j]) - dMin;
      if ((di < 0) != (dj < 0)) out.push_back(c[i] + (c[j] - c[i]) * (di / (di - dj)));
    }
  return out;
}

}  // namespace

LightView fitLightView(const scene::Light& light, const glm::vec3& eye, const Bounds3& region,
                       int resolution) {
  LightView v;
  v.eye = eye;
  v.resolution = resolution;
  const glm::vec3 dir = light.direction;
  const glm::vec3 up = light.isArea() ? light.upOrtho() : glm::vec3(0, 1, 0);
  v.view = lookAlong(eye, dir, std::abs(glm::dot(up, dir)) > 0.99f ? glm::vec3(1, 0, 0) : up);

  // Depth range of the region in front of the eye, clipped at a small positive near plane.
  float size = std::max(region.diagonal(), 1e-6f);
  float dMin = 1e-4f * size;
  std::vector<glm::vec3> pts = clippedCorners(region, eye, dir, dMin);
  float nearD = kInfinity, farD = 0.0f;
  glm::vec2 lo(kInfinity), hi(-kInfinity);
  for (const glm::vec3& p : pts) {
    glm::vec3 q = glm::vec3(v.view * glm::vec4(p, 1.0f));
    float d = -q.z;
    nearD = std::min(nearD, d);
    farD = std::max(farD, d);
    glm::vec2 t = glm::clamp(glm::vec2(q) / d, glm::vec2(-kMaxViewTan), glm::vec2(kMaxViewTan));
    lo = glm::min(lo, t);
    hi = glm::max(hi, t);
  }
  if (pts.empty()) {  // nothing in front of the light: any valid frustum
    nearD = dMin, farD = size, lo = glm::vec2(-1.0f), hi = glm::vec2(1.0f);
  }
  // Margins: half a texel of window (so the region's edge is sampled), 1% of depth range.
  glm::vec2 pad = 0.5f * (hi - lo) / float(resolution) + 1e-6f;
  lo -= pad;
  hi += pad;
  v.nearPlane = std::max(nearD * 0.99f, dMin);
  v.farPlane = std::max(farD * 1.01f, v.nearPlane * 1.01f);
  float n = v.nearPlane;
  v.proj = reversedZFrustum(lo.x * n, hi.x * n, lo.y * n, hi.y * n, n, v.farPlane);
  v.viewProj = v.proj * v.view;
  v.texelAngle = std::max(hi.x - lo.x, hi.y - lo.y) / float(resolution);
  return v;
}

std::vector<LightView> fitLightViews(const scene::Light& light, const std::vector<glm::vec3>& eyes,
                                     const Bounds3& region, int resolution) {
  std::vector<LightView> out;
  out.reserve(eyes.size());
  for (const glm::vec3& e : eyes) out.push_back(fitLightView(light, e, region, resolution));
  if (out.empty()) return out;
  // Common near/far and window size; each window keeps its own centre.
  float n = kInfinity, f = 0.0f;
  glm::vec2 size(0.0f);
  std::vector<glm::vec2> centres;
  for (const LightView& v : out) {
    n = std::min(n, v.nearPlane);
    f = std::max(f, v.farPlane);
    // Window at unit depth from the projection: half-size 1/P00, centre -P20/P00 (see
    // reversedZFrustum: P00 = 2n/(r-l), P20 = (r+l)/(r-l)).
    glm::vec2 half(1.0f / v.proj[0][0], 1.0f / v.proj[1][1]);
    size = glm::max(size, 2.0f * half);
    centres.emplace_back(v.proj[2][0] * half.x, v.proj[2][1] * half.y);
  }
  for (size_t i = 0; i < out.size(); ++i) {
    LightView& v = out[i];
    glm::vec2 lo = centres[i] - 0.5f * size, hi = centres[i] + 0.5f * size;
    v.nearPlane = n;
    v.farPlane = f;
    v.proj = reversedZFrustum(lo.x * n, hi.x * n, lo.y * n, hi.y * n, n, f);
    v.viewProj = v.proj * v.view;
    v.texelAngle = std::max(size.x, size.y) / float(resolution);
  }
  return out;
}

float texelFootprint(const LightView& view, const glm::vec3& p) {
  float d = -(view.view * glm::vec4(p, 1.0f)).z;
  return std::max(d, view.nearPlane) * view.texelAngle;
}

}  // namespace penumbra::shadow
