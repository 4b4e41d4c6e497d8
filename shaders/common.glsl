// Shared GLSL: light views, reversed-Z depth, the light list, Lambert's polygon irradiance and
// a disk's.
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
// radiance = colour * intensity, w = 1 where its shadow factor is the visible fraction of its samples above the receiver's horizon (ATT_HORIZON); outline = (first vertex, vertex count) in the outline buffer
// (a rect's corners; no vertices for other types), first hard shadow-map slot (-1 none), hard
// slots (one per face); shade = (the shade pass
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

// atan(y, x) to float rounding: Mesa lowers GLSL's atan to a polynomial whose leading
// coefficient is 0.99998 (2e-5 relative near 0, which the disk's segment integral, a sum of
// angles that cancel at grazing incidence, would amplify). Reduced to [0, 1], halved twice by
// atan t = 2 atan(t / (1 + sqrt(1 + t^2))) to |u| <= tan(pi / 16), then its Taylor series
// (truncation below 3e-10).
float atanPrecise(float y, float x) {
  float ay = abs(y), ax = abs(x);
  float mx = max(ay, ax);
  if (mx == 0.0) return 0.0;
  float t = min(ay, ax) / mx;
  t = t / (1.0 + sqrt(1.0 + t * t));
  t = t / (1.0 + sqrt(1.0 + t * t));
  float t2 = t * t;
  float a = 4.0 * t * (1.0 - t2 * (1.0 / 3.0 - t2 * (0.2 - t2 * (1.0 / 7.0 - t2 * (1.0 / 9.0 - t2 / 11.0)))));
  if (ay > ax) a = 1.57079632679490 - a;
  if (x < 0.0) a = 3.14159265358979 - a;
  return y < 0.0 ? -a : a;
}

// log(1 + x) / x for x > -1, to float rounding (Mesa's log is a polynomial of its own): for
// |x| < 1/2 by log(1 + x) = 2 atanh(x / (2 + x)), else from u = 1 + x = 2^e m,
// m in [sqrt(1/2), sqrt(2)), log m = 2 atanh((m - 1) / (m + 1)); atanh by its series to y^13
// (|y| <= 1/3, truncation below 2e-8 relative; 1e-12 on the second branch, |y| < 0.18).
float atanhSeries(float y) {  // atanh(y) / y
  float y2 = y * y;
  return 1.0 + y2 * (1.0 / 3.0 + y2 * (0.2 + y2 * (1.0 / 7.0 + y2 * (1.0 / 9.0 + y2 * (1.0 / 11.0 + y2 / 13.0)))));
}
float log1pOverX(float x) {
  if (abs(x) < 0.5) return 2.0 / (2.0 + x) * atanhSeries(x / (2.0 + x));
  int e;
  float m = frexp(1.0 + x, e);
  if (m < 0.70710678) {
    m *= 2.0;
    e -= 1;
  }
  float y = (m - 1.0) / (m + 1.0);
  return (float(e) * 0.693147180559945 + 2.0 * y * atanhSeries(y)) / x;
}

// sin^2(psi / 2) from c = cos psi and s = sin psi, without cancellation near psi = 0.
float halfSin2(float c, float s) { return c > 0.0 ? s * s / (2.0 * (1.0 + c)) : 0.5 * (1.0 - c); }

// The integral of cos_i cos_l / r^2 over the part of a disk above p's horizon, for a disk
// straddling it (scene::diskSegmentIrradiance, whose comment derives it): the contour integral
// over the rim's arc above the horizon in closed form plus Lambert's edge term for the chord,
// in units of sqrt(h^2 + r^2 + R^2), in the cancellation-free forms the CPU uses. No GLSL
// trigonometry: the arc's ends come from the horizon's line by the angle-sum formulas.
float diskSegmentIrradiance(vec3 c, vec3 d, float Rw, vec3 p, vec3 n) {
  vec3 v = p - c;
  float hw = dot(v, d);
  vec3 w = v - hw * d;
  float rw = length(w);
  vec3 u1 = rw > 0.0 ? w / rw : normalize(cross(d, abs(d.x) < 0.9 ? vec3(1.0, 0.0, 0.0) : vec3(0.0, 1.0, 0.0)));
  vec3 u2 = cross(d, u1);
  float n1 = dot(n, u1), n2 = dot(n, u2), nd = dot(n, d);
  float invL = inversesqrt(dot(v, v) + Rw * Rw);
  float h = hw * invL, r = rw * invL, R = Rw * invL;
  // The rim above the horizon: psi in psiN +- mu, cos mu = -s0 / kappa.
  float m12 = length(vec2(n1, n2));
  float s0 = -(r * n1 + h * nd), kappa = R * m12;
  if (s0 + kappa <= 0.0 || m12 == 0.0) return 0.0;
  float sinK = sqrt(max((kappa - s0) * (kappa + s0), 0.0));
  float mu = atanPrecise(sinK, -s0);
  float cMu = -s0 / kappa, sMu = sinK / kappa, cN = n1 / m12, sN = n2 / m12;
  float c0 = cN * cMu + sN * sMu, s0p = sN * cMu - cN * sMu;  // psi0 = psiN - mu
  float c1 = cN * cMu - sN * sMu, s1p = sN * cMu + cN * sMu;  // psi1 = psiN + mu
  float hs0 = halfSin2(c0, s0p), hs1 = halfSin2(c1, s1p);
  float rho = 2.0 * R * r, a = sqrt(h * h + (r + R) * (r + R)), b = sqrt(h * h + (r - R) * (r - R));
  float S = a * b, eps = (a - b) / (a + b), epsRho = 2.0 / ((a + b) * (a + b)), b2 = 2.0 * b / (a + b);
  float X = h * h + (R - r) * (R + r);
  float P = X >= 0.0 ? S + X : 4.0 * h * h * r * r / (S - X);
  // (Theta(psi) - psi) / rho at psi0 and psi1.
  float den0 = b2 + 2.0 * eps * hs0, den1 = b2 + 2.0 * eps * hs1;
  float z0 = eps * s0p / den0, z1 = eps * s1p / den1;
  float t0 = abs(z0) < 1e-2 ? 1.0 - z0 * z0 * (1.0 / 3.0 - 0.2 * z0 * z0) : atanPrecise(z0, 1.0) / z0;
  float t1 = abs(z1) < 1e-2 ? 1.0 - z1 * z1 * (1.0 / 3.0 - 0.2 * z1 * z1) : atanPrecise(z1, 1.0) / z1;
  float dDelta = 2.0 * epsRho * (t1 * s1p / den1 - t0 * s0p / den0);
  float term1 = R * R * (nd * P + 2.0 * r * h * n1) / (S * (1.0 + S)) * (2.0 * mu);
  float term2 = R * (h * n1 + r * nd * (X - 2.0 * h * h)) / S * dDelta;
  float dc = 2.0 * sN * sMu;
  float q0 = b * b + 2.0 * rho * hs0;
  float term3 = R * h * n2 * log1pOverX(rho * dc / q0) * dc / q0;
  vec3 v1 = vec3(R * c1 - r, R * s1p, -h);
  vec3 chord = 2.0 * R * sMu * vec3(sN, -cN, 0.0);
  vec3 cr = cross(v1, chord);
  float cl = length(cr);
  float chordTerm = cl > 0.0 ? atanPrecise(cl, dot(v1, v1 + chord)) * dot(vec3(n1, n2, nd), cr) / cl : 0.0;
  return max(-0.5 * (term1 + term2 + term3 + chordTerm), 0.0);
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
