#version 450
// Accumulated shadow maps (Heckbert & Herf 1997), per frame: each G-buffer pixel gets one
// vote from each light-sample view of the batch that sees it. (sum V, count) accumulate, the
// count over the samples above the pixel's horizon: the factor sum V / count is the visible
// fraction of the light's part above it (the shade pass's; shaders/shade.frag).
// A light split into faces (shadow/light_view.h) votes face by face: a pixel takes the votes of
// the first face whose centre view holds it (face 0 when none does). With POINT_FACES
// (shadow::votesFromPointFaces) it takes each light point's vote from the face whose cone from
// that point holds it (votesFor, light_views.glsl; the views are fitted to those cones), or,
// where no face of the plan's does, from that centre face.
#include "common.glsl"
#include "light_views.glsl"
#include "sample_views.glsl"
layout(local_size_x = 8, local_size_y = 8) in;

layout(binding = BIND_TEX_GBUFFER_POSITION) uniform sampler2D gPosition;
layout(binding = BIND_TEX_GBUFFER_NORMAL) uniform sampler2D gNormal;
layout(binding = BIND_TEX_VIEW_MAPS) uniform sampler2DArray uViewMaps;
layout(std430, binding = BIND_SSBO_VIEWS) readonly buffer Views { LightViewGpu views[]; };
layout(std430, binding = BIND_SSBO_FACE_VIEWS) readonly buffer FaceViews { LightViewGpu faceViews[]; };
layout(rg32f, binding = BIND_IMAGE_OUTPUT) uniform image2D uAccum;

uniform ivec2 uSize;
uniform int uViewFirst;
uniform int uViewCount;
uniform float uBiasRel;
uniform vec3 uLightDir;
uniform int uWeighted;   // 1: irradiance weighting
uniform int uFace;       // the face whose views this batch holds (of uConeFaces, light_views.glsl)
uniform int uGeneral;    // 1: the face's eyes are off its view plane (lam_vote.comp)

void main() {
  ivec2 px = ivec2(gl_GlobalInvocationID.xy);
  if (px.x >= uSize.x || px.y >= uSize.y) return;
  vec4 pos = texelFetch(gPosition, px, 0);
  if (pos.w == 0.0) return;
  int centreOwner = 0;  // where no face owns the pixel from a light point
  if (uConeFaces > 1) {
    while (centreOwner < uConeFaces && !inWindow(faceViews[centreOwner], pos.xyz)) ++centreOwner;
    if (centreOwner == uConeFaces) centreOwner = 0;
  }
#ifdef POINT_FACES
  const vec3 q = ownFrame(pos.xyz);
  const int kind = uKindOfFace[uFace];
  if (uConeFaces > 1 && centreOwner != uFace && !mayHold(kind, q)) return;  // no vote of this batch's
  const bool every = uConeFaces <= 1 || surelyHolds(kind, q);  // every vote of this batch's
#define TAKES_VOTE(eye) (every || votesFor(uFace, centreOwner, ownFrame(eye), q))
#else
  if (centreOwner != uFace) return;  // another face's pixel
#define TAKES_VOTE(eye) true
#endif
  vec3 n = geometricNormal(texelFetch(gNormal, px, 0));  // the seen side's, see common.glsl
  vec2 acc = imageLoad(uAccum, px).xy;
  // Three loops, not one with the choices inside it: llvmpipe pays for both sides of a branch
  // in a loop, uniform or not.
  if (uGeneral == 0) {
    LightViewGpu v0 = views[uViewFirst];
    SampleReceiver r = sampleReceiver(pos.xyz, n, kNormalOffsetTexels * texelFootprint(v0, viewDepth(v0, pos.xyz)), uBiasRel);
    if (uWeighted == 0) {
      for (int i = 0; i < uViewCount; ++i) {
        if (!TAKES_VOTE(views[uViewFirst + i].eye.xyz)) continue;  // another face's vote
        acc.x += sampleLit(uViewFirst + i, r, uViewMaps, i);
        acc.y += sampleAbove(uViewFirst + i, r);
      }
    } else {
      for (int i = 0; i < uViewCount; ++i) {
        vec3 eye = views[uViewFirst + i].eye.xyz;
        if (!TAKES_VOTE(eye)) continue;
        float w = sampleWeight(eye, pos.xyz, n, uLightDir);
        acc.x += w * sampleLit(uViewFirst + i, r, uViewMaps, i);
        acc.y += w;
      }
    }
  } else {
    for (int i = 0; i < uViewCount; ++i) {
      LightViewGpu v = views[uViewFirst + i];
      if (!TAKES_VOTE(v.eye.xyz)) continue;
      float w = uWeighted == 0 ? viewAbove(v, pos.xyz, n) : sampleWeight(v.eye.xyz, pos.xyz, n, uLightDir);
      acc.x += w * viewLit(v, uViewMaps, i, pos.xyz, n, uBiasRel);
      acc.y += w;
    }
  }
  imageStore(uAccum, px, vec4(acc, 0.0, 0.0));
}
