// Shared GLSL: light views, reversed-Z depth, the light list, Lambert's polygon irradiance.
// World space is metres, y up. Depth views use reversed Z with clip z in [0, 1].
#include "bindings.h"

// A view from a point on a light (shadow/light_view.h). params = (near, far, texelAngle,
// resolution); eye = the view's position (world).
struct LightViewGpu {
  mat4 viewProj;
  mat4 view;
  vec4 params;
  vec4 eye;
};

// Light (scene/light.h). position.w = type (0 point, 1 rect, 2 disk); direction.w = shadowed;
// radiance = colour * intensity; outline = (first vertex, vertex count) in the outline buffer,
// first hard shadow-map slot (-1 none), hard slots (one per face); shade = (the shade pass
// that adds this light, its PCSS filter width in metres (0: not filtered), its shadow-test
// depth tolerance as a fraction of view depth, a disk's radius in metres (0 otherwise)).
struct LightGpu {
  vec4 position;
  vec4 direction;
  vec4 radiance;
  ivec4 outline;
  vec4 shade;
};

// View-space distance (metres) from a reversed-Z depth-buffer value.
float linearDepthRz(float z, float n, float f) { return n * f / (z * (f - n) + n); }

// Distance along a view's axis (metres) of the world point p.
float viewDepth(LightViewGpu v, vec3 p) { return -(v.view * vec4(p, 1.0)).z; }

// Texel footprint (metres) of view v at view depth d.
float texelFootprint(LightViewGpu v, float d) { return max(d, v.params.x) * v.params.z; }

// Accumulates one edge (a, b) of a polygon around the shading point into Lambert's sum:
// theta * (n . normalize(cross(a, b))), with a and b unit vectors from the point.
float lambertEdge(vec3 a, vec3 b, vec3 n) {
  vec3 c = cross(a, b);
  float s = length(c);
  if (s < 1e-9) return 0.0;
  return atan(s, dot(a, b)) * dot(n, c / s);
}

// The integral of cos_i cos_l / r^2 over a whole disk (centre c, unit normal d on its emitting
// side, radius R) at p in front of it with unit normal n, for a disk entirely above p's
// horizon: n . V, V the disk's vector irradiance in closed form (scene::diskIrradianceVector,
// whose comment derives it), in units of A = h^2 + r^2 + R^2 so that no term over- or
// underflows, with the cancellation-free form of the axial factor.
float diskIrradiance(vec3 c, vec3 d, float R, vec3 p, vec3 n) {
  vec3 v = p - c;
  float h = dot(v, d);
  vec3 w = v - h * d;  // offset from the axis
  float inv = 1.0 / (dot(v, v) + R * R);
  float h2 = h * h * inv, r2 = dot(w, w) * inv, R2 = R * R * inv;
  float r = sqrt(r2), Rn = sqrt(R2);
  float D = sqrt((h2 + (r - Rn) * (r - Rn)) * (h2 + (r + Rn) * (r + Rn)));
  float B = h2 + r2 - R2;
  float F = B > 0.0 ? 2.0 * R2 * h2 / (D * (D + B)) : 0.5 * (D - B) / D;
  float G = 2.0 * h * R2 * inv / (D * (1.0 + D));
  return max(-3.14159265358979 * (F * dot(n, d) + G * dot(n, w)), 0.0);
}

// Octahedral encoding of unit vectors (Cigolle et al. 2014): the G-buffer keeps two normals
// in one RGBA16F texel.
vec2 octEncode(vec3 n) {
  n /= abs(n.x) + abs(n.y) + abs(n.z);
  vec2 e = n.xy;
  if (n.z < 0.0) e = (1.0 - abs(n.yx)) * vec2(n.x >= 0.0 ? 1.0 : -1.0, n.y >= 0.0 ? 1.0 : -1.0);
  return e;
}
vec3 octDecode(vec2 e) {
  vec3 n = vec3(e, 1.0 - abs(e.x) - abs(e.y));
  if (n.z < 0.0) n.xy = (1.0 - abs(n.yx)) * vec2(n.x >= 0.0 ? 1.0 : -1.0, n.y >= 0.0 ? 1.0 : -1.0);
  return normalize(n);
}

// G-buffer normals: xy = shading normal (interpolated, for irradiance), zw = geometric
// normal (the triangle's, for shadow-test offsets and horizons: a ray leaving below the
// true surface is blocked by it, whatever the interpolated normal says).
vec3 shadingNormal(vec4 g) { return octDecode(g.xy); }
vec3 geometricNormal(vec4 g) { return octDecode(g.zw); }

// A unit vector in one float: octahedral coordinates quantized to 11 bits each, stored as the
// integer qx * 2048 + qy (< 2^22, so exact in a float32; no bit-casting, whose NaN patterns a
// float texture may not keep). About 0.1 degree of precision.
float packNormal(vec3 n) {
  vec2 q = round((octEncode(n) * 0.5 + 0.5) * 2047.0);
  return q.x * 2048.0 + q.y;
}
vec3 unpackNormal(float v) {
  float qx = floor(v / 2048.0);
  vec2 e = vec2(qx, v - qx * 2048.0) / 2047.0 * 2.0 - 1.0;
  return octDecode(e);
}
