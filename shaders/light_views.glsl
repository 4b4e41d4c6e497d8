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

// True when p is in front of view v's eye and inside its window: the test that picks which of
// a light's faces holds a point (each face's centre view covers the directions it owns).
bool inWindow(LightViewGpu v, vec3 p) {
  vec4 c = v.viewProj * vec4(p, 1.0);
  return c.w > 0.0 && all(lessThanEqual(abs(c.xy), vec2(c.w)));
}

// 1 when the (offset) receiver q is nearer to view v than the surface stored in layer
// `layer` of `maps`; 0 when behind it. Points outside the view's window are unshadowed.
// biasRel: depth tolerance as a fraction of view depth.
float litFromView(LightViewGpu v, sampler2DArray maps, int layer, vec3 q, float biasRel) {
  vec4 c = v.viewProj * vec4(q, 1.0);
  if (c.w <= 0.0) return 1.0;
  vec2 ndc = c.xy / c.w;
  if (any(greaterThan(abs(ndc), vec2(1.0)))) return 1.0;
  float res = v.params.w;
  ivec2 texel = min(ivec2((0.5 * ndc + 0.5) * res), ivec2(int(res) - 1));
  float z = texelFetch(maps, ivec3(texel, layer), 0).r;
  if (z <= 0.0) return 1.0;  // cleared: nothing between the view and the far plane
  float stored = linearDepthRz(z, v.params.x, v.params.y);
  return c.w <= stored * (1.0 + biasRel) ? 1.0 : 0.0;  // c.w = view depth of q
}

// Irradiance weight of a light sample at `eye` (the light's normal lightDir) for a receiver
// (p, n): cos_i cos_l / r^2.
float sampleWeight(vec3 eye, vec3 p, vec3 n, vec3 lightDir) {
  vec3 toL = eye - p;
  float r2 = max(dot(toL, toL), 1e-30);
  vec3 l = toL * inversesqrt(r2);
  return max(dot(n, l), 0.0) * max(-dot(l, lightDir), 0.0) / r2;
}

// The sample test for any view (a side face's, whose eyes are off its view plane): 0 when
// v's eye is below the receiver's tangent plane (p, n), else litFromView at the receiver
// offset by kNormalOffsetTexels footprints.
float viewLit(LightViewGpu v, sampler2DArray maps, int layer, vec3 p, vec3 n, float biasRel) {
  if (dot(n, v.eye.xyz - p) <= 0.0) return 0.0;
  return litFromView(v, maps, layer, offsetReceiver(v, p, n), biasRel);
}
