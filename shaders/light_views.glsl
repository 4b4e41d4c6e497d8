// Shadow tests against depth views from light samples (reversed Z, see common.glsl).

// Normal offset, in texels of the tested view: moving the receiver off its surface by about
// one texel footprint keeps a lit plane lit at any angle (its depth error across a texel
// grows like tan(theta), the offset's margin like 1/cos(theta)).
const float kNormalOffsetTexels = 1.0;

// The receiver point moved off its surface along n (oriented toward the light) by
// kNormalOffsetTexels footprints of view v at p: computed once per receiver, since all views
// of one light share their texel angle.
vec3 offsetReceiver(LightViewGpu v, vec3 p, vec3 n) {
  return p + n * (kNormalOffsetTexels * texelFootprint(v, viewDepth(v, p)));
}

// The receiver-plane depth test (the sample views of `lam` and `accum`, the maps of `hard`;
// PCSS filters with its own, shaders/pcss.glsl). A depth map stores
// each texel's surface at the texel's centre ray, but the receiver lies up to half a texel
// away. The normal offset above covers that gap for the receiver's own surface by lifting it
// one footprint, which at grazing incidence (a light sample a few degrees above a floor)
// shortens every shadow by footprint / tan(elevation): metres, on a large light. Instead the
// receiver's tangent plane is carried to the texel's centre ray: on a plane, 1 / view depth is
// affine in the view's NDC, so the receiver point and two points on its plane, projected,
// give the plane's depth along any ray. The threshold is the nearer of that depth and the
// receiver's own: a floor's texel holding the floor itself passes at any slope, an occluder
// in front of both fails, and a texel whose centre ray meets another surface before the
// plane (a wall's foot, where the ray hits the floor first) cannot darken a receiver that the
// surface is not in front of.
// The gradient g of 1 / depth over image coordinates on a plane, from two of its points'
// offsets d1, d2 from a third (xy: image coordinates, z: 1 / depth), so that
// dot(g, d.xy) = d.z for both; false where the plane is seen edge-on (parallel offsets).
bool planeGradient(vec3 d1, vec3 d2, out vec2 g) {
  float det = d1.x * d2.y - d1.y * d2.x;
  if (det == 0.0) return false;
  g = vec2(d1.z * d2.y - d2.z * d1.y, d2.z * d1.x - d1.z * d2.x) / det;
  return true;
}

// (NDC, 1 / view depth) of clip position c (c.w > 0).
vec3 ndcAndInverseDepth(vec4 c) { return vec3(c.xy / c.w, 1.0 / c.w); }

// c0: (NDC, 1 / view depth) of the receiver point; d1, d2: the same of two points on its
// plane minus c0. Returns the plane's view depth along the ray through NDC `centre`, or 0
// where that ray does not meet the plane in front of the view.
float planeDepthAt(vec3 c0, vec3 d1, vec3 d2, vec2 centre) {
  vec2 g;  // d(1 / depth) / d(NDC)
  if (!planeGradient(d1, d2, g)) return 0.0;
  float u = c0.z + dot(g, centre - c0.xy);
  return u > 0.0 ? 1.0 / u : 0.0;
}

// Two tangent directions of the plane with unit normal n, of length `span`.
void planeTangents(vec3 n, float span, out vec3 t1, out vec3 t2) {
  t1 = normalize(cross(n, abs(n.x) < 0.9 ? vec3(1.0, 0.0, 0.0) : vec3(0.0, 1.0, 0.0)));
  t2 = cross(n, t1) * span;
  t1 *= span;
}

// The tangent points' distance from the receiver, as a fraction of its view depth: the plane
// is exact at any span, and a twentieth keeps them well in front of the view (w > 0) while
// their projected offsets stay far above float rounding.
const float kPlaneSpan = 0.05;

// Which of a light's hemicube faces (shadow::hemicubeFaces) holds a point from a light point,
// as the votes take it (render::FaceOwners): the light's centre and frame (right, up,
// direction), its half extents along right and up, the plan's index of each face kind (front,
// right, left, up, down; -1 where the plan left it out) and the kind of each of the plan's
// faces, and the plan's face count (1: one face, nothing to choose).
uniform vec3 uOwnCentre;
uniform vec3 uOwnRight;
uniform vec3 uOwnUp;
uniform vec3 uOwnDir;
uniform vec2 uOwnHalf;
uniform int uFaceOfKind[5];
uniform int uKindOfFace[MAX_LIGHT_FACES];
uniform int uConeFaces;

// p - uOwnCentre in the light's frame (right, up, direction).
vec3 ownFrame(vec3 p) {
  vec3 q = p - uOwnCentre;
  return vec3(dot(uOwnRight, q), dot(uOwnUp, q), dot(uOwnDir, q));
}

// The face kind whose cone holds direction d (light frame), as the cube map picks it: the front
// where d.z >= |d.x| and |d.y| (ties to it), else right or left where |d.x| >= |d.y|, else up or
// down; 5 behind the light's plane (no face's).
int kindOf(vec3 d) {
  float ax = abs(d.x), ay = abs(d.y);
  if (d.z < 0.0) return 5;
  if (d.z >= max(ax, ay)) return 0;
  if (ax >= ay) return d.x >= 0.0 ? 1 : 2;
  return d.y >= 0.0 ? 3 : 4;
}

// Whether the plan's face `face` takes the vote of the light point at `eye` (light frame, on
// the light's plane) for the point at q (light frame): it holds q's direction from there, or
// the plan has no face that does and `face` is `own` (the face holding q from the centre). The
// sample views are fitted to these cones (shadow::fitSampleViews), so the owner's view holds q.
bool votesFor(int face, int own, vec3 eye, vec3 q) {
  int kind = kindOf(q - eye);
  int owner = kind < 5 ? uFaceOfKind[kind] : -1;
  return (owner < 0 ? own : owner) == face;
}

// Over every light point (the rectangle of half extents uOwnHalf around the centre), the
// ranges of q - eye: x in [q.x - h.x, q.x + h.x], y likewise, z = q.z. mayHold: some light
// point's direction to q may be in face `kind`'s cone; surelyHolds: every one's is. Both keep
// a rounding margin on their safe side (q and the eyes carry the rounding of world coordinates
// as large as the light's centre). Cheap tests before the per-point votesFor.
float ownMargin(vec3 q) {
  vec3 c = abs(uOwnCentre);
  return 1e-4 * (abs(q.x) + abs(q.y) + abs(q.z) + uOwnHalf.x + uOwnHalf.y) + 1e-6 * max(c.x, max(c.y, c.z));
}
bool mayHold(int kind, vec3 q) {
  float m = ownMargin(q);
  vec2 h = uOwnHalf + m;
  float lx = max(abs(q.x) - h.x, 0.0), ly = max(abs(q.y) - h.y, 0.0);  // least |x|, |y|
  if (kind == 0) return q.z + m >= max(lx, ly);
  if (kind == 1 || kind == 2) {
    float x = (kind == 1 ? q.x : -q.x) + h.x;  // greatest x toward the face
    return q.z + m >= 0.0 && x >= q.z && x >= ly;
  }
  float y = (kind == 3 ? q.y : -q.y) + h.y;
  return q.z + m >= 0.0 && y >= q.z && y >= lx;
}
bool surelyHolds(int kind, vec3 q) {
  vec2 h = uOwnHalf;
  float m = ownMargin(q);
  float gx = abs(q.x) + h.x + m, gy = abs(q.y) + h.y + m;  // greatest |x|, |y|
  if (kind == 0) return q.z >= max(gx, gy);
  if (kind == 1 || kind == 2) {
    float x = (kind == 1 ? q.x : -q.x) - h.x - m;  // least x toward the face
    return q.z > m && x > q.z && x > gy;
  }
  float y = (kind == 3 ? q.y : -q.y) - h.y - m;
  return q.z > m && y > q.z && y > gx;
}

// True when p is in front of view v's eye and inside its window: the test that picks which of
// a light's faces holds a point (each face's centre view covers the directions it owns).
bool inWindow(LightViewGpu v, vec3 p) {
  vec4 c = v.viewProj * vec4(p, 1.0);
  return c.w > 0.0 && all(lessThanEqual(abs(c.xy), vec2(c.w)));
}

// Where x projects in view v: its clip position c and the texel of v's map it falls in;
// false when x is behind the eye or outside the window (unshadowed).
bool viewTexel(LightViewGpu v, vec3 x, out vec4 c, out ivec2 texel) {
  c = v.viewProj * vec4(x, 1.0);
  if (c.w <= 0.0) return false;
  vec2 ndc = c.xy / c.w;
  if (any(greaterThan(abs(ndc), vec2(1.0)))) return false;
  float res = v.params.w;
  texel = min(ivec2((0.5 * ndc + 0.5) * res), ivec2(int(res) - 1));
  return true;
}

// View depth (metres) of the surface texel t of layer `layer` of `maps` holds; 0 where the map
// is cleared (nothing between the view and the far plane).
float storedDepth(LightViewGpu v, sampler2DArray maps, int layer, ivec2 t) {
  float z = texelFetch(maps, ivec3(t, layer), 0).r;
  return z <= 0.0 ? 0.0 : linearDepthRz(z, v.params.x, v.params.y);
}

// 1 when the (offset) receiver q is nearer to view v than the surface stored in layer
// `layer` of `maps`; 0 when behind it. Points outside the view's window are unshadowed.
// biasRel: depth tolerance as a fraction of view depth.
float litFromView(LightViewGpu v, sampler2DArray maps, int layer, vec3 q, float biasRel) {
  vec4 c;
  ivec2 texel;
  if (!viewTexel(v, q, c, texel)) return 1.0;
  float stored = storedDepth(v, maps, layer, texel);
  return stored == 0.0 || c.w <= stored * (1.0 + biasRel) ? 1.0 : 0.0;  // c.w = view depth of q
}

// Irradiance weight of a light sample at `eye` (the light's normal lightDir) for a receiver
// (p, n): cos_i cos_l / r^2.
float sampleWeight(vec3 eye, vec3 p, vec3 n, vec3 lightDir) {
  vec3 toL = eye - p;
  float r2 = max(dot(toL, toL), 1e-30);
  vec3 l = toL * inversesqrt(r2);
  return max(dot(n, l), 0.0) * max(-dot(l, lightDir), 0.0) / r2;
}

// 1 when v's eye is above the tangent plane of a receiver at p with normal n: the samples an
// unweighted vote counts (sampleAbove in sample_views.glsl).
float viewAbove(LightViewGpu v, vec3 p, vec3 n) { return dot(n, v.eye.xyz - p) > 0.0 ? 1.0 : 0.0; }

// The sample test for any view (a side face's, whose eyes are off its view plane): 0 when
// v's eye is below the receiver's tangent plane (p, n), else the receiver-plane test in the
// texel p falls in (planeDepthAt), or litFromView at the receiver offset by
// kNormalOffsetTexels footprints where the texel's centre ray misses the plane. The tangent
// points' offsets are projected as directions (w = 0): far from the origin their world
// coordinates would cancel.
float viewLit(LightViewGpu v, sampler2DArray maps, int layer, vec3 p, vec3 n, float biasRel) {
  if (viewAbove(v, p, n) == 0.0) return 0.0;
  vec4 c;
  ivec2 texel;
  if (!viewTexel(v, p, c, texel)) return 1.0;
  vec3 t1, t2;
  planeTangents(n, kPlaneSpan * c.w, t1, t2);
  vec4 a = c + v.viewProj * vec4(t1, 0.0), b = c + v.viewProj * vec4(t2, 0.0);
  vec3 c0 = ndcAndInverseDepth(c);
  float plane = a.w > 0.0 && b.w > 0.0
                    ? planeDepthAt(c0, ndcAndInverseDepth(a) - c0, ndcAndInverseDepth(b) - c0,
                                   (vec2(texel) + 0.5) / v.params.w * 2.0 - 1.0)
                    : 0.0;
  if (plane <= 0.0) return litFromView(v, maps, layer, offsetReceiver(v, p, n), biasRel);
  float stored = storedDepth(v, maps, layer, texel);
  return stored == 0.0 || min(plane, c.w) <= stored * (1.0 + biasRel) ? 1.0 : 0.0;
}
