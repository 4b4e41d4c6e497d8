// Camera control for the previewer: orbit around a target, dolly, and walk (WASD).
#pragma once
#include "scene/scene.h"

namespace penumbra::app {

struct CameraInput {
  float dx = 0.0f, dy = 0.0f;  // mouse motion while dragging, pixels
  float scroll = 0.0f;         // wheel steps
  glm::vec3 walk{0.0f};        // x: right, y: up, z: forward, each -1..1
  bool fast = false;
  float dt = 0.0f;             // seconds since the last frame
};

// Applies one frame of input. Orbit keeps the distance to the target; walking moves both.
// Speeds scale with `sceneSize` (metres) so any scene scale feels the same.
void updateCamera(scene::Camera& camera, const CameraInput& in, float sceneSize);

}  // namespace penumbra::app
