// Views from points on a light: frustum fitting for shadow maps, LAM layers and depth images.
#pragma once
#include <vector>

#include "core/math.h"
#include "scene/light.h"

namespace penumbra::shadow {

// A perspective view from a point on the light, looking along one of the light's faces
// (LightFace: the light's direction for an open scene); reversed-Z clip space
// (core/projection.h). World space, metres.
struct LightView {
  glm::vec3 eye{0.0f};
  glm::vec3 axis{0.0f, 0.0f, -1.0f};  // unit view direction (the face's axis)
  glm::mat4 view{1.0f};
  glm::mat4 proj{1.0f};
  glm::mat4 viewProj{1.0f};
  float nearPlane = 0.01f;  // metres along the view axis
  float farPlane = 1.0f;
  int resolution = 512;     // square image, texels per side
  // Width of one texel at unit view depth (metres per metre): a texel at depth d covers
  // d * texelAngle metres. The larger of the two axes.
  float texelAngle = 0.0f;
};

// Widest half-angle a light view covers (tan = 4, about 76 degrees): points further off the
// light's axis get almost no light (cos_l < 0.25) and are treated as unshadowed there.
inline constexpr float kMaxViewTan = 4.0f;

// A light's views are grouped in faces, one orientation each. Under a light whose shadow
// region stays within kSingleFaceTan of its axis (an open scene) one face looks along the
// light's direction: a single frustum per light point. A region reaching further (a room:
// walls up to the ceiling, furniture beside the light) is split among the faces of a
// hemicube around the light's normal (front, right, left, up, down) that it reaches: each
// face owns the directions from the light's centre nearest its axis, so every point in front
// of the light belongs to exactly one face and no receiver is outside every view.
enum class FaceKind { kSingle, kFront, kRight, kLeft, kUp, kDown };
const char* faceName(FaceKind k);

struct LightFace {
  FaceKind kind = FaceKind::kSingle;
  glm::vec3 axis{0.0f, -1.0f, 0.0f};  // view direction, unit
  glm::vec3 up{0.0f, 0.0f, -1.0f};    // view up, unit, orthogonal to axis
  // The cone of directions the face owns: planes through the light's centre, given by their
  // inward unit normals (a direction d is owned when dot(m, d) >= 0 for every m). Empty for
  // kSingle, which owns the light's whole front half-space up to kMaxViewTan.
  std::vector<glm::vec3> cone;
  // A hemicube face's views are fitted to these boxes (the parts of the region holding
  // geometry in its cone), not to the whole region: a room's box reaches the light, and its
  // corners near the light would widen every off-centre eye's window. Empty: the region.
  std::vector<Bounds3> parts;
};

// True when the light's points lie in a plane orthogonal to the face's axis (the single and
// front faces look along the light's normal): its sample views then differ only by a shear,
// and one depth threshold serves them all (shaders/sample_views.glsl). A side face looks along
// the light's plane, so its eyes differ in depth and each view is tested through its matrix.
inline bool eyesOnViewPlane(const LightFace& f) { return f.kind == FaceKind::kSingle || f.kind == FaceKind::kFront; }

// Tangent of the widest angle off the light's axis a single face is fitted to (about 63
// degrees): its texels then stay within 2x of a hemicube front face's at the same resolution.
inline constexpr float kSingleFaceTan = 2.0f;

// The faces light `light` needs to cover `region` (in front of its plane): {kSingle} when the
// region, seen from the light's centre, stays within kSingleFaceTan of the axis; otherwise the
// hemicube faces whose cones hold part of the region. A point light always gets kSingle.
// `parts` (shadow::lightRegion): the boxes a face keeps those of that touch its cone.
std::vector<LightFace> lightFaces(const scene::Light& light, const Bounds3& region,
                                  const std::vector<Bounds3>& parts = {});
// The rule lightFaces applies: true when `region`, seen from the area light's centre, reaches
// further than kSingleFaceTan off its axis (a point light never needs one).
bool needsHemicube(const scene::Light& light, const Bounds3& region);
// The tangent window a face owns in its own frame (x/z, y/z with x along right = axis x up's
// complement, y along up, z along the axis): the front face [-1, 1]^2, a side face
// [-1, 1] x [0, 1] (its up is the light's direction, which it owns only in front of the light);
// kSingle owns everything (infinite bounds).
struct TangentWindow {
  glm::vec2 lo, hi;
};
TangentWindow faceTangentWindow(FaceKind kind);
// All five faces of the hemicube around the area light's normal, none of them trimmed to a
// region (front: up = the light's up; the side faces: up = the light's direction, so each owns
// the tangent rectangle [-1, 1] x [0, 1] of its frame).
std::vector<LightFace> hemicubeFaces(const scene::Light& light);
// The widest tangent off the light's axis at which `region` is seen from the light's centre
// (kInfinity where it reaches the light's plane; 0 if nothing is in front of the light).
float regionTan(const scene::Light& light, const Bounds3& region);
// The light's single face (its direction and up): what an open scene uses.
LightFace singleFace(const scene::Light& light);

// Where the cone a face's view covers has its apex. kFromCentre: the light's centre, so every
// view of a face holds the receivers the face owns (the LAM's layers are the centre view's).
// kFromEye: the view's own eye, so that one light point's views of all the faces between them
// hold every receiver in front of it, each in the face owning its direction from that point
// (fitSampleViews, for accum_vote.comp and lam_vote.comp): a light much wider than its height
// over the receivers sees them from its far points beyond the face that owns them from its
// centre.
enum class ConeApex { kFromCentre, kFromEye };

// Fits the view from `eye` along `face` whose window covers the part of `region` (or of the
// face's parts) in the face's cone (apex: the light's centre or the eye) and in front of the
// eye, clipped at kMaxViewTan. All views of one face share orientation, so they differ only
// by a shear: that keeps their texels aligned for the LAM.
LightView fitLightView(const scene::Light& light, const LightFace& face, const glm::vec3& eye,
                       const Bounds3& region, int resolution, ConeApex apex = ConeApex::kFromCentre);
// The same along the light's single face.
LightView fitLightView(const scene::Light& light, const glm::vec3& eye, const Bounds3& region,
                       int resolution);

// One view per sample point (points on the light's plane), each covering `region`. They share
// orientation, near and far planes and window size, and differ only by eye and window centre
// (a shear), so a point has one view depth in all of them and one depth threshold serves
// every view: the LAM votes and accumulation test a point against N views for the cost of
// N texel fetches.
// Eyes off the face's view plane (a side face's) still share the orientation, but their
// view depths differ by the eye's offset along the axis.
std::vector<LightView> fitLightViews(const scene::Light& light, const LightFace& face,
                                     const std::vector<glm::vec3>& eyes, const Bounds3& region, int resolution,
                                     ConeApex apex = ConeApex::kFromCentre);
std::vector<LightView> fitLightViews(const scene::Light& light, const std::vector<glm::vec3>& eyes,
                                     const Bounds3& region, int resolution);

// Whether a light's sample passes (accumulation, the LAM's votes) take each light point's vote
// from the face holding the receiver from that point, not from the light's centre: under a
// hemicube whose light reaches farther from its centre (extentRadius) than the front face's
// nearest receivers lie from it (its parts, or the region, in its cone: their least depth
// along its axis), whose far points then see
// those receivers in other faces (docs/findings/huge_light_close.json). Elsewhere, as under a
// room's ceiling panel, the two differ only near the faces' seams, at up to twice the LAM's
// precompute (README, "Lights wider than their height"), so the centre's faces stay.
bool votesFromPointFaces(const scene::Light& light, const std::vector<LightFace>& faces, const Bounds3& region);

// The sample views of face `face` of a light's `faces` from each of `eyes`, as the passes that
// vote from them use: with `pointFaces` (votesFromPointFaces), each face's cone from each
// view's own eye (ConeApex::kFromEye), fitted to all of the region's `parts` (empty: the
// region), so that one light point's views of all the faces hold every receiver in front of
// it, each in the face whose cone from that point holds it (shaders/light_views.glsl
// votesFor); else each face's cone from the light's centre.
std::vector<LightView> fitSampleViews(const scene::Light& light, const std::vector<LightFace>& faces, size_t face,
                                      const std::vector<glm::vec3>& eyes, const Bounds3& region,
                                      const std::vector<Bounds3>& parts, int resolution, bool pointFaces);

// Where a light's points may see what face `centre` (a face's view from the light's centre)
// holds of `boxes` (the region's parts) in face kind `other`'s cone: the vertices of the part
// of the boxes in the view's frustum outside which no point of the light sees a point in that
// cone (a necessary condition, the one shaders/light_views.glsl mayHold tests, widened by a
// margin of 1e-4 of `scale`, metres). Empty when there is none: then `other`'s views take no
// vote of what the face holds.
std::vector<glm::vec3> crossFacePoints(const scene::Light& light, const LightView& centre, FaceKind other,
                                       const std::vector<Bounds3>& boxes, float scale);

// The vertices of `region` clipped by the half-spaces dot(normal, p - point) >= 0 (a convex
// polytope; duplicates possible). Empty when nothing of the box is inside them all.
struct HalfSpace {
  glm::vec3 normal;
  glm::vec3 point;
};
std::vector<glm::vec3> clipBox(const Bounds3& region, const std::vector<HalfSpace>& halfSpaces);

// A light's texel budget spread over its faces by the footprint their texels give on their
// receivers: `centres` are the faces' centre views fitted at `resolution`; the face whose
// texels are widest on its farthest receivers (texelAngle x far plane) keeps `resolution`, and
// every other face gets the resolution that gives its own farthest receivers that footprint,
// at least kMinFaceResolution (and never more than `resolution`). One face: {resolution}.
inline constexpr int kMinFaceResolution = 64;
std::vector<int> faceResolutions(const std::vector<LightView>& centres, int resolution);

// The world-space texel footprint (metres) of `view` at the depth of `p`.
float texelFootprint(const LightView& view, const glm::vec3& p);

}  // namespace penumbra::shadow
