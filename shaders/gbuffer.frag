#version 450
#include "common.glsl"
// G-buffer: world position (w = 1 where covered), shading normal facing the camera, albedo.
in vec3 vPosition;
in vec3 vNormal;
in vec2 vUv;
uniform vec4 uBaseColor;  // linear RGBA
uniform vec3 uEye;        // camera position, world space
#ifdef HAS_TEXTURE
layout(binding = BIND_TEX_PASS_INPUT) uniform sampler2D uBaseColorTex;  // SRGB8_ALPHA8: decoded on sampling
#endif
layout(location = 0) out vec4 outPosition;
layout(location = 1) out vec4 outNormal;
layout(location = 2) out vec4 outAlbedo;
void main() {
  vec3 n = normalize(vNormal);
  vec3 g = cross(dFdx(vPosition), dFdy(vPosition));
  g = length(g) > 0.0 ? normalize(g) : n;
  // Two-sided: both normals face the viewer.
  if (dot(g, uEye - vPosition) < 0.0) g = -g;
  if (dot(n, g) < 0.0) n = -n;
  vec4 albedo = uBaseColor;
#ifdef HAS_TEXTURE
  albedo *= texture(uBaseColorTex, vUv);
#endif
  outPosition = vec4(vPosition, 1.0);
  outNormal = vec4(octEncode(n), octEncode(g));
  outAlbedo = albedo;
}
