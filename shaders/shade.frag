#version 450
// Deferred shading: Lambertian diffuse under every light with its exact unoccluded
// irradiance (Lambert's polygon formula, a disk's closed forms), times the light's shadow
// factor, plus ambient.
// The renderer draws one pass per soft light (render/renderer.h), added together: pass 0
// shades the ambient term, every light without a soft input (no shadow, shadow maps, PCSS)
// and the first soft light; pass k > 0 one more soft light. SHADOW_* defines pick the soft
// input the pass binds (shadow_lookup.glsl); LIGHT_POINT, LIGHT_RECT and LIGHT_DISK the light
// types the pass shades: only their code is compiled (with the disk's closed forms compiled
// in, a rect light's frame was 14% slower on llvmpipe). ATT_HORIZON, where the pass shades a
// light whose shadow factor is sampled with uniform weights (LightGpu radiance.w = 1), compiles
// the light's area above the horizon for its ATT output.
#include "common.glsl"
#include "shadow_lookup.glsl"

in vec2 vUv;
layout(binding = BIND_TEX_GBUFFER_POSITION) uniform sampler2D gPosition;  // xyz world, w = coverage
layout(binding = BIND_TEX_GBUFFER_NORMAL) uniform sampler2D gNormal;
layout(binding = BIND_TEX_GBUFFER_ALBEDO) uniform sampler2D gAlbedo;

layout(std140, binding = BIND_UBO_LIGHTS) uniform Lights { LightGpu lights[MAX_LIGHTS]; };
layout(std140, binding = BIND_UBO_OUTLINES) uniform Outlines { vec4 outlineVertices[4 * MAX_LIGHTS]; };
uniform int uLightCount;
uniform vec3 uAmbient;    // zero in passes after the first
uniform int uPass;        // this pass: it adds the lights whose shade.x is uPass
uniform int uShadowLight; // the light whose shadow factor outShadow carries

layout(location = 0) out vec4 outColor;   // linear RGB, A = coverage (added over passes)
layout(location = 1) out vec4 outShadow;  // R = light uShadowLight's shadow factor, G = coverage

const float kPi = 3.14159265358979;

// Lambert's formula over a convex outline (vertices first .. first + count - 1) clipped to the
// horizon dot(n, v) >= 0 of p, edge by edge with no branches (llvmpipe runs both sides of every
// branch under a mask): each edge contributes its part above the horizon (nothing when wholly
// below), and the clipped polygon's one horizon edge runs from where the outline leaves the
// upper half-space to where it comes back. The clip points are taken between the unit
// directions: the chord between two of them meets the horizon along the same ray as the edge
// between the vertices, and lambertEdge depends only on directions.
float lambertClipped(int first, int count, vec3 p, vec3 n) {
  float sum = 0.0;
  vec3 exitPoint = vec3(0.0), entryPoint = vec3(0.0);
  vec3 prev = normalize(outlineVertices[first + count - 1].xyz - p);
  float sPrev = dot(n, prev);
  for (int i = 0; i < count; ++i) {
    vec3 cur = normalize(outlineVertices[first + i].xyz - p);
    float sCur = dot(n, cur);
    bool prevUp = sPrev >= 0.0, curUp = sCur >= 0.0;
    vec3 cut = prev + (cur - prev) * (sPrev / (sPrev - sCur));  // used only where the edge crosses
    if (prevUp && !curUp) exitPoint = cut;
    if (!prevUp && curUp) entryPoint = cut;
    if (prevUp || curUp) sum += lambertEdge(prevUp ? prev : cut, curUp ? cur : cut, n);
    prev = cur;
    sPrev = sCur;
  }
  sum += lambertEdge(exitPoint, entryPoint, n);  // 0 without a crossing: both are zero
  return abs(0.5 * sum);
}

#ifdef LIGHT_DISK
// A disk light's heights over the plane through p with unit normal n (scene::diskHorizon):
// n . (q - p) over its points q spans n . (c - p) +- this spread.
float diskSpread(LightGpu L, vec3 n) {
  float nd = dot(n, L.direction.xyz);
  return L.shade.w * sqrt(max(1.0 - nd * nd, 0.0));
}
#endif

// Integral of cos_i cos_l / r^2 over the part of light l above p's horizon
// (scene::unoccludedIrradianceFactor): a disk in closed form (entirely above it: the whole
// disk's; straddling it: the segment above it), a rect by Lambert's formula on its outline.
float irradianceFactor(LightGpu L, vec3 p, vec3 n) {
  vec3 toLight = L.position.xyz - p;
#ifdef LIGHT_POINT
  if (L.position.w == 0.0) {
    float r2 = dot(toLight, toLight);
    return r2 > 0.0 ? max(dot(n, toLight), 0.0) / (r2 * sqrt(r2)) : 0.0;
  }
#endif
  if (dot(p - L.position.xyz, L.direction.xyz) <= 0.0) return 0.0;  // behind a one-sided light
#ifdef LIGHT_DISK
  if (L.position.w == 2.0) {
    float R = L.shade.w;
    float centre = dot(n, toLight), spread = diskSpread(L, n);
    if (centre + spread <= 0.0) return 0.0;  // entirely below the horizon
    if (centre - spread >= 0.0) return diskIrradiance(L.position.xyz, L.direction.xyz, R, p, n);
    return diskSegmentIrradiance(L.position.xyz, L.direction.xyz, R, p, n);  // straddling it
  }
#endif
#ifdef LIGHT_RECT
  return lambertClipped(L.outline.x, L.outline.y, p, n);
#else
  return 0.0;
#endif
}

#ifdef ATT_HORIZON
// The fraction of light L's area above the plane through p with unit normal n
// (scene::areaFractionAboveHorizon, which clips the polygon), in closed form and branch-free:
//  - a disk: its circular segment;
//  - a rect: its points are c0 + u e1 + v e3 for u, v uniform in [0, 1], so their height over
//    the plane is lo + A U + B V (U, V uniform, A >= B >= 0, lo the lowest corner's), and the
//    fraction below the plane is P(A U + B V <= t), t = -lo clamped to [0, A + B]: the
//    convolution of two uniforms, (R(t) - R(t - A) - R(t - B) + R(t - A - B)) / (2 A B) with
//    R(x) = max(x, 0)^2. Where B < 1e-3 A (an edge parallel to the plane) that cancels, and
//    P(A U <= t - B / 2) is used instead (exact to O(B / A)^2).
float areaAboveHorizon(LightGpu L, vec3 p, vec3 n) {
  float centre = dot(n, L.position.xyz - p);
#ifdef LIGHT_POINT
  if (L.position.w == 0.0) return centre > 0.0 ? 1.0 : 0.0;
#endif
#ifdef LIGHT_DISK
  if (L.position.w == 2.0) {
    float spread = diskSpread(L, n);
    if (!(spread > 0.0)) return centre > 0.0 ? 1.0 : 0.0;  // the disk parallel to the plane
    float t = clamp(centre / spread, -1.0, 1.0);
    return (acos(-t) + t * sqrt(max(1.0 - t * t, 0.0))) / kPi;
  }
#endif
#ifdef LIGHT_RECT
  vec3 c0 = outlineVertices[L.outline.x].xyz;
  float a = dot(n, outlineVertices[L.outline.x + 1].xyz - c0), b = dot(n, outlineVertices[L.outline.x + 3].xyz - c0);
  float lo = dot(n, c0 - p) + min(a, 0.0) + min(b, 0.0);
  float A = max(abs(a), abs(b)), B = min(abs(a), abs(b));
  float t = clamp(-lo, 0.0, A + B);
  float r0 = t, rA = max(t - A, 0.0), rB = max(t - B, 0.0), rAB = max(t - A - B, 0.0);
  float two = (r0 * r0 - rA * rA - rB * rB + rAB * rAB) / (2.0 * A * B);
  float one = A > 0.0 ? clamp((t - 0.5 * B) / A, 0.0, 1.0) : (lo < 0.0 ? 1.0 : 0.0);
  return 1.0 - clamp(B > 1e-3 * A ? two : one, 0.0, 1.0);
#else
  return centre > 0.0 ? 1.0 : 0.0;
#endif
}
#endif

void main() {
  ivec2 px = ivec2(gl_FragCoord.xy);
  vec4 pos = texelFetch(gPosition, px, 0);
  if (pos.w == 0.0) {
    outColor = vec4(0.0);
    outShadow = vec4(0.0);
    return;
  }
  vec3 p = pos.xyz;
  vec4 normals = texelFetch(gNormal, px, 0);
  vec3 n = shadingNormal(normals);
  vec3 ng = geometricNormal(normals);
  vec3 albedo = texelFetch(gAlbedo, px, 0).rgb;

  vec3 color = albedo * uAmbient;
  float shadowOut = 0.0;
  for (int l = 0; l < uLightCount; ++l) {
    LightGpu L = lights[l];
    if (int(L.shade.x) != uPass) continue;
    float s = shadowFactor(l, p, ng, L, px);
#ifdef ATT_HORIZON
    // A sampled factor is the visible fraction of the light's part above p's horizon (its
    // samples there: a ratio estimator, exact wherever nothing there is blocked), which the
    // irradiance already clips to. ATT, the fraction of the whole light visible, counts the part
    // below as blocked: the factor times the exact fraction of the area above.
    if (l == uShadowLight) shadowOut = L.radiance.w != 0.0 ? s * areaAboveHorizon(L, p, ng) : s;
#else
    if (l == uShadowLight) shadowOut = s;
#endif
    if (s <= 0.0) continue;
    color += albedo / kPi * L.radiance.rgb * irradianceFactor(L, p, n) * s;
  }
  float coverage = uPass == 0 ? 1.0 : 0.0;
  outColor = vec4(color, coverage);
  outShadow = vec4(shadowOut, coverage, 0.0, 0.0);
}
