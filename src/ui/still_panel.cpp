// drawStillPanel: the offline still (cbrt or raytrace) of the current view: start, progress,
// cancel, show, swipe-compare, save, and its error against the interactive image.
#include <imgui.h>

#include <cstdio>

#include "ui/panels.h"

namespace penumbra::ui {

void drawStillPanel(ViewerState& s, const FrameInfo& info, PanelChanges& c, WidgetRects& rects) {
  if (!ImGui::CollapsingHeader("Still (offline)", ImGuiTreeNodeFlags_DefaultOpen)) return;
  shadow::ShadowSettings& sh = s.settings.shadow;
  const StillInfo& st = info.still;
  ImGui::BeginDisabled(st.running);
  int m = s.settings.stillMethod == shadow::Method::kRaytrace ? 1 : 0;
  const char* methods[] = {"cbrt (coherence-based)", "raytrace (Embree reference)"};
  if (ImGui::Combo("tracer", &m, methods, 2)) s.settings.stillMethod = m ? shadow::Method::kRaytrace : shadow::Method::kCbrt;
  ImGui::SliderInt("light cells K", &sh.lightCells, 1, 64, "%d x K");
  if (m == 0) {
    ImGui::SliderInt("depth images", &sh.depthImages, 1, 16);
    ImGui::SliderInt("depth image size", &sh.depthImageSize, 64, 4096, "%d", ImGuiSliderFlags_Logarithmic);
    ImGui::Checkbox("coherence", &sh.coherence);
    ImGui::SameLine();
    ImGui::Checkbox("trace with Embree", &sh.embreeTracer);
  }
  ImGui::EndDisabled();
  if (!st.running) {
    c.startStill |= ImGui::Button("Render still (Space)");
  } else {
    c.cancelStill |= ImGui::Button("Cancel");
    ImGui::SameLine();
    char text[32];
    std::snprintf(text, sizeof text, "%.0f %%", 100.0f * st.progress);
    ImGui::ProgressBar(st.progress, ImVec2(-1, 0), text);
  }
  if (!st.available) return;
  ImGui::TextWrapped("%s %d x %d: %.0f ms trace, %.0f ms setup, %.1f rays/px", st.method.c_str(), st.width, st.height,
              st.traceMs, st.precomputeMs, st.raysPerPixel);
  ImGui::Checkbox("show still (C)", &s.showStill);
  ImGui::SameLine();
  ImGui::Checkbox("swipe", &s.compare);
  recordItemRect(rects, "swipe");
  if (s.compare) ImGui::SliderFloat("##swipe", &s.swipe, 0.0f, 1.0f, "interactive | still at %.2f");
  if (!st.atThisView) {
    ImGui::TextColored(ImVec4(1, 0.8f, 0.3f, 1), "the view changed since the still");
    c.goToStill |= ImGui::Button("Go to the still's camera");
  } else if (st.errorValid) {
    ImGui::TextWrapped("|ATT - still|: mean %.4f, p99 %.4f, max %.3f", st.errorMean, st.errorP99, st.errorMax);
  } else {
    ImGui::TextDisabled("error: waiting for the LAM to finish");
  }
  c.saveStill |= ImGui::Button("Save still (F9): EXR + PNG");
}

}  // namespace penumbra::ui
