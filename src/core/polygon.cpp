// Convex polygon clipping.
#include "core/polygon.h"

namespace penumbra {

float signedArea(const Polygon2& p) {
  double a = 0.0;
  for (size_t i = 0, n = p.size(); i < n; ++i) {
    const glm::vec2& u = p[i];
    const glm::vec2& v = p[(i + 1) % n];
    a += static_cast<double>(u.x) * v.y - static_cast<double>(v.x) * u.y;
  }
  return static_cast<float>(0.5 * a);
}

Polygon2 clipConvex(const Polygon2& subject, const Polygon2& clip) {
  Polygon2 out = subject;
  for (size_t e = 0; e < clip.size() && !out.empty(); ++e) {
    glm::vec2 a = clip[e], b = clip[(e + 1) % clip.size()];
    auto side = [&](const glm::vec2& p) { return (b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x); };
    Polygon2 in = std::move(out);
    out.clear();
    for (size_t i = 0; i < in.size(); ++i) {
      glm::vec2 p = in[i], q = in[(i + 1) % in.size()];
      float sp = side(p), sq = side(q);
      if (sp >= 0) out.push_back(p);
      if ((sp >= 0) != (sq >= 0)) out.push_back(p + (q - p) * (sp / (sp - sq)));
    }
  }
  return out;
}

Polygon3 clipToHalfSpace(const Polygon3& poly, const glm::vec3& n, float d) {
  Polygon3 out;
  for (size_t i = 0; i < poly.size(); ++i) {
    const glm::vec3& p = poly[i];
    const glm::vec3& q = poly[(i + 1) % poly.size()];
    float sp = glm::dot(n, p) - d, sq = glm::dot(n, q) - d;
    if (sp >= 0) out.push_back(p);
    if ((sp >= 0) != (sq >= 0)) out.push_back(p + (q - p) * (sp / (sp - sq)));
  }
  return out;
}

}  // namespace penumbra
