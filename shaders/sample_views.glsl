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
// the camera sees), two tangent vectors t1, t2 of its plane (planeTangents), the point qc
// offset off the surface for the depth test where the receiver-plane test has no answer, and
// qc's depth threshold (sampleDepthThreshold); biasRel as given.
struct SampleReceiver {
  vec3 pc;
  vec3 nc;
  vec3 t1;
  vec3 t2;
  vec3 qc;
  float zThr;
  float biasRel;
};

SampleReceiver sampleReceiver(vec3 p, vec3 n, float offsetMetres, float biasRel) {
  SampleReceiver r;
  r.pc = (uSampleFrame * vec4(p, 1.0)).xyz;
  r.nc = mat3(uSampleFrame) * n;
  planeTangents(r.nc, kPlaneSpan * -r.pc.z, r.t1, r.t2);
  r.qc = r.pc + r.nc * offsetMetres;
  r.zThr = sampleDepthThreshold(-r.qc.z, biasRel);
  r.biasRel = biasRel;
  return r;
}

// (NDC, 1 / view depth) in sample view sh of a point x in the centre's view space.
vec3 sampleClip(vec4 sh, vec3 x) {
  float w = -x.z;
  return vec3(uSampleProj.xy * (x.xy - sh.xy) / w - sh.zw, 1.0 / w);
}

// 1 when view i's eye is above the receiver's tangent plane: the samples an unweighted vote
// counts, so that its factor is the visible fraction of the light's part above the horizon.
float sampleAbove(int i, SampleReceiver r) { return dot(r.nc, vec3(uSampleShear[i].xy, 0.0) - r.pc) > 0.0 ? 1.0 : 0.0; }

// 1 when view i's eye is above the receiver's tangent plane and no surface stored in layer
// `layer` of `maps` lies in front of the receiver by the receiver-plane test (planeDepthAt in
// light_views.glsl; the offset receiver qc where the texel's centre ray misses the plane). A
// sample below the horizon is blocked by the receiver's own surface, as a ray to it would be.
// Outside the view: lit; where the map holds nothing (cleared: 0) lit too, also for a
// receiver beyond the far plane, whose threshold is negative (litFromView's rule: a tilted
// light's window sees floor behind the shadow region, and that floor came out shadowed).
float sampleLit(int i, SampleReceiver r, sampler2DArray maps, int layer) {
  if (sampleAbove(i, r) == 0.0) return 0.0;
  vec4 sh = uSampleShear[i];
  vec3 c0 = sampleClip(sh, r.pc);
  if (any(greaterThan(abs(c0.xy), vec2(1.0)))) return 1.0;
  ivec2 t = min(ivec2((0.5 * c0.xy + 0.5) * uSampleRes), ivec2(int(uSampleRes) - 1));
  float z = texelFetch(maps, ivec3(t, layer), 0).r;
  float plane = planeDepthAt(c0, sampleClip(sh, r.pc + r.t1) - c0, sampleClip(sh, r.pc + r.t2) - c0,
                             (vec2(t) + 0.5) / uSampleRes * 2.0 - 1.0);
  float zThr = plane > 0.0 ? sampleDepthThreshold(min(plane, -r.pc.z), r.biasRel) : r.zThr;
  return z <= 0.0 || z <= zThr ? 1.0 : 0.0;
}
