// drawScenePanel: open by path, reload, restore the scene's camera and light.
#include <imgui.h>
#include <imgui_stdlib.h>

#include "ui/panels.h"

namespace penumbra::ui {

void drawScenePanel(ViewerState& s, const FrameInfo& info, PanelChanges& c, WidgetRects& rects) {
  if (!ImGui::CollapsingHeader("Scene", ImGuiTreeNodeFlags_DefaultOpen)) return;
  ImGui::TextWrapped("%s  (%zu triangles)", info.scenePath.c_str(), info.triangles);
  if (info.sceneOrigin != glm::dvec3(0.0))
    ImGui::TextWrapped("far from the world origin: positions shown are local, world = local + (%.3f, %.3f, %.3f) m",
                       info.sceneOrigin.x, info.sceneOrigin.y, info.sceneOrigin.z);
  ImGui::SetNextItemWidth(-60.0f);
  if (ImGui::InputText("##path", &s.openPath, ImGuiInputTextFlags_EnterReturnsTrue)) c.open = true;
  recordItemRect(rects, "scene path");
  ImGui::SameLine();
  if (ImGui::Button("Open")) c.open = true;
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("a .json scene, or a .gltf / .glb model; or drop one on the window");
  c.reload |= ImGui::Button("Reload (F5)");
  ImGui::SameLine();
  c.restoreScene |= ImGui::Button("Restore camera and light (T)");
  if (!info.loadError.empty()) {
    ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1.0f, 0.4f, 0.4f, 1.0f));
    ImGui::TextWrapped("%s", info.loadError.c_str());
    ImGui::PopStyleColor();
  }
}

}  // namespace penumbra::ui
