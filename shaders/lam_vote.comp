#version 450
// LAM precompute, step 2: every LAM entry (a peeled surface point) gets one vote from each
// light-sample view that sees it, weighted by 1 (the paper's attenuation) or by the sample's
// cos_i cos_l / r^2 at the entry (irradiance weighting). Runs per batch of views so memory
// stays bounded and the previewer can rebuild progressively. Each entry is a surfel:
// (depth, sum w V, sum w, packed normal in the centre's view space).
#include "common.glsl"
#include "light_views.glsl"
#include "sample_views.glsl"
layout(local_size_x = 8, local_size_y = 8) in;

layout(binding = BIND_TEX_PASS_INPUT) uniform sampler2DArray uPeel;      // (depth, normal) per layer
layout(binding = BIND_TEX_VIEW_MAPS) uniform sampler2DArray uViewMaps;  // the batch's depth views
layout(std430, binding = BIND_SSBO_VIEWS) readonly buffer Views { LightViewGpu views[]; };  // for eyes and offsets
layout(rgba32f, binding = BIND_IMAGE_OUTPUT) uniform image2DArray uLamImage;

uniform mat4 uCentreInvView;
uniform mat4 uCentreView;
uniform vec4 uCentreProj;  // P00, P11, P20, P21 of the centre view's projection
uniform int uResolution;
uniform int uLayers;
uniform int uViewFirst;    // index of the batch's first view in `views`
uniform int uViewCount;
uniform float uBiasRel;
uniform int uWeighted;     // 1: irradiance weighting
uniform vec3 uLightDir;
uniform int uSliceFirst;   // the face's first slice in uPeel and uLamImage
uniform int uGeneral;      // 1: the face's eyes are off its view plane (a side face): test each
                           // view through its own matrix, not the shared-frame shortcut

void main() {
  ivec2 t = ivec2(gl_GlobalInvocationID.xy);
  if (t.x >= uResolution || t.y >= uResolution) return;
  vec2 ndc = (vec2(t) + 0.5) / float(uResolution) * 2.0 - 1.0;
  for (int k = 0; k < uLayers; ++k) {
    vec4 e = texelFetch(uPeel, ivec3(t, uSliceFirst + k), 0);
    if (e.x == 0.0) break;
    // Reconstruct the entry's world point from the centre view's texel centre and depth.
    float d = e.x;
    vec3 pv = vec3(d * (ndc.x + uCentreProj.z) / uCentreProj.x,
                   d * (ndc.y + uCentreProj.w) / uCentreProj.y, -d);
    vec3 p = (uCentreInvView * vec4(pv, 1.0)).xyz;
    vec3 n = e.yzw;
    ivec3 slot = ivec3(t, uSliceFirst + k);
    vec4 acc = imageLoad(uLamImage, slot);
    acc.x = d;
    acc.w = packNormal(mat3(uCentreView) * n);  // the entry's normal in the centre's view space
    if (uGeneral == 0) {
      LightViewGpu v0 = views[uViewFirst];
      SampleReceiver r = sampleReceiver(p, n, kNormalOffsetTexels * texelFootprint(v0, viewDepth(v0, p)), uBiasRel);
      if (uWeighted == 0) {
        float lit = 0.0;
        for (int i = 0; i < uViewCount; ++i) lit += sampleLit(uViewFirst + i, r, uViewMaps, i);
        acc.y += lit;
        acc.z += float(uViewCount);
      } else {
        for (int i = 0; i < uViewCount; ++i) {
          float w = sampleWeight(views[uViewFirst + i].eye.xyz, p, n, uLightDir);
          acc.y += w * sampleLit(uViewFirst + i, r, uViewMaps, i);
          acc.z += w;
        }
      }
    } else {
      for (int i = 0; i < uViewCount; ++i) {
        LightViewGpu v = views[uViewFirst + i];
        float w = uWeighted == 0 ? 1.0 : sampleWeight(v.eye.xyz, p, n, uLightDir);
        acc.y += w * viewLit(v, uViewMaps, i, p, n, uBiasRel);
        acc.z += w;
      }
    }
    imageStore(uLamImage, slot, acc);
  }
}
