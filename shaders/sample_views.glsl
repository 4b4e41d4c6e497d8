// The N light-sample views of one light (shadow::fitLightViews): they share orientation,
// near/far and window size, so a point's view depth is the same in all of them and one
// depth threshold serves every view; per view only the eye offset and window shear differ.

// Per view: (eye offset from the light centre along the views' x and y axes in metres,
// projection shear P20, P21).
layout(std140, binding = BIND_UBO_SAMPLE_VIEWS) uniform SampleViews { vec4 uSampleShear[1024]; };
uniform mat4 uSampleFrame;  // world -> the light centre's view space (the shared rotation)
uniform vec4 uSampleProj;   // P00, P11, near, far of every sample view
uniform float uSampleRes;   // texels per side

// The reversed-Z depth value a surface at view depth d has in every sample view, lowered by
// the relative bias: a receiver at depth d is lit in a view where the stored z <= this.
float sampleDepthThreshold(float d, float biasRel) {
  float n = uSampleProj.z, f = uSampleProj.w;
  float dd = d / (1.0 + biasRel);
  return n * f / (dd * (f - n)) - n / (f - n);
}

// A receiver in the centre's view space: its surface point pc, unit normal nc (of the side
// the camera sees), the point qc offset off the surface for the depth test, and qc's depth
// threshold (sampleDepthThreshold).
struct SampleReceiver {
  vec3 pc;
  vec3 nc;
  vec3 qc;
  float zThr;
};

SampleReceiver sampleReceiver(vec3 p, vec3 n, float offsetMetres, float biasRel) {
  SampleReceiver r;
  r.pc = (uSampleFrame * vec4(p, 1.0)).xyz;
  r.nc = mat3(uSampleFrame) * n;
  r.qc = r.pc + r.nc * offsetMetres;
  r.zThr = sampleDepthThreshold(-r.qc.z, biasRel);
  return r;
}

// 1 when view i's eye is above the receiver's tangent plane and the receiver is nearer to
// view i than the surface stored in layer `layer` of `maps`. A sample below the horizon is
// blocked by the receiver's own surface, as a ray to it would be. Outside the view: lit; where
// the map holds nothing (cleared: 0) lit too, also for a receiver beyond the far plane, whose
// threshold is negative (litFromView's rule: a tilted light's window sees floor behind the
// shadow region, and that floor came out shadowed).
float sampleLit(int i, SampleReceiver r, sampler2DArray maps, int layer) {
  vec4 sh = uSampleShear[i];
  if (dot(r.nc, vec3(sh.xy, 0.0) - r.pc) <= 0.0) return 0.0;
  vec3 qc = r.qc;
  float zThr = r.zThr;
  vec2 ndc = uSampleProj.xy * (qc.xy - sh.xy) / (-qc.z) - sh.zw;
  if (any(greaterThan(abs(ndc), vec2(1.0)))) return 1.0;
  ivec2 t = min(ivec2((0.5 * ndc + 0.5) * uSampleRes), ivec2(int(uSampleRes) - 1));
  float z = texelFetch(maps, ivec3(t, layer), 0).r;
  return z <= 0.0 || z <= zThr ? 1.0 : 0.0;
}
