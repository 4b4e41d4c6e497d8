#version 450
#include "bindings.h"
// Presents a linear HDR image on the window: exposure, clamp, sRGB encode.
in vec2 vUv;
layout(binding = BIND_TEX_PASS_INPUT) uniform sampler2D uImage;
uniform float uExposure;
uniform int uGrey;  // 1: show channel R as grey (attenuation views)
uniform vec3 uBackground;  // linear, behind the image where A < 1 (colour views)
out vec4 outColor;
vec3 toSrgb(vec3 c) {
  c = clamp(c, 0.0, 1.0);
  return mix(12.92 * c, 1.055 * pow(c, vec3(1.0 / 2.4)) - 0.055, step(0.0031308, c));
}
void main() {
  vec4 v = texture(uImage, vUv);
  vec3 c = uGrey != 0 ? vec3(v.r) : v.rgb * uExposure + (1.0 - v.a) * uBackground;
  outColor = vec4(uGrey != 0 ? clamp(c, 0.0, 1.0) : toSrgb(c), 1.0);
}
