// Scenes, receivers and image comparisons shared by the raytrace tests and the bench.
#pragma once
#include <ostream>
#include <string>

#include "core/image.h"
#include "raytrace/receivers.h"
#include "raytrace/visibility.h"
#include "scene/scene.h"

namespace penumbra::raytrace::testing {

// A rect light of the given size (metres) at pos, emitting along dir.
scene::Light rectLight(const glm::vec3& pos, const glm::vec2& size, const glm::vec3& dir = {0, -1, 0},
                       const glm::vec3& up = {0, 0, -1});
// w x h receivers on the plane y = height over x in [x0, x1], z in [z0, z1] (row 0 at z0),
// at pixel centres, normal +y.
Receivers gridReceivers(float x0, float x1, float z0, float z1, float height, int w, int h);

struct TestScene {
  std::string name;
  scene::Scene scene;
  scene::Light light;
  Receivers receivers;
};

// 1 x 1 m square occluder at y = 1 under a 1 x 1 m light at y = 3, over a plane at y = 0;
// receivers: a res x res grid over x, z in [-2, 2] on the plane.
TestScene squareOccluderScene(int res);
// The same quad's corners (for exactAttenuationParallel).
std::vector<glm::vec3> squareOccluderQuad();
// A 1 cm x 1 cm x 3 m wire (a box) at y = 1 along z; grid over [-0.8, 0.8]^2.
TestScene wireScene(int res);
// A tilted 0.3 x 0.15 m leaf (two triangles) and a small triangle at y ~ 1.3; grid [-0.8, 0.8]^2.
TestScene leafScene(int res);
// A 1 m box resting on the plane, the light offset to one side; receivers from a camera (the
// box's faces and the plane, including the contact line).
TestScene boxOnPlaneScene(int res);
// A 2 x 2 m light at y = 2.5 over boxes of several heights (a floating one too): penumbrae
// up to a metre wide; receivers from a camera.
TestScene widePenumbraScene(int res);
// widePenumbraScene under a disk light of radius 1 m (concentric cell mapping).
TestScene diskLightScene(int res);

// The scenes above by name, as test parameters (the tracer tests run over all of them).
struct SceneCase {
  const char* name;
  TestScene (*make)(int res);
};
inline void PrintTo(const SceneCase& c, std::ostream* os) { *os << c.name; }
inline const SceneCase kSceneCases[] = {
    {"square", squareOccluderScene},       {"wire", wireScene},
    {"leaf", leafScene},                   {"box_on_plane", boxOnPlaneScene},
    {"wide_penumbra", widePenumbraScene}, {"disk_light", diskLightScene}};

// Scene-file text (format v1): a 1 m cube resting on a square ground of side `ground` (metres),
// lit by a 0.6 m rect light 3 m up and to one side, the camera framing the cube and its
// penumbra; everything translated by `offset` (world coordinates, written into the file as a
// user would). With `scale`, everything but the ground is that much smaller or bigger (the
// cube is `scale` metres). The hard cases of small detail in a big world and of scenes far
// from the origin.
std::string cubeOnGroundJson(double ground, const glm::dvec3& offset, double scale = 1.0);

// gtest checks: every output finite, ATT and ratio in [0, 1], rays in [0, maxRays]; A is 1
// exactly where covered and 0 (with Y = 0) elsewhere.
void expectValid(const VisibilityResult& r, const Receivers& recv, int maxRays);

// Per-pixel |a - b| of channel "Y" over pixels with A > 0 in both.
struct ImageError {
  double mean = 0.0;
  double p99 = 0.0;
  double max = 0.0;
  double meanSigned = 0.0;  // mean of a - b
  int pixels = 0;
};
ImageError compareY(const Image& a, const Image& b);
// Writes a, b and a - b as one EXR (channels a, b, diff) under the test temp dir and returns
// the path; also lists the worst pixels in the returned string after the path.
std::string writeDiagnostic(const std::string& name, const Image& a, const Image& b);

}  // namespace penumbra::raytrace::testing
