// drawPanels: the ImGui widgets.
#include "ui/panels.h"

#include <imgui.h>

namespace penumbra::ui {

namespace {
const char* kMethods[] = {"none", "hard", "pcss", "lam", "accum"};
const shadow::Method kMethodValues[] = {shadow::Method::kNone, shadow::Method::kHard, shadow::Method::kPcss,
                                        shadow::Method::kLam, shadow::Method::kAccum};
}  // namespace

PanelChanges drawPanels(ViewerState& s, const FrameInfo& info) {
  PanelChanges c;
  ImGui::SetNextWindowPos(ImVec2(10, 10), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSize(ImVec2(330, 0), ImGuiCond_FirstUseEver);
  ImGui::Begin("penumbra");
  ImGui::Text("%s  (%zu triangles)", info.scenePath.c_str(), info.triangles);

  if (ImGui::CollapsingHeader("Shadows", ImGuiTreeNodeFlags_DefaultOpen)) {
    int m = 0;
    for (int i = 0; i < 5; ++i)
      if (kMethodValues[i] == s.settings.method) m = i;
    if (ImGui::Combo("method", &m, kMethods, 5)) {
      s.settings.method = kMethodValues[m];
      c.settings = true;
    }
    c.settings |= ImGui::SliderInt("light samples", &s.settings.lightSamples, 1, 1024, "%d", ImGuiSliderFlags_Logarithmic);
    int sizeLog = static_cast<int>(std::log2(s.settings.lamSize));
    if (ImGui::SliderInt("LAM size", &sizeLog, 7, 12, "")) {
      s.settings.lamSize = 1 << sizeLog;
      c.settings = true;
    }
    ImGui::SameLine();
    ImGui::Text("%d", s.settings.lamSize);
    bool autoBias = s.settings.bias < 0.0f;
    if (ImGui::Checkbox("auto bias", &autoBias)) {
      s.settings.bias = autoBias ? -1.0f : 0.01f;
      c.settings = true;
    }
    if (!autoBias) c.settings |= ImGui::SliderFloat("bias (m)", &s.settings.bias, 1e-5f, 1.0f, "%.5f", ImGuiSliderFlags_Logarithmic);
    c.settings |= ImGui::SliderInt("max layers", &s.settings.maxLayers, 1, 16);
  }
  if (ImGui::CollapsingHeader("Light", ImGuiTreeNodeFlags_DefaultOpen)) {
    scene::Light& l = s.light;
    c.light |= ImGui::DragFloat3("position", &l.position.x, 0.01f);
    if (l.type == scene::LightType::kRect) c.light |= ImGui::DragFloat2("size", &l.size.x, 0.01f, 0.0f, 100.0f);
    if (l.type == scene::LightType::kDisk) c.light |= ImGui::DragFloat("radius", &l.radius, 0.01f, 0.0f, 100.0f);
    c.light |= ImGui::DragFloat("intensity", &l.intensity, 0.1f, 0.0f, 1e6f);
    c.light |= ImGui::ColorEdit3("colour", &l.color.x);
    c.light |= ImGui::Checkbox("shadows", &l.shadows);
  }
  if (ImGui::CollapsingHeader("View", ImGuiTreeNodeFlags_DefaultOpen)) {
    int v = static_cast<int>(s.viewMode);
    ImGui::RadioButton("colour", &v, 0);
    ImGui::SameLine();
    ImGui::RadioButton("attenuation", &v, 1);
    s.viewMode = static_cast<ViewMode>(v);
    ImGui::SliderFloat("exposure", &s.exposure, 0.05f, 20.0f, "%.2f", ImGuiSliderFlags_Logarithmic);
    c.resetCamera = ImGui::Button("reset camera");
  }
  if (ImGui::CollapsingHeader("Performance", ImGuiTreeNodeFlags_DefaultOpen)) {
    ImGui::Text("frame %.2f ms (%.0f fps)", info.frameMs, info.frameMs > 0 ? 1000.0 / info.frameMs : 0.0);
    if (!info.frameHistory.empty())
      ImGui::PlotLines("##frames", info.frameHistory.data(), static_cast<int>(info.frameHistory.size()), 0,
                       "frame ms", 0.0f, 100.0f, ImVec2(300, 50));
    ImGui::Text("precompute %.1f ms, views %d / %d", info.precomputeMs, info.viewsDone, info.viewsTotal);
    ImGui::Text("layers mean %.2f max %d, LAM %.1f MiB", info.layersMean, info.layersMax, info.lamBytes / 1048576.0);
  }
  ImGui::End();
  return c;
}

void drawHelpOverlay() {
  ImGui::SetNextWindowPos(ImVec2(360, 10), ImGuiCond_Always);
  ImGui::Begin("Help (F1)", nullptr, ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoMove);
  ImGui::TextUnformatted(
      "Left drag    orbit around the target\n"
      "Scroll       dolly in / out\n"
      "W A S D      walk (Shift: faster)\n"
      "Q E          down / up\n"
      "R            reset camera\n"
      "F1           this help\n"
      "Esc          quit");
  ImGui::End();
}

}  // namespace penumbra::ui
