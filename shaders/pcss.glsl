// Percentage-closer soft shadows (Fernando 2005), what game engines ship: one shadow map
// from the light's centre (hard slot 0), a blocker search over the region the light's
// extent projects to, then a percentage-closer filter whose width follows from similar
// triangles: w = lightSize * (d_receiver - d_blocker) / d_blocker.
uniform float uPcssLightSize;  // light's width (metres): sqrt(area) of a rect, a disk's diameter

const int kPcssBlockerTaps = 16;
const int kPcssFilterTaps = 32;
const float kPcssMaxRadiusTexels = 48.0;

// Vogel-disk tap i of n, radius 1, rotated by `phi` (per-pixel, against banding).
vec2 vogelTap(int i, int n, float phi) {
  float r = sqrt((float(i) + 0.5) / float(n));
  float a = float(i) * 2.39996323 + phi;
  return r * vec2(cos(a), sin(a));
}

float pcssShadow(vec3 p, vec3 n, LightGpu L) {
  LightViewGpu v = hardViews[0];
  vec3 q = offsetReceiver(v, p, n);
  vec4 c = v.viewProj * vec4(q, 1.0);
  if (c.w <= 0.0) return 1.0;
  vec2 uv = 0.5 * c.xy / c.w + 0.5;
  if (any(lessThan(uv, vec2(0.0))) || any(greaterThan(uv, vec2(1.0)))) return 1.0;
  float dq = c.w;
  float res = v.params.w;
  float texelAngle = v.params.z;
  float phi = 6.2831853 * fract(sin(dot(gl_FragCoord.xy, vec2(12.9898, 78.233))) * 43758.5453);

  // 1. Blocker search: the light's extent seen from q, on the near plane, in texels (radius).
  float searchTexels = min(0.5 * uPcssLightSize * (dq - v.params.x) / (dq * v.params.x) / texelAngle,
                           kPcssMaxRadiusTexels);
  float blockerSum = 0.0;
  int blockers = 0;
  for (int i = 0; i < kPcssBlockerTaps; ++i) {
    vec2 t = uv + vogelTap(i, kPcssBlockerTaps, phi) * searchTexels / res;
    float z = texture(uHardMaps, vec3(t, 0.0)).r;
    if (z <= 0.0) continue;
    float stored = linearDepthRz(z, v.params.x, v.params.y);
    if (stored * (1.0 + uBiasRel) < dq) {
      blockerSum += stored;
      ++blockers;
    }
  }
  if (blockers == 0) return 1.0;
  float blocker = blockerSum / float(blockers);

  // 2. Penumbra half-width (similar triangles), projected back to the map, in texels.
  float filterTexels = clamp(0.5 * uPcssLightSize * (dq - blocker) / (blocker * dq) / texelAngle, 1.0,
                             kPcssMaxRadiusTexels);

  // 3. Percentage-closer filter.
  float lit = 0.0;
  for (int i = 0; i < kPcssFilterTaps; ++i) {
    vec2 t = uv + vogelTap(i, kPcssFilterTaps, phi) * filterTexels / res;
    float z = texture(uHardMaps, vec3(t, 0.0)).r;
    float stored = z <= 0.0 ? 1e30 : linearDepthRz(z, v.params.x, v.params.y);
    lit += dq <= stored * (1.0 + uBiasRel) ? 1.0 : 0.0;
  }
  return lit / float(kPcssFilterTaps);
}
