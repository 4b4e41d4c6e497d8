// updateCamera.
#include "app/camera_control.h"

namespace penumbra::app {

void updateCamera(scene::Camera& cam, const CameraInput& in, float sceneSize) {
  glm::vec3 offset = cam.position - cam.target;
  float dist = std::max(glm::length(offset), 1e-6f);
  if (in.dx != 0.0f || in.dy != 0.0f) {
    // Orbit: yaw about world up, pitch about the camera's right, pitch clamped off the poles.
    const float radPerPixel = 0.005f;
    glm::vec3 up(0.0f, 1.0f, 0.0f);
    offset = glm::vec3(glm::rotate(glm::mat4(1.0f), -in.dx * radPerPixel, up) * glm::vec4(offset, 0.0f));
    glm::vec3 right = glm::normalize(glm::cross(up, offset));
    float pitch = std::asin(std::clamp(offset.y / dist, -1.0f, 1.0f));
    float dp = std::clamp(pitch + in.dy * radPerPixel, -1.5f, 1.5f) - pitch;
    offset = glm::vec3(glm::rotate(glm::mat4(1.0f), dp, right) * glm::vec4(offset, 0.0f));
    cam.position = cam.target + offset;
    cam.up = up;
  }
  if (in.scroll != 0.0f) {
    float scale = std::pow(0.9f, in.scroll);
    cam.position = cam.target + offset * scale;
  }
  if (in.walk != glm::vec3(0.0f)) {
    glm::vec3 fwd = glm::normalize(cam.target - cam.position);
    glm::vec3 right = glm::normalize(glm::cross(fwd, glm::vec3(0, 1, 0)));
    float speed = sceneSize * 0.3f * (in.fast ? 4.0f : 1.0f) * in.dt;
    glm::vec3 move = speed * (in.walk.x * right + in.walk.y * glm::vec3(0, 1, 0) + in.walk.z * fwd);
    cam.position += move;
    cam.target += move;
  }
}

}  // namespace penumbra::app
