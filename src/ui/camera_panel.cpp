// drawCameraPanel: position, target, field of view, walk speed, reset.
#include <imgui.h>

#include "ui/panels.h"

namespace penumbra::ui {

void drawCameraPanel(ViewerState& s, PanelChanges& c) {
  if (!ImGui::CollapsingHeader("Camera")) return;
  scene::Camera& cam = s.camera;
  c.camera |= ImGui::DragFloat3("position (m)", &cam.position.x, 0.01f);
  c.camera |= ImGui::DragFloat3("target (m)", &cam.target.x, 0.01f);
  float fovDeg = cam.fovY * 180.0f / 3.14159265f;
  if (ImGui::SliderFloat("field of view", &fovDeg, 5.0f, 150.0f, "%.1f deg")) {
    cam.fovY = fovDeg * 3.14159265f / 180.0f;
    c.camera = true;
  }
  ImGui::SliderFloat("walk speed", &s.settings.cameraSpeed, 0.01f, 100.0f, "x %.2f", ImGuiSliderFlags_Logarithmic);
  c.resetCamera |= ImGui::Button("Reset camera (R)");
  ImGui::TextDisabled("left drag: orbit; right drag + WASD/QE: walk");
}

}  // namespace penumbra::ui
