#version 450
#include "bindings.h"
// LAM precompute, step 1: depth-peel the light-centre view. Layer k keeps the nearest
// surface farther than layer k-1 by more than epsilon. Peeling the centre view, rather than
// forward-warping the sample views' pixels, gives every covered LAM texel its surfaces with
// no holes: each layer is a rasterized image, not a scatter of warped samples.
in vec3 vPosition;
in vec3 vNormal;
uniform vec3 uEye;      // light centre
uniform vec3 uAxis;     // the face's axis (the view direction)
uniform int uLayer;
uniform float uEpsRel;  // epsilon as a fraction of depth
layout(binding = BIND_TEX_PASS_INPUT) uniform sampler2D uPrevious;  // layer k-1: (depth, normal); depth 0 = empty
layout(location = 0) out vec4 outLayer;           // (depth in metres, normal facing the eye)
void main() {
  float d = dot(vPosition - uEye, uAxis);
  if (uLayer > 0) {
    float prev = texelFetch(uPrevious, ivec2(gl_FragCoord.xy), 0).x;
    if (prev == 0.0 || d <= prev * (1.0 + uEpsRel)) discard;
  }
  // The geometric normal (see common.glsl), facing the light's centre.
  vec3 n = cross(dFdx(vPosition), dFdy(vPosition));
  n = length(n) > 0.0 ? normalize(n) : normalize(vNormal);
  if (dot(n, uEye - vPosition) < 0.0) n = -n;
  outLayer = vec4(d, n);
}
