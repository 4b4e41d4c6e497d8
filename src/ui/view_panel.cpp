// drawViewPanel: what the 3-D view shows (colour, ATT, LAM layers, error) and how it is drawn.
#include <imgui.h>

#include <algorithm>

#include "ui/panels.h"

namespace penumbra::ui {

void drawViewPanel(ViewerState& s, const FrameInfo& info, PanelChanges& c) {
  (void)c;
  if (!ImGui::CollapsingHeader("View", ImGuiTreeNodeFlags_DefaultOpen)) return;
  ViewerSettings& v = s.settings;
  int mode = static_cast<int>(v.view);
  const char* modes[] = {"colour", "attenuation (ATT)", "LAM layer index", "LAM layer count",
                         "LAM layer depth", "LAM layer, light's view", "error vs still"};
  ImGui::Combo("show (V)", &mode, modes, 7);
  v.view = static_cast<ViewMode>(mode);
  const bool layerView = v.view == ViewMode::kLayerIndex || v.view == ViewMode::kLayerCount ||
                         v.view == ViewMode::kLayerDepth || v.view == ViewMode::kLamImage;
  if (layerView) {
    if (!info.hasLam) {
      ImGui::TextColored(ImVec4(1, 0.8f, 0.3f, 1), "no LAM: pick method lam");
    } else {
      const int top = std::max(info.layersUsed, 1) - 1;
      v.layer = std::min(v.layer, 15);
      ImGui::SliderInt("layer (PgUp/PgDn)", &v.layer, 0, std::max(top, 0));
      ImGui::TextDisabled("layers in use %d (max per texel %d, mean %.2f)", info.layersUsed, info.layersMax,
                          info.layersMean);
    }
  }
  if (v.view == ViewMode::kError) {
    ImGui::SliderFloat("error gain", &v.errorScale, 1.0f, 100.0f, "x %.1f", ImGuiSliderFlags_Logarithmic);
    if (!info.still.available)
      ImGui::TextColored(ImVec4(1, 0.8f, 0.3f, 1), "render a still first (Space)");
    else if (!info.still.atThisView)
      ImGui::TextColored(ImVec4(1, 0.8f, 0.3f, 1), "the still is of another view: go to its camera");
    else
      ImGui::TextDisabled("black 0, red %.3f, yellow %.3f, white >= %.3f", 1.0 / v.errorScale, 2.0 / v.errorScale,
                          3.0 / v.errorScale);
  }
  ImGui::SliderFloat("exposure", &v.exposure, 0.05f, 20.0f, "%.2f", ImGuiSliderFlags_Logarithmic);
  ImGui::ColorEdit3("background", &v.background.x, ImGuiColorEditFlags_Float | ImGuiColorEditFlags_HDR);
  ImGui::SliderFloat("resolution", &v.renderScale, 0.125f, 1.0f, "%.3f x window");
  ImGui::Checkbox("adaptive while moving", &v.adaptiveResolution);
  if (v.adaptiveResolution) {
    ImGui::SameLine();
    ImGui::SetNextItemWidth(90.0f);
    ImGui::SliderFloat("##fps", &v.targetFps, 5.0f, 120.0f, "%.0f fps");
  }
  ImGui::TextDisabled("rendering %d x %d%s", info.renderWidth, info.renderHeight,
                      info.viewRendered ? "" : " (unchanged, not redrawn)");
}

}  // namespace penumbra::ui
