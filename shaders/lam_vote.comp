#version 450
// LAM precompute, step 2: every LAM entry (a peeled surface point) gets one vote from each
// light-sample view that sees it, weighted by 1 (the paper's attenuation) or by the sample's
// cos_i cos_l / r^2 at the entry (irradiance weighting). Runs per batch of views so memory
// stays bounded and the previewer can rebuild progressively. Each entry is a surfel:
// (depth, sum w V, sum w, packed normal in the centre's view space), w = 1 for a sample above
// the entry's horizon in unweighted votes (0 below it): sum V / sum w is then the visible
// fraction of the light's part above the horizon, the shade pass's factor (shaders/shade.frag).
// A light split into faces: each face's layers take its own views' votes. With POINT_FACES
// (shadow::votesFromPointFaces) a batch of one face's views votes into every face's layers
// (within Lam's rectangles), and a layer point takes the vote of each light point from which
// that face's cone holds it (votesFor, light_views.glsl: the views are fitted to those cones),
// or, where no face of the plan's does, of its own face's view.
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
uniform int uGeneral;      // 1: the batch face's eyes are off its view plane (a side face): test
                           // each view through its own matrix, not the shared-frame shortcut
uniform ivec4 uTexelRect;  // the texels [x0, x1) x [y0, y1) the batch's votes may reach (Lam::voteRects_)
uniform int uViewFace;     // the face whose views the batch holds
uniform int uOwnFace;      // the face whose layers these are

void main() {
  ivec2 t = ivec2(gl_GlobalInvocationID.xy) + uTexelRect.xy;
  if (t.x >= uTexelRect.z || t.y >= uTexelRect.w) return;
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
#ifdef POINT_FACES
    const vec3 q = ownFrame(p);
    const int kind = uKindOfFace[uViewFace];
    if (uViewFace != uOwnFace && !mayHold(kind, q)) continue;  // no vote of this batch's
    const bool every = surelyHolds(kind, q);  // every vote of this batch's
#define TAKES_VOTE(eye) (every || votesFor(uViewFace, uOwnFace, ownFrame(eye), q))
#else
#define TAKES_VOTE(eye) true
#endif
    ivec3 slot = ivec3(t, uSliceFirst + k);
    vec4 acc = imageLoad(uLamImage, slot);
    acc.x = d;
    acc.w = packNormal(mat3(uCentreView) * n);  // the entry's normal in the centre's view space
    // Three loops, not one with the choices inside it: llvmpipe pays for both sides of a
    // branch in a loop, uniform or not.
    if (uGeneral == 0) {
      LightViewGpu v0 = views[uViewFirst];
      SampleReceiver r = sampleReceiver(p, n, kNormalOffsetTexels * texelFootprint(v0, viewDepth(v0, p)), uBiasRel);
      if (uWeighted == 0) {
        float lit = 0.0, count = 0.0;
        for (int i = 0; i < uViewCount; ++i) {
          if (!TAKES_VOTE(views[uViewFirst + i].eye.xyz)) continue;  // another face's vote
          lit += sampleLit(uViewFirst + i, r, uViewMaps, i);
          count += sampleAbove(uViewFirst + i, r);
        }
        acc.y += lit;
        acc.z += count;
      } else {
        for (int i = 0; i < uViewCount; ++i) {
          vec3 eye = views[uViewFirst + i].eye.xyz;
          if (!TAKES_VOTE(eye)) continue;
          float w = sampleWeight(eye, p, n, uLightDir);
          acc.y += w * sampleLit(uViewFirst + i, r, uViewMaps, i);
          acc.z += w;
        }
      }
    } else {
      for (int i = 0; i < uViewCount; ++i) {
        LightViewGpu v = views[uViewFirst + i];
        if (!TAKES_VOTE(v.eye.xyz)) continue;
        float w = uWeighted == 0 ? viewAbove(v, p, n) : sampleWeight(v.eye.xyz, p, n, uLightDir);
        acc.y += w * viewLit(v, uViewMaps, i, p, n, uBiasRel);
        acc.z += w;
      }
    }
    imageStore(uLamImage, slot, acc);
  }
}
