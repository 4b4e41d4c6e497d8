// Camera control for the previewer: orbit around a target (left drag), mouse-look walkthrough
// (right drag + WASD/QE, Shift faster) and dolly (scroll).
#pragma once
#include "scene/scene.h"

namespace penumbra::ui {

struct CameraInput {
  float orbitDx = 0.0f, orbitDy = 0.0f;  // mouse motion while orbiting, pixels
  float lookDx = 0.0f, lookDy = 0.0f;    // mouse motion while looking around, pixels
  float scroll = 0.0f;                   // wheel steps, positive: towards the target
  glm::vec3 walk{0.0f};                  // x: right, y: up, z: forward, each -1..1
  bool fast = false;                     // Shift: walk 4x faster
  float speed = 1.0f;                    // walk speed multiplier (setting camera-speed)
  float dt = 0.0f;                       // seconds since the last frame
};

// Radians per pixel of mouse motion for orbit and look.
inline constexpr float kRadiansPerPixel = 0.005f;
// Orbit and look keep the pitch within +-kMaxPitch of the horizon (radians), off the poles
// where lookAt's up vector degenerates.
inline constexpr float kMaxPitch = 1.5f;

// Applies one frame of input; true when the camera moved. Orbit turns the position about the
// target at a fixed distance; look turns the target about the position at a fixed distance;
// walking moves both. Walk speed is 0.3 * sceneSize (metres) per second times the modifiers,
// so any scene scale feels the same.
bool updateCamera(scene::Camera& camera, const CameraInput& in, float sceneSize);

}  // namespace penumbra::ui
