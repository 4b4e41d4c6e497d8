// drawPanels: the two panel windows and the sections in them.
#include "ui/panels.h"

#include <imgui.h>

namespace penumbra::ui {

void recordItemRect(WidgetRects& rects, const char* label) {
  ImVec2 a = ImGui::GetItemRectMin(), b = ImGui::GetItemRectMax();
  rects[label] = {a.x, a.y, b.x - a.x, b.y - a.y};
}

PanelChanges drawPanels(ViewerState& s, const FrameInfo& info, WidgetRects& rects) {
  PanelChanges c;
  const ImGuiIO& io = ImGui::GetIO();
  constexpr float kMargin = 10.0f, kLeftWidth = 340.0f, kRightWidth = 360.0f;
  // Left: everything that changes the interactive image.
  ImGui::SetNextWindowPos(ImVec2(kMargin, kMargin), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSize(ImVec2(kLeftWidth, io.DisplaySize.y - 2 * kMargin), ImGuiCond_FirstUseEver);
  if (ImGui::Begin("penumbra")) {
    drawScenePanel(s, info, c, rects);
    drawShadowPanel(s, info, c, rects);
    drawLightPanel(s, c, rects);
    drawViewPanel(s, info, c);
    drawCameraPanel(s, c);
    drawPerformancePanel(info);
  }
  ImGui::End();
  // Right: the offline still and the accuracy-vs-time bench.
  ImGui::SetNextWindowPos(ImVec2(io.DisplaySize.x - kRightWidth - kMargin, kMargin), ImGuiCond_FirstUseEver);
  // Fixed width, height following its content (the bench table appears later) up to the window's.
  ImGui::SetNextWindowSizeConstraints(ImVec2(kRightWidth, 0.0f), ImVec2(kRightWidth, io.DisplaySize.y - 2 * kMargin));
  // On a narrow window it would cover the view: it starts collapsed there.
  ImGui::SetNextWindowCollapsed(io.DisplaySize.x < kLeftWidth + kRightWidth + 400.0f, ImGuiCond_FirstUseEver);
  if (ImGui::Begin("Still and accuracy", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
    drawStillPanel(s, info, c, rects);
    drawBenchPanel(info, c);
    if (!s.message.empty()) {
      ImGui::Separator();
      if (s.messageIsError) ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1.0f, 0.4f, 0.4f, 1.0f));
      ImGui::TextWrapped("%s", s.message.c_str());
      if (s.messageIsError) ImGui::PopStyleColor();
    }
  }
  ImGui::End();
  return c;
}

}  // namespace penumbra::ui
