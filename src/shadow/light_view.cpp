// fitLightView: off-axis frusta around a region, from points on a light.
#include "shadow/light_view.h"

#include <algorithm>
#include <cmath>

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

// Sutherland-Hodgman: the part of convex polygon `poly` inside half-space h.
std::vector<glm::vec3> clipPolygon(const std::vector<glm::vec3>& poly, const HalfSpace& h) {
  std::vector<glm::vec3> out;
  if (poly.empty()) return out;
  auto side = [&](const glm::vec3& p) { return glm::dot(h.normal, p - h.point); };
  glm::vec3 prev = poly.back();
  float sPrev = side(prev);
  for (const glm::vec3& cur : poly) {
    float sCur = side(cur);
    if ((sPrev >= 0.0f) != (sCur >= 0.0f)) out.push_back(prev + (cur - prev) * (sPrev / (sPrev - sCur)));
    if (sCur >= 0.0f) out.push_back(cur);
    prev = cur;
    sPrev = sCur;
  }
  return out;
}

glm::vec3 lightRight(const scene::Light& l) { return l.isArea() ? l.right() : glm::vec3(1, 0, 0); }
glm::vec3 lightUp(const scene::Light& l) { return l.isArea() ? l.upOrtho() : glm::vec3(0, 1, 0); }

float nearDistance(const Bounds3& region) { return 1e-4f * std::max(region.diagonal(), 1e-6f); }

// The half-spaces of `face`'s cone from `apex`, plus the plane dMin in front of `eye` along
// the face's axis.
std::vector<HalfSpace> faceHalfSpaces(const LightFace& face, const glm::vec3& apex, const glm::vec3& eye, float dMin) {
  std::vector<HalfSpace> hs;
  for (const glm::vec3& m : face.cone) hs.push_back({m, apex});
  hs.push_back({face.axis, eye + face.axis * dMin});
  return hs;
}

}  // namespace

const char* faceName(FaceKind k) {
  switch (k) {
    case FaceKind::kSingle: return "single";
    case FaceKind::kFront: return "front";
    case FaceKind::kRight: return "right";
    case FaceKind::kLeft: return "left";
    case FaceKind::kUp: return "up";
    case FaceKind::kDown: return "down";
  }
  return "?";
}

std::vector<glm::vec3> clipBox(const Bounds3& b, const std::vector<HalfSpace>& halfSpaces) {
  glm::vec3 c[8];
  for (int i = 0; i < 8; ++i) c[i] = b.corner(i);
  // The box's six faces as quads (corner indices in order around each face).
  static const int kQuads[6][4] = {{0, 2, 6, 4}, {1, 3, 7, 5}, {0, 1, 5, 4}, {2, 3, 7, 6}, {0, 1, 3, 2}, {4, 5, 7, 6}};
  std::vector<glm::vec3> out;
  for (const auto& q : kQuads) {
    std::vector<glm::vec3> poly = {c[q[0]], c[q[1]], c[q[2]], c[q[3]]};
    for (const HalfSpace& h : halfSpaces) poly = clipPolygon(poly, h);
    out.insert(out.end(), poly.begin(), poly.end());
  }
  // Vertices on no face of the box: where three of the cutting planes meet inside it.
  const size_t n = halfSpaces.size();
  const float tol = 1e-5f * std::max(b.diagonal(), 1e-6f);
  for (size_t i = 0; i < n; ++i)
    for (size_t j = i + 1; j < n; ++j)
      for (size_t k = j + 1; k < n; ++k) {
        const HalfSpace* h[3] = {&halfSpaces[i], &halfSpaces[j], &halfSpaces[k]};
        glm::mat3 a = glm::transpose(glm::mat3(h[0]->normal, h[1]->normal, h[2]->normal));
        if (std::abs(glm::determinant(a)) < 1e-6f) continue;
        glm::vec3 rhs(glm::dot(h[0]->normal, h[0]->point), glm::dot(h[1]->normal, h[1]->point),
                      glm::dot(h[2]->normal, h[2]->point));
        glm::vec3 p = glm::inverse(a) * rhs;
        if (glm::any(glm::lessThan(p, b.lo - tol)) || glm::any(glm::greaterThan(p, b.hi + tol))) continue;
        bool inside = true;
        for (const HalfSpace& hh : halfSpaces) inside = inside && glm::dot(hh.normal, p - hh.point) >= -tol;
        if (inside) out.push_back(p);
      }
  return out;
}

LightFace singleFace(const scene::Light& light) {
  LightFace f;
  f.kind = FaceKind::kSingle;
  f.axis = light.direction;
  glm::vec3 up = lightUp(light);
  f.up = std::abs(glm::dot(up, f.axis)) > 0.99f ? glm::vec3(1, 0, 0) : up;
  return f;
}

float regionTan(const scene::Light& light, const Bounds3& region) {
  const glm::vec3 n = light.direction, r = lightRight(light), u = lightUp(light);
  const float dMin = nearDistance(region);
  float widest = 0.0f;
  for (const glm::vec3& p : clipBox(region, {{n, light.position + n * dMin}})) {
    glm::vec3 d = p - light.position;
    float z = glm::dot(d, n);
    if (z <= 1.5f * dMin) return kInfinity;  // the region reaches the light's plane
    widest = std::max(widest, std::max(std::abs(glm::dot(d, r)), std::abs(glm::dot(d, u))) / z);
  }
  return widest;
}

std::vector<LightFace> hemicubeFaces(const scene::Light& light) {
  const glm::vec3 n = light.direction, r = lightRight(light), u = lightUp(light);
  auto unit = [](const glm::vec3& v) { return glm::normalize(v); };
  return {
      {FaceKind::kFront, n, u, {unit(n - r), unit(n + r), unit(n - u), unit(n + u)}, {}},
      {FaceKind::kRight, r, n, {unit(r - n), unit(r - u), unit(r + u), n}, {}},
      {FaceKind::kLeft, -r, n, {unit(-r - n), unit(-r - u), unit(-r + u), n}, {}},
      {FaceKind::kUp, u, n, {unit(u - n), unit(u - r), unit(u + r), n}, {}},
      {FaceKind::kDown, -u, n, {unit(-u - n), unit(-u - r), unit(-u + r), n}, {}},
  };
}

TangentWindow faceTangentWindow(FaceKind kind) {
  switch (kind) {
    case FaceKind::kSingle: return {glm::vec2(-kInfinity), glm::vec2(kInfinity)};
    case FaceKind::kFront: return {glm::vec2(-1.0f), glm::vec2(1.0f)};
    default: return {glm::vec2(-1.0f, 0.0f), glm::vec2(1.0f)};  // a side face: its cone holds n
  }
}

bool needsHemicube(const scene::Light& light, const Bounds3& region) {
  return light.isArea() && regionTan(light, region) > kSingleFaceTan;
}

std::vector<LightFace> lightFaces(const scene::Light& light, const Bounds3& region, const std::vector<Bounds3>& parts) {
  if (!needsHemicube(light, region)) return {singleFace(light)};
  const float dMin = nearDistance(region);
  std::vector<LightFace> out;
  for (LightFace& f : hemicubeFaces(light)) {
    const std::vector<HalfSpace> hs = faceHalfSpaces(f, light.position, light.position, dMin);
    if (clipBox(region, hs).empty()) continue;
    for (const Bounds3& b : parts)
      if (!clipBox(b, hs).empty()) f.parts.push_back(b);
    if (parts.empty() || !f.parts.empty()) out.push_back(std::move(f));
  }
  if (out.empty()) out.push_back(singleFace(light));  // nothing in front of the light
  return out;
}

LightView fitLightView(const scene::Light& light, const glm::vec3& eye, const Bounds3& region, int resolution) {
  return fitLightView(light, singleFace(light), eye, region, resolution);
}

LightView fitLightView(const scene::Light& light, const LightFace& face, const glm::vec3& eye,
                       const Bounds3& region, int resolution, ConeApex apex) {
  LightView v;
  v.eye = eye;
  v.axis = face.axis;
  v.resolution = resolution;
  const glm::vec3 dir = face.axis;
  v.view = lookAlong(eye, dir, face.up);

  // Depth range of the face's part of the region in front of the eye, clipped at a small
  // positive near plane.
  float size = std::max(region.diagonal(), 1e-6f);
  float dMin = nearDistance(region);
  const std::vector<HalfSpace> hs = faceHalfSpaces(face, apex == ConeApex::kFromEye ? eye : light.position, eye, dMin);
  std::vector<glm::vec3> pts;
  if (face.parts.empty()) {
    pts = clipBox(region, hs);
  } else {
    for (const Bounds3& b : face.parts) {
      std::vector<glm::vec3> p = clipBox(b, hs);
      pts.insert(pts.end(), p.begin(), p.end());
    }
  }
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
  // A hemicube face's parts leave out what lies outside its cone, which may still block a
  // light point's rays into it close to the light: its near plane stays at dMin.
  v.nearPlane = face.parts.empty() ? std::max(nearD * 0.99f, dMin) : dMin;
  v.farPlane = std::max(farD * 1.01f, v.nearPlane * 1.01f);
  float n = v.nearPlane;
  v.proj = reversedZFrustum(lo.x * n, hi.x * n, lo.y * n, hi.y * n, n, v.farPlane);
  v.viewProj = v.proj * v.view;
  v.texelAngle = std::max(hi.x - lo.x, hi.y - lo.y) / float(resolution);
  return v;
}

std::vector<LightView> fitLightViews(const scene::Light& light, const std::vector<glm::vec3>& eyes,
                                     const Bounds3& region, int resolution) {
  return fitLightViews(light, singleFace(light), eyes, region, resolution);
}

std::vector<LightView> fitLightViews(const scene::Light& light, const LightFace& face,
                                     const std::vector<glm::vec3>& eyes, const Bounds3& region, int resolution,
                                     ConeApex apex) {
  std::vector<LightView> out;
  out.reserve(eyes.size());
  for (const glm::vec3& e : eyes) out.push_back(fitLightView(light, face, e, region, resolution, apex));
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

bool votesFromPointFaces(const scene::Light& light, const std::vector<LightFace>& faces, const Bounds3& region) {
  if (faces.size() <= 1) return false;
  for (const LightFace& f : faces) {
    if (f.kind != FaceKind::kFront) continue;
    // The nearest depth of the front face's receivers: its parts (or the region) in its cone.
    const std::vector<HalfSpace> hs = faceHalfSpaces(f, light.position, light.position, nearDistance(region));
    float nearest = kInfinity;
    for (const Bounds3& b : f.parts.empty() ? std::vector<Bounds3>{region} : f.parts)
      for (const glm::vec3& p : clipBox(b, hs)) nearest = std::min(nearest, glm::dot(p - light.position, f.axis));
    return light.extentRadius() >= nearest;
  }
  return false;
}

std::vector<LightView> fitSampleViews(const scene::Light& light, const std::vector<LightFace>& faces, size_t face,
                                      const std::vector<glm::vec3>& eyes, const Bounds3& region,
                                      const std::vector<Bounds3>& parts, int resolution, bool pointFaces) {
  const LightFace& own = faces.empty() ? singleFace(light) : faces[face];
  if (!pointFaces) return fitLightViews(light, own, eyes, region, resolution);
  LightFace f = own;
  if (!f.parts.empty()) f.parts = parts;  // a light point's cone reaches parts the centre's does not
  return fitLightViews(light, f, eyes, region, resolution, ConeApex::kFromEye);
}

std::vector<glm::vec3> crossFacePoints(const scene::Light& light, const LightView& centre, FaceKind other,
                                       const std::vector<Bounds3>& boxes, float scale) {
  const glm::vec3 r = lightRight(light), u = lightUp(light), n = light.direction, c = light.position;
  const float hx = light.extentAlong(r), hy = light.extentAlong(u);
  const float margin = 1e-4f * (scale + hx + hy);
  std::vector<HalfSpace> hs;
  // The frustum: -w <= x, y <= w and 0 <= z <= w in clip space (reversed Z), rows of viewProj.
  const glm::mat4 m = glm::transpose(centre.viewProj);  // m[i] is row i
  auto plane = [&](const glm::vec4& a) {  // a . (p, 1) >= 0
    const glm::vec3 normal(a);
    hs.push_back({normal, -normal * (a.w / glm::dot(normal, normal))});
  };
  plane(m[3] + m[0]), plane(m[3] - m[0]), plane(m[3] + m[1]), plane(m[3] - m[1]), plane(m[2]), plane(m[3] - m[2]);
  // In the light's frame (q = (r, u, n) . (p - c)) the light's points e span |e.x| <= hx,
  // |e.y| <= hy, e.z = 0; face kind `other`'s cone holds q - e for some of them only where
  // these hold (each a . q >= b, less the margin).
  auto add = [&](glm::vec3 a, float b) {
    const glm::vec3 normal = a.x * r + a.y * u + a.z * n;
    hs.push_back({normal, c + normal * ((b - margin) / glm::dot(normal, normal))});
  };
  add({0, 0, 1}, 0.0f);
  switch (other) {
    case FaceKind::kFront:  // z >= |x| - hx, |y| - hy
      for (float s : {1.0f, -1.0f}) add({-s, 0, 1}, -hx), add({0, -s, 1}, -hy);
      break;
    case FaceKind::kRight:
    case FaceKind::kLeft: {  // s x + hx >= z, 0, |y| - hy
      const float s = other == FaceKind::kRight ? 1.0f : -1.0f;
      add({s, 0, -1}, -hx), add({s, 0, 0}, -hx), add({s, -1, 0}, -hx - hy), add({s, 1, 0}, -hx - hy);
      break;
    }
    case FaceKind::kUp:
    case FaceKind::kDown: {  // s y + hy >= z, 0, |x| - hx
      const float s = other == FaceKind::kUp ? 1.0f : -1.0f;
      add({0, s, -1}, -hy), add({0, s, 0}, -hy), add({-1, s, 0}, -hx - hy), add({1, s, 0}, -hx - hy);
      break;
    }
    case FaceKind::kSingle: return {};
  }
  std::vector<glm::vec3> pts;
  for (const Bounds3& b : boxes) {
    std::vector<glm::vec3> p = clipBox(b, hs);
    pts.insert(pts.end(), p.begin(), p.end());
  }
  return pts;
}

std::vector<int> faceResolutions(const std::vector<LightView>& centres, int resolution) {
  std::vector<float> footprint;
  float widest = 0.0f;
  for (const LightView& c : centres) {
    footprint.push_back(c.texelAngle * c.farPlane);
    widest = std::max(widest, footprint.back());
  }
  std::vector<int> out;
  for (float f : footprint) {
    const float r = widest > 0.0f ? resolution * f / widest : static_cast<float>(resolution);
    out.push_back(std::clamp(static_cast<int>(std::ceil(r)), std::min(kMinFaceResolution, resolution), resolution));
  }
  return out;
}

float texelFootprint(const LightView& view, const glm::vec3& p) {
  float d = -(view.view * glm::vec4(p, 1.0f)).z;
  return std::max(d, view.nearPlane) * view.texelAngle;
}

}  // namespace penumbra::shadow
