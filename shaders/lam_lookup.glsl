// The LAM display lookup (paper section 1, display): project p into the light-centre view,
// pick in each of the 4 nearest texels the layer whose depth is within tolerance of p's,
// and filter their attenuations bilinearly over the texels that matched (so no blockiness at
// the LAM's resolution and no leaks across layers). A point that matches no layer was seen
// from no light sample: full shadow.

// RGBA32F, one slice per layer, nearest first: (depth from the centre view in metres,
// sum of weighted votes, sum of weights, 0); depth 0 marks an empty layer.
layout(binding = 5) uniform sampler2DArray uLam;
uniform mat4 uLamViewProj;
uniform mat4 uLamView;
uniform vec4 uLamParams;   // near, far, texelAngle, resolution
uniform vec4 uLamEye;      // light centre
uniform int uLamLayers;
uniform float uLamEpsRel;  // layer epsilon as a fraction of the centre-view depth

float lamShadow(vec3 p, vec3 n) {
  LightViewGpu v = LightViewGpu(uLamViewProj, uLamView, uLamParams, uLamEye);
  vec4 c = v.viewProj * vec4(p, 1.0);
  if (c.w <= 0.0) return 1.0;
  vec2 ndc = c.xy / c.w;
  if (any(greaterThan(abs(ndc), vec2(1.0)))) return 1.0;  // outside every view: unshadowed
  float d = c.w;
  // Tolerance: epsilon plus the depth change of p's surface across one texel (slope).
  vec3 toP = normalize(p - uLamEye.xyz);
  float cosT = max(abs(dot(n, toP)), 0.12);
  float tol = d * uLamEpsRel + texelFootprint(v, d) * (1.0 + sqrt(1.0 - cosT * cosT) / cosT);

  int res = int(uLamParams.w);
  vec2 st = (0.5 * ndc + 0.5) * float(res) - 0.5;
  ivec2 i0 = ivec2(floor(st));
  vec2 f = st - floor(st);
  float sum = 0.0, wsum = 0.0;
  for (int j = 0; j < 4; ++j) {
    ivec2 o = ivec2(j & 1, j >> 1);
    ivec2 q = clamp(i0 + o, ivec2(0), ivec2(res - 1));
    float w = (o.x == 1 ? f.x : 1.0 - f.x) * (o.y == 1 ? f.y : 1.0 - f.y);
    float bestErr = tol;
    vec4 best = vec4(0.0);
    for (int k = 0; k < uLamLayers; ++k) {
      vec4 e = texelFetch(uLam, ivec3(q, k), 0);
      if (e.x == 0.0) break;
      float err = abs(e.x - d);
      if (err < bestErr) {
        bestErr = err;
        best = e;
      }
    }
    if (best.z > 0.0) {
      sum += w * best.y / best.z;
      wsum += w;
    }
  }
  return wsum > 0.0 ? clamp(sum / wsum, 0.0, 1.0) : 0.0;  // clamp: float rounding of the weights
}
