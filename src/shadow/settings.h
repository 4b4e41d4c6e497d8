// Shadow methods and their parameters: the same names on the command line and in the UI.
#pragma once
#include <cstdint>
#include <map>
#include <optional>
#include <string>

#include "scene/light.h"

namespace penumbra::shadow {

enum class Method { kNone, kHard, kPcss, kLam, kAccum, kRaytrace, kCbrt };

// "none", "hard", ... ; parseMethod returns nullopt for an unknown name.
const char* methodName(Method m);
std::optional<Method> parseMethod(const std::string& name);
// GPU methods run in the renderer per frame; CPU methods (raytrace, cbrt) trace offline.
inline bool isCpuMethod(Method m) { return m == Method::kRaytrace || m == Method::kCbrt; }

enum class LamWeighting { kUniform, kIrradiance };

struct ShadowSettings {
  Method method = Method::kLam;
  int lightSamples = 64;   // N, 1..1024 (lam, accum); N = 1 is the light's centre
  int lamSize = 512;       // resolution of light views: LAM, shadow maps, accum (texels)
  float bias = -1.0f;      // epsilon in metres at the reference depth; < 0: derived (bias.h)
  int maxLayers = 4;       // LAM layers per texel, 1..16
  LamWeighting weighting = LamWeighting::kUniform;
  int lightCells = 16;     // K: K x K light cells (raytrace, cbrt)
  int depthImages = 4;     // cbrt
  int depthImageSize = 1024;
  bool coherence = true;   // cbrt
  // cbrt: trace through Embree (the default: faster and more accurate than the depth images on
  // a CPU with Embree) or, false, through the depth images (the paper's tracer).
  bool embreeTracer = true;
  uint32_t seed = 1;
  // One view per light point even where the shadow region needs a hemicube's faces (a room):
  // the single frustum, clamped at kMaxViewTan (shadow/light_view.h), for comparison.
  bool singleView = false;
  // All LAMs together stay within this GPU memory (MiB): the plan lowers the resolution of
  // the least important lights first (shadow/plan.h).
  int lamBudgetMiB = 512;
  // Per light index, a mode that overrides the scene file's (scene::ShadowMode).
  std::map<int, scene::ShadowMode> lightModes;
};

}  // namespace penumbra::shadow
