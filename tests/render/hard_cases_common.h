// Shared helpers of the hard-case tests: one entry point that renders any method (the GPU
// methods through the renderer, raytrace and cbrt traced on the CPU from the renderer's own
// G-buffer, as `penumbra render` does), image statistics, and diagnostics.
#pragma once
#include <functional>
#include <string>
#include <vector>

#include "core/image.h"
#include "raytrace/embree_scene.h"
#include "raytrace/receivers.h"
#include "render_fixture.h"
#include "scene/scene.h"
#include "shadow/settings.h"

namespace penumbra::test::hc {

// One light's attenuation ("Y", "A" coverage), the colour and the G-buffer they were computed on.
struct Frame {
  Image att;        // Y = ATT, A = coverage; row 0 at the top
  Image color;      // R, G, B, A (linear)
  Image positions;  // X, Y, Z, A
  Image normals;    // NX..NZ shading, GX..GZ geometric
};

// Default settings for `m` (the settings.h defaults) with the method set.
shadow::ShadowSettings settingsFor(shadow::Method m);
// The accuracy tests' settings: N = 256 kept (no plan reduction) and K x K light cells.
shadow::ShadowSettings accurateSettings(shadow::Method m, int lightCells);
// Renders `scene` from scene.camera with any method, through the renderer's own program (the
// CPU methods by render::runCpuPasses, as `penumbra render` does); att is light `light`'s.
Frame renderAny(const scene::Scene& scene, const shadow::ShadowSettings& s, int width, int height, int light = 0);

// The receivers the CPU methods trace for frame f of `scene` (drawn from scene.camera): its
// G-buffer's positions and geometric normals, re-intersected with `embree` (as
// app/cpu_shadow.cpp does).
raytrace::Receivers cpuReceivers(const scene::Scene& scene, const Frame& f, const raytrace::EmbreeScene& embree);

// The methods the issue lists, GPU and CPU.
const std::vector<shadow::Method>& allMethods();
const char* name(shadow::Method m);

// Camera at `centre` + (0, height, 0) looking straight down at `centre` (up = -z), framing a
// vertical half-width `halfWidth` at the centre's depth.
scene::Camera cameraAbove(const glm::vec3& centre, float height, float halfWidth);

// Checks every Y of `att` is finite and in [0, 1] and every covered A is 1, uncovered 0.
// Returns the number of bad values (0 when valid) and describes the first in *why.
int countInvalid(const Image& att, std::string* why = nullptr);

// Mean |a.Y - b.Y| over pixels selected by `use` (and covered in both).
struct Diff {
  double mean = 0.0;
  double max = 0.0;
  int pixels = 0;
  int over = 0;  // pixels with |a - b| > threshold (see diffImages)
};
Diff diffImages(const Image& a, const Image& b, const std::function<bool(int x, int y)>& use = {},
                float threshold = 0.5f);

// a, b and |a - b| written as diagnostics `<name>_a`, `<name>_b`, `<name>_diff`; returns the
// paths joined for a failure message (and prints them).
std::string diagnose(const std::string& name, const Image& a, const Image& b);
std::string diagnose(const std::string& name, const Image& a);

// A 2-channel image (Y, A) with Y = f(x, y) where covered (A from `positions`).
Image imageOf(const Image& positions, const std::function<float(int x, int y)>& f);

// Prints "[hard_cases] <line>" on stdout (flushed) and records it as a gtest property.
void report(const std::string& key, const std::string& line);

// The world position of pixel (x, y).
inline glm::vec3 positionAt(const Image& pos, int x, int y) {
  return {pos.at(x, y, 0), pos.at(x, y, 1), pos.at(x, y, 2)};
}
inline bool covered(const Image& pos, int x, int y) { return pos.at(x, y, 3) > 0.0f; }

// True when the 3 x 3 neighbourhood of (x, y) is covered and every neighbour lies on the
// horizontal plane y = planeY (within tol): pixels of that plane away from its silhouettes.
bool onPlaneInterior(const Image& pos, int x, int y, float planeY, float tol);
// True when the 3 x 3 neighbourhood of (x, y) is covered and within `tol` of the pixel's
// height (a horizontal surface, away from silhouettes).
bool awayFromSilhouette(const Image& pos, int x, int y, float tol);

}  // namespace penumbra::test::hc
