// Percentage-closer soft shadows (Fernando 2005), what game engines ship: one shadow map
// from the light's centre (hard slot 0), a blocker search over the region the light's
// extent projects to, then a percentage-closer filter whose width follows from similar
// triangles: w = lightSize * (d_receiver - d_blocker) / d_blocker.
// L.shade.y: the light's width (metres): sqrt(area) of a rect, a disk's diameter; L.shade.z:
// the depth tolerance.

const int kPcssBlockerTaps = 16;
const int kPcssFilterTaps = 32;
const float kPcssMaxRadiusTexels = 48.0;

// Vogel-disk tap i of n, radius 1, rotated by `phi` (per-pixel, against banding).
vec2 vogelTap(int i, int n, float phi) {
  float r = sqrt((float(i) + 0.5) / float(n));
  float a = float(i) * 2.39996323 + phi;
  return r * vec2(cos(a), sin(a));
}

// `slot`: the light face's shadow map (a room's light filters each face's map; for a side face
// the light's width stands in for its extent across that view, an approximation).
// Depth of the receiver's plane at uv offset duv from the receiver (depth dq, gradient of
// 1 / depth gradW), where it is nearer than dq; else dq (the plane receding behind the
// receiver says nothing about what blocks it).
float planeDepth(float dq, vec2 gradW, vec2 duv) {
  float w = 1.0 / dq + dot(gradW, duv);
  return w > 0.0 ? min(1.0 / w, dq) : dq;
}

// The map's reversed-Z depth at view uv t. Outside the window of a light's one face, 0 (nothing
// stored): that window holds the whole shadow region, so no caster lies beyond it, where a
// clamped read returns the edge texel's surface, which the receiver's plane, extrapolated past
// the edge, takes for a blocker (an unoccluded floor under a light 4 degrees up came out up to
// 22% dark near the edge). A face of several holds only its part of the region: there the
// clamped read stands in for the next face's texels.
float pcssTap(vec2 t, vec2 toMap, int slot, bool oneFace) {
  if (oneFace && (any(lessThan(t, vec2(0.0))) || any(greaterThan(t, vec2(1.0))))) return 0.0;
  return texture(uHardMaps, vec3(t * toMap, float(slot))).r;
}

float pcssShadow(int slot, vec3 p, vec3 n, LightGpu L) {
  LightViewGpu v = hardViews[slot];
  vec3 q = offsetReceiver(v, p, n);
  vec4 c = v.viewProj * vec4(q, 1.0);
  if (c.w <= 0.0) return 1.0;
  vec2 uv = 0.5 * c.xy / c.w + 0.5;
  if (any(lessThan(uv, vec2(0.0))) || any(greaterThan(uv, vec2(1.0)))) return 1.0;
  float dq = c.w;
  float res = v.params.w;
  float texelAngle = v.params.z;
  // A face smaller than the maps lives in their lower-left res^2 texels (render/depth_views.h):
  // the view's uv in [0, 1] is that corner's.
  vec2 toMap = vec2(res) / vec2(textureSize(uHardMaps, 0).xy);
  bool oneFace = L.outline.w <= 1;
  float phi = 6.2831853 * fract(sin(dot(gl_FragCoord.xy, vec2(12.9898, 78.233))) * 43758.5453);
  // Receiver-plane depth: each tap compares against the depth q's tangent plane has at that
  // texel, not q's own (a wall seen obliquely is not its own blocker). 1 / depth is affine in
  // the map's uv on a plane; its gradient from two points along the tangents.
  vec3 t1, t2;
  planeTangents(n, texelFootprint(v, dq), t1, t2);
  vec4 c1 = v.viewProj * vec4(q + t1, 1.0), c2 = v.viewProj * vec4(q + t2, 1.0);
  mat2 J = mat2(0.5 * c1.xy / c1.w + 0.5 - uv, 0.5 * c2.xy / c2.w + 0.5 - uv);
  vec2 dw = vec2(1.0 / c1.w - 1.0 / dq, 1.0 / c2.w - 1.0 / dq);
  vec2 gradW = vec2(0.0);
  if (!(abs(determinant(J)) > 1e-12 && c1.w > 0.0 && c2.w > 0.0) ||
      !planeGradient(vec3(J[0], dw.x), vec3(J[1], dw.y), gradW))
    gradW = vec2(0.0);

  // 1. Blocker search: the light's extent seen from q, on the near plane, in texels (radius).
  float searchTexels = min(0.5 * L.shade.y * (dq - v.params.x) / (dq * v.params.x) / texelAngle,
                           kPcssMaxRadiusTexels);
  float blockerSum = 0.0;
  int blockers = 0;
  for (int i = 0; i < kPcssBlockerTaps; ++i) {
    vec2 t = uv + vogelTap(i, kPcssBlockerTaps, phi) * searchTexels / res;
    float z = pcssTap(t, toMap, slot, oneFace);
    if (z <= 0.0) continue;
    float stored = linearDepthRz(z, v.params.x, v.params.y);
    if (stored * (1.0 + L.shade.z) < planeDepth(dq, gradW, t - uv)) {
      blockerSum += stored;
      ++blockers;
    }
  }
  if (blockers == 0) return 1.0;
  float blocker = blockerSum / float(blockers);

  // 2. Penumbra half-width (similar triangles), projected back to the map, in texels.
  float filterTexels = clamp(0.5 * L.shade.y * (dq - blocker) / (blocker * dq) / texelAngle, 1.0,
                             kPcssMaxRadiusTexels);

  // 3. Percentage-closer filter.
  float lit = 0.0;
  for (int i = 0; i < kPcssFilterTaps; ++i) {
    vec2 t = uv + vogelTap(i, kPcssFilterTaps, phi) * filterTexels / res;
    float z = pcssTap(t, toMap, slot, oneFace);
    float stored = z <= 0.0 ? 1e30 : linearDepthRz(z, v.params.x, v.params.y);
    lit += planeDepth(dq, gradW, t - uv) <= stored * (1.0 + L.shade.z) ? 1.0 : 0.0;
  }
  return lit / float(kPcssFilterTaps);
}
