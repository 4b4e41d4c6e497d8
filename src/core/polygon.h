// Convex polygon clipping and areas: the exact references for area-light visibility.
#pragma once
#include <vector>

#include <glm/glm.hpp>

namespace penumbra {

using Polygon2 = std::vector<glm::vec2>;
using Polygon3 = std::vector<glm::vec3>;

// Signed area (positive for counter-clockwise vertices).
float signedArea(const Polygon2& poly);
// Clips `subject` against the convex polygon `clip` (Sutherland-Hodgman); clip is CCW.
Polygon2 clipConvex(const Polygon2& subject, const Polygon2& clip);
// Keeps the part of a 3-D polygon on the side of the plane where dot(n, x) >= d.
Polygon3 clipToHalfSpace(const Polygon3& poly, const glm::vec3& n, float d);

}  // namespace penumbra
