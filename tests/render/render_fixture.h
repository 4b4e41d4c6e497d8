// Shared set-up for the EGL render tests: one headless context per process, test scenes
// built from shapes, and a helper that renders one method and reads the results back.
#pragma once
#include <string>

#include "core/image.h"
#include "render/renderer.h"
#include "scene/scene.h"
#include "shadow/settings.h"

namespace penumbra::test {

// Makes the process's headless GL context current (created on first use; fails the test
// binary if EGL gives no 4.5 context).
void ensureContext();

// A `size` x `size` ground plane at y = 0 (metres, times `scale`).
scene::Mesh groundPlane(float size, float scale = 1.0f);
// A square occluder of side `side`, thickness `thickness`, centred at height `height`.
scene::Mesh squareOccluder(float side, float height, float thickness = 0.02f, float scale = 1.0f);
// A rect light of the given side at `height`, facing down (y = -1), up = -z.
scene::Light downRectLight(float side, float height, float scale = 1.0f);
// An unoccluded 4 m plane (times `scale`) under a 0.8 m rect light 3 m away at elevation
// `elevationDeg`, aimed at the origin; camera straight above. The no-acne scene.
// A small box hidden under the plane y = 0 (0.1 to 0.3 x s below it): it makes the plane a
// caster (shadow/shadow_region.h), so a test of an unoccluded plane runs the method's shadow
// pass instead of the plan's "nothing to shadow" shortcut.
void addCasterBelow(scene::Scene& scene, float s = 1.0f);
scene::Scene planeUnderTiltedLight(float elevationDeg, float scale);
// Camera straight above the origin looking down, framing a square of half-width `halfWidth`.
scene::Camera topDownCamera(float height, float halfWidth, float scale = 1.0f);

struct RenderResult {
  Image shadow;     // Y = light 0's shadow factor, A = coverage
  Image positions;  // X, Y, Z world, A coverage
  Image color;
};
RenderResult renderMethod(const scene::Scene& scene, const shadow::ShadowSettings& s, int width, int height);

// Writes `image` under the test temp dir and returns the path (diagnostics on failure).
std::string writeDiagnostic(const std::string& name, const Image& image);

}  // namespace penumbra::test
