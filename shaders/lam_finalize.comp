#version 450
// LAM precompute, step 3: packs the accumulated entries into the display format read by
// lam_lookup.glsl, 8 bytes per entry instead of 16, and marks each texel's last entry so the
// lookup fetches only the layers a texel has (most have one).
//   x = floatBitsToUint(depth in metres), sign bit set on the texel's last entry; 0 = empty
//   y = attenuation in 16 bits | octahedral normal (centre view space) in 8 + 8 bits
#include "common.glsl"
layout(local_size_x = 8, local_size_y = 8) in;

layout(binding = BIND_TEX_PASS_INPUT) uniform sampler2DArray uEntries;  // (depth, sum wV, sum w, entry normal)
layout(rg32ui, binding = BIND_IMAGE_OUTPUT) uniform writeonly uimage2DArray uDisplay;
uniform int uResolution;
uniform int uLayers;
uniform int uSliceFirst;  // the face's first slice

void main() {
  ivec2 t = ivec2(gl_GlobalInvocationID.xy);
  if (t.x >= uResolution || t.y >= uResolution) return;
  int count = 0;
  for (int k = 0; k < uLayers; ++k) {
    if (texelFetch(uEntries, ivec3(t, uSliceFirst + k), 0).x == 0.0) break;
    ++count;
  }
  for (int k = 0; k < uLayers; ++k) {
    uvec2 entry = uvec2(0u);
    if (k < count) {
      vec4 e = texelFetch(uEntries, ivec3(t, uSliceFirst + k), 0);
      float att = e.z > 0.0 ? clamp(e.y / e.z, 0.0, 1.0) : 0.0;
      uvec2 oct = uvec2(round((octEncode(unpackNormal(e.w)) * 0.5 + 0.5) * 255.0));
      entry.x = floatBitsToUint(k == count - 1 ? -e.x : e.x);
      entry.y = (uint(round(att * 65535.0)) << 16) | (oct.x << 8) | oct.y;
    }
    imageStore(uDisplay, ivec3(t, uSliceFirst + k), uvec4(entry, 0u, 0u));
  }
}
