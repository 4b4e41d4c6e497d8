// drawLightPanel: light 0's type, size, position, direction, emission and shadows.
#include <imgui.h>

#include "ui/light_edit.h"
#include "ui/panels.h"

namespace penumbra::ui {

void drawLightPanel(ViewerState& s, PanelChanges& c, WidgetRects& rects) {
  if (!ImGui::CollapsingHeader("Light", ImGuiTreeNodeFlags_DefaultOpen)) return;
  scene::Light& l = s.light;
  int type = static_cast<int>(l.type);
  const char* types[] = {"point", "rect", "disk"};
  if (ImGui::Combo("type", &type, types, 3)) {
    l.type = static_cast<scene::LightType>(type);
    setDirection(l, l.direction);  // a rect or disk needs an up orthogonal to its direction
    c.light = true;
  }
  if (l.type == scene::LightType::kRect) {
    c.light |= ImGui::SliderFloat2("size (m)", &l.size.x, 0.001f, 20.0f, "%.3f", ImGuiSliderFlags_Logarithmic);
    recordItemRect(rects, "light size");
  }
  if (l.type == scene::LightType::kDisk) {
    c.light |= ImGui::SliderFloat("radius (m)", &l.radius, 0.001f, 10.0f, "%.3f", ImGuiSliderFlags_Logarithmic);
    recordItemRect(rects, "light size");
  }
  c.light |= ImGui::DragFloat3("position (m)", &l.position.x, 0.01f, -1e4f, 1e4f, "%.3f");
  recordItemRect(rects, "light position");
  glm::vec2 ae = directionAngles(l);
  bool turned = ImGui::SliderFloat("azimuth", &ae.x, -180.0f, 180.0f, "%.1f deg");
  turned |= ImGui::SliderFloat("elevation", &ae.y, -90.0f, 90.0f, "%.1f deg");
  if (turned) {
    setDirectionAngles(l, ae);
    c.light = true;
  }
  ImGui::TextDisabled("direction %.3f %.3f %.3f   (L + drag in the view)", l.direction.x, l.direction.y, l.direction.z);
  c.light |= ImGui::SliderFloat("intensity", &l.intensity, 0.01f, 1e4f, "%.2f", ImGuiSliderFlags_Logarithmic);
  c.light |= ImGui::ColorEdit3("colour", &l.color.x);
  c.light |= ImGui::Checkbox("shadows", &l.shadows);
}

}  // namespace penumbra::ui
