// updateCamera: orbit, look, dolly, walk.
#include "ui/camera_control.h"

#include <algorithm>
#include <cmath>

namespace penumbra::ui {

namespace {

const glm::vec3 kUp(0.0f, 1.0f, 0.0f);

// `v` turned by yaw about world up, then by pitch about its own horizontal right axis, with
// the resulting pitch clamped to +-kMaxPitch. Length is kept.
glm::vec3 turn(glm::vec3 v, float yaw, float pitch) {
  float len = glm::length(v);
  if (!(len > 0.0f)) return v;
  v = glm::vec3(glm::rotate(glm::mat4(1.0f), yaw, kUp) * glm::vec4(v, 0.0f));
  glm::vec3 horizontal(v.x, 0.0f, v.z);
  if (glm::length(horizontal) < 1e-6f * len) horizontal = glm::vec3(0.0f, 0.0f, 1.0f);  // straight up/down
  glm::vec3 right = glm::normalize(glm::cross(kUp, horizontal));
  float now = std::asin(std::clamp(v.y / len, -1.0f, 1.0f));
  float dp = std::clamp(now + pitch, -kMaxPitch, kMaxPitch) - now;
  return glm::vec3(glm::rotate(glm::mat4(1.0f), -dp, right) * glm::vec4(v, 0.0f));
}

}  // namespace

bool updateCamera(scene::Camera& cam, const CameraInput& in, float sceneSize) {
  const scene::Camera before = cam;
  if (in.orbitDx != 0.0f || in.orbitDy != 0.0f) {
    // Dragging down raises the camera over the target (as the original previewer did).
    glm::vec3 offset = turn(cam.position - cam.target, -in.orbitDx * kRadiansPerPixel, in.orbitDy * kRadiansPerPixel);
    cam.position = cam.target + offset;
    cam.up = kUp;
  }
  if (in.lookDx != 0.0f || in.lookDy != 0.0f) {
    // Dragging right looks right, dragging up looks up (as in walkthrough games).
    glm::vec3 dir = turn(cam.target - cam.position, -in.lookDx * kRadiansPerPixel, -in.lookDy * kRadiansPerPixel);
    cam.target = cam.position + dir;
    cam.up = kUp;
  }
  if (in.scroll != 0.0f) {
    float scale = std::pow(0.9f, in.scroll);
    cam.position = cam.target + (cam.position - cam.target) * scale;
  }
  if (in.walk != glm::vec3(0.0f)) {
    glm::vec3 fwd = cam.target - cam.position;
    fwd = glm::length(fwd) > 0.0f ? glm::normalize(fwd) : glm::vec3(0.0f, 0.0f, -1.0f);
    glm::vec3 side = glm::cross(fwd, kUp);
    glm::vec3 right = glm::length(side) > 1e-6f ? glm::normalize(side) : glm::vec3(1.0f, 0.0f, 0.0f);
    float speed = sceneSize * 0.3f * in.speed * (in.fast ? 4.0f : 1.0f) * in.dt;
    glm::vec3 move = speed * (in.walk.x * right + in.walk.y * kUp + in.walk.z * fwd);
    cam.position += move;
    cam.target += move;
  }
  return cam.position != before.position || cam.target != before.target || cam.up != before.up;
}

}  // namespace penumbra::ui
