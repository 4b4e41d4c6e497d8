// The LAM display lookup (paper section 1, display): project p into the light-centre view,
// pick in each of the 4 nearest texels the layer whose depth is within tolerance of p's,
// and filter their attenuations bilinearly over the texels that matched (so no blockiness at
// the LAM's resolution and no leaks across layers).
// A point that matches no layer within tolerance is either seen edge-on from the light's
// centre (a face parallel to the light's direction, which the centre view rasterizes to a
// sliver or not at all) or one of the middle surfaces of a texel deeper than the LAM's
// layers. Such points are tested directly against a stratified subset of the sample views
// (up to 16) that the LAM keeps resident for this: the accumulation estimator with fewer
// samples, only where the LAM cannot answer.
// A room's light has up to MAX_LIGHT_FACES faces (shadow/light_view.h), each with its own
// LAM (slices face * uLamSlices .. + layers) and resident views; a point is looked up in the
// first face whose centre view holds it. A point in no face (beyond a single face's widest
// angle) is outside the region, so unshadowed (lamHorizon).
// Every factor here is the visible fraction of the light's part above the point's horizon
// (the shade pass's, shaders/shade.frag), or with irradiance weighting the irradiance ratio.
// The lookup runs as its own passes (lam_shadow.comp, then lam_fallback.comp for the pixels
// no layer answered): llvmpipe runs every branch of a shader under a mask, taken or not, so
// the resident views' loop inside the lookup cost every pixel.
// LAM_FACES, where defined, is the face count as a constant (a single face's index folds).

// RG32UI, uLamSlices slices per face, nearest first, packed by lam_finalize.comp: depth from
// the face's centre view in metres (negative on a texel's last entry, 0 for none),
// attenuation and the normal in that view's space. Each entry is a surfel: the surface point
// on its texel's centre ray and its plane, so a pixel matches an entry by its distance to the
// entry's plane, which is exact for planes at any slope (a floor under grazing light).
layout(binding = BIND_TEX_LAM) uniform usampler2DArray uLam;
#ifdef LAM_FACES
const int uLamFaces = LAM_FACES;
#else
uniform int uLamFaces;
#endif
uniform int uLamSlices;    // slices per face (the LAM's layer capacity)
uniform mat4 uLamViewProj[MAX_LIGHT_FACES];
uniform mat4 uLamView[MAX_LIGHT_FACES];
uniform vec4 uLamParams[MAX_LIGHT_FACES];  // near, far, texelAngle, resolution
uniform vec4 uLamProj[MAX_LIGHT_FACES];    // P00, P11, P20, P21 of each centre view's projection
uniform int uLamLayers[MAX_LIGHT_FACES];   // layers in use per face
uniform vec4 uLamEye;      // light centre
uniform mat3 uLamLightAxes;     // the light's right, up and emitting direction (unit columns)
uniform vec3 uLamHorizonExtent; // metres: how far the light reaches from uLamEye along each axis (so every resident eye)
uniform float uLamEpsRel;  // layer epsilon as a fraction of the centre-view depth
layout(binding = BIND_TEX_LAM_FALLBACK) uniform sampler2DArray uLamFallback;  // the resident sample views
// A uniform block, not a storage buffer: llvmpipe reads a uniform block at a uniform index
// once per 8 pixels, a storage buffer per pixel, and it runs the loops below in every pixel
// under a mask, taken or not (with a storage buffer a boxes LAM frame took 1.4x as long).
layout(std140, binding = BIND_UBO_LAM_RESIDENT) uniform LamResident { LightViewGpu lamFallback[MAX_LAM_RESIDENT]; };
uniform int uLamFallbackFirst[MAX_LIGHT_FACES];  // per face: first resident view, count
uniform int uLamFallbackCount[MAX_LIGHT_FACES];
uniform int uLamWeighted;  // 1: irradiance-weighted votes
// The display pass's list of the pixels no layer holds (lam_shadow.comp appends,
// lam_fallback.comp reads). Reset before each light's pass to groups (0, 1, 1) and count 0,
// `counted` once per frame; Renderer's kLamCountedOffset and kLamPixelsOffset are its offsets.
layout(std430, binding = BIND_SSBO_LAM_FALLBACK) buffer LamFallbackList {
  uint groups[3];  // glDispatchComputeIndirect's: ceil(count / LAM_FALLBACK_GROUP) groups
  uint count;      // pixels in the list
  uint counted;    // the frame's listed pixels, all LAM lights (Renderer::lamFallbackPixels)
  uint pixels[];   // x | y << 16
};
uniform vec3 uLamLightDir;

// The accumulation estimator over face f's resident views.
float lamDirect(vec3 p, vec3 n, int f) {
  int first = uLamFallbackFirst[f], count = uLamFallbackCount[f];
  float sum = 0.0, wsum = 0.0;
  for (int j = first; j < first + count; ++j) {
    LightViewGpu v = lamFallback[j];
    float w = uLamWeighted != 0 ? sampleWeight(v.eye.xyz, p, n, uLamLightDir) : viewAbove(v, p, n);
    sum += w * viewLit(v, uLamFallback, j, p, n, uLamEpsRel);
    wsum += w;
  }
  return wsum > 0.0 ? clamp(sum / wsum, 0.0, 1.0) : 0.0;
}

// Outside every face (unshadowed): 1 where any of the light is above p's horizon, the visible
// fraction of that part; 0 where all of it is below, as the CPU tracers' factor is with no
// cell above. All of it is below where the light's centre lies farther below p's tangent plane
// than any point of the light reaches towards it (over the light's axes, each axis's extent
// times |n . axis|: 0 along the emitting direction of a flat light).
float lamHorizon(vec3 p, vec3 n) {
  float s = dot(n, uLamEye.xyz - p);
  float reach = dot(abs(n * uLamLightAxes), uLamHorizonExtent);
  return s + reach > 0.0 ? 1.0 : 0.0;
}

// One packed LAM entry (lam_finalize.comp), decoded.
struct LamEntry {
  float depth;  // metres along the centre view's axis; 0: no entry
  float att;    // the visible fraction of the light's part above the entry's horizon (lam_vote.comp)
  vec3 normal;  // centre view space
  bool last;    // the texel's last entry
};

LamEntry lamEntryAt(int slice, ivec2 q) {
  uvec2 e = texelFetch(uLam, ivec3(q, slice), 0).xy;
  float depth = uintBitsToFloat(e.x);
  return LamEntry(abs(depth), float(e.y >> 16) / 65535.0,
                  octDecode(vec2((e.y >> 8) & 255u, e.y & 255u) / 255.0 * 2.0 - 1.0), depth < 0.0);
}

// Face f's centre view.
LightViewGpu lamCentre(int f) { return LightViewGpu(uLamViewProj[f], uLamView[f], uLamParams[f], uLamEye); }

// Face f's centre view and layer parameters, read once per pixel: llvmpipe reads a uniform
// array at an index that varies between pixels as a gather, every time it is read.
struct LamFace {
  LightViewGpu centre;
  vec4 proj;   // P00, P11, P20, P21 of the centre view's projection
  int layers;  // layers in use
  int slice0;  // the face's first slice of uLam
};
LamFace lamFaceAt(int f) {
#if defined(LAM_FACES) && LAM_FACES == 1
  f = 0;  // the one face (every caller's f is < uLamFaces): constant indices fold
#endif
  return LamFace(lamCentre(f), uLamProj[f], uLamLayers[f], f * uLamSlices);
}

// Number of entries texel q of face F holds.
int lamLayerCount(LamFace F, ivec2 q) {
  for (int k = 0; k < F.layers; ++k) {
    LamEntry e = lamEntryAt(F.slice0 + k, q);
    if (e.depth == 0.0) return k;
    if (e.last) return k + 1;
  }
  return F.layers;
}

// The layer of texel q of face F whose surfel plane passes nearest a point at view-space pv
// with normal nv, within tol (metres), facing the same way; -1 if none. Sets att to its value.
int lamMatch(LamFace F, ivec2 q, vec3 pv, vec3 nv, float tol, out float att) {
  int res = int(F.centre.params.w);
  // The texel's centre ray in view space, scaled to unit depth.
  vec2 qn = (vec2(q) + 0.5) / float(res) * 2.0 - 1.0;
  vec3 ray = vec3((qn.x + F.proj.z) / F.proj.x, (qn.y + F.proj.w) / F.proj.y, -1.0);
  int match = -1;
  float bestErr = tol;
  att = 0.0;
  for (int k = 0; k < F.layers; ++k) {
    LamEntry e = lamEntryAt(F.slice0 + k, q);
    if (e.depth == 0.0) break;
    float err = abs(dot(e.normal, pv - ray * e.depth));
    if (dot(e.normal, nv) >= 0.2 && err < bestErr) {  // not a surface facing another way
      bestErr = err;
      match = k;
      att = e.att;
    }
    if (e.last) break;
  }
  return match;
}

// A pixel's surface lies within epsilon of its own surfels' planes (curvature adds
// ~footprint^2 / radius, far below half a footprint).
float lamTolerance(LightViewGpu v, float d) { return d * uLamEpsRel + 0.5 * texelFootprint(v, d); }

// The first face whose centre view holds p; uLamFaces if none.
int lamFace(vec3 p) {
#if defined(LAM_FACES) && LAM_FACES == 1
  return inWindow(lamCentre(0), p) ? 0 : 1;  // the one face: no loop for llvmpipe to run masked
#else
  int f = 0;
  while (f < uLamFaces && !inWindow(lamCentre(f), p)) ++f;
  return f;
#endif
}

// The LAM's own answer at p in face f = lamFace(p) < uLamFaces (n: the seen side's normal):
// true, with att set, where a layer matched; false where only the resident views can answer
// (lamFallbackShadow).
bool lamLookup(int f, vec3 p, vec3 n, out float att) {
  att = 0.0;
  LamFace F = lamFaceAt(f);
  LightViewGpu v = F.centre;
  vec4 c = v.viewProj * vec4(p, 1.0);
  vec2 ndc = c.xy / c.w;
  vec3 pv = (v.view * vec4(p, 1.0)).xyz;
  vec3 nv = mat3(v.view) * n;
  float tol = lamTolerance(v, c.w);

  int res = int(v.params.w);
  vec2 st = (0.5 * ndc + 0.5) * float(res) - 0.5;
  ivec2 i0 = ivec2(floor(st));
  vec2 fr = st - floor(st);
  float sum = 0.0, wsum = 0.0;
  for (int j = 0; j < 4; ++j) {
    ivec2 o = ivec2(j & 1, j >> 1);
    ivec2 q = clamp(i0 + o, ivec2(0), ivec2(res - 1));
    float w = (o.x == 1 ? fr.x : 1.0 - fr.x) * (o.y == 1 ? fr.y : 1.0 - fr.y);
    float a;
    if (lamMatch(F, q, pv, nv, tol, a) >= 0) {
      sum += w * a;
      wsum += w;
    }
  }
  if (wsum == 0.0) return false;  // no layer within tolerance: the resident views
  att = clamp(sum / wsum, 0.0, 1.0);  // clamp: float rounding of the weights
  return true;
}

// Where lamLookup had no answer (p in a face): the accumulation estimator over the resident
// views of the face that holds p.
float lamFallbackShadow(vec3 p, vec3 n) { return lamDirect(p, n, lamFace(p)); }
