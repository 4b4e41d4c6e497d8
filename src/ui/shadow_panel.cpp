// drawShadowPanel: the interactive method and the precompute's parameters, with its progress.
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "shadow/settings_schema.h"
#include "ui/panels.h"

namespace penumbra::ui {

namespace {
const char* kMethods[] = {"none", "hard", "pcss", "lam", "accum"};
const shadow::Method kMethodValues[] = {shadow::Method::kNone, shadow::Method::kHard, shadow::Method::kPcss,
                                        shadow::Method::kLam, shadow::Method::kAccum};
}  // namespace

void drawShadowPanel(ViewerState& s, const FrameInfo& info, PanelChanges& c, WidgetRects& rects) {
  if (!ImGui::CollapsingHeader("Shadows", ImGuiTreeNodeFlags_DefaultOpen)) return;
  shadow::ShadowSettings& sh = s.settings.shadow;
  int m = 3;
  for (int i = 0; i < 5; ++i)
    if (kMethodValues[i] == sh.method) m = i;
  if (ImGui::Combo("method", &m, kMethods, 5)) {
    sh.method = kMethodValues[m];
    c.settings = true;
  }
  // Slider ranges from the settings table (shadow/settings_schema.h), as the flags check them.
  auto range = [](const char* name, int& lo, int& hi) {
    const shadow::SettingSpec* spec = shadow::findShadowSetting(name);
    lo = static_cast<int>(spec->lo);
    hi = static_cast<int>(spec->hi);
  };
  int lo = 0, hi = 0;
  range("light-samples", lo, hi);
  c.settings |= ImGui::SliderInt("light samples", &sh.lightSamples, lo, hi, "N = %d", ImGuiSliderFlags_Logarithmic);
  recordItemRect(rects, "light samples");
  int sizeLog = static_cast<int>(std::lround(std::log2(static_cast<float>(sh.lamSize))));
  char sizeText[32];
  std::snprintf(sizeText, sizeof sizeText, "%d x %d", sh.lamSize, sh.lamSize);
  if (ImGui::SliderInt("LAM size", &sizeLog, 7, 12, sizeText)) {
    sh.lamSize = 1 << sizeLog;
    c.settings = true;
  }
  recordItemRect(rects, "LAM size");
  bool autoBias = sh.bias < 0.0f;
  if (ImGui::Checkbox("auto epsilon", &autoBias)) {
    sh.bias = autoBias ? -1.0f : std::max(info.epsilonMetres, 1e-5f);
    c.settings = true;
  }
  if (autoBias) {
    ImGui::SameLine();
    ImGui::TextDisabled("%.5f m", info.epsilonMetres);
  } else {
    c.settings |= ImGui::SliderFloat("epsilon (m)", &sh.bias, 1e-5f, 1.0f, "%.5f", ImGuiSliderFlags_Logarithmic);
  }
  range("max-layers", lo, hi);
  c.settings |= ImGui::SliderInt("max layers", &sh.maxLayers, lo, hi);
  if (ImGui::TreeNode("more")) {
    int w = sh.weighting == shadow::LamWeighting::kIrradiance ? 1 : 0;
    const char* weightings[] = {"uniform (ATT)", "irradiance"};
    if (ImGui::Combo("LAM votes", &w, weightings, 2)) {
      sh.weighting = w ? shadow::LamWeighting::kIrradiance : shadow::LamWeighting::kUniform;
      c.settings = true;
    }
    int seed = static_cast<int>(sh.seed);
    if (ImGui::InputInt("seed", &seed) && seed >= 0) {
      sh.seed = static_cast<uint32_t>(seed);
      c.settings = true;
    }
    c.settings |= ImGui::Checkbox("single view per light point (no hemicube)", &sh.singleView);
    ImGui::SliderFloat("rebuild budget", &s.settings.rebuildBudgetMs, 1.0f, 200.0f, "%.0f ms / frame",
                       ImGuiSliderFlags_Logarithmic);
    ImGui::TreePop();
  }
  // Per light: the plan's pass and why (live), and a combo per per-light row of the settings
  // table (light.I.mode, ...).
  if (!info.lightPlans.empty() && ImGui::TreeNode("per light")) {
    for (size_t l = 0; l < info.lightPlans.size(); ++l) {
      const int light = static_cast<int>(l);
      ImGui::PushID(light);
      ImGui::Text("light %d: %s", light, info.lightPlans[l].pass.c_str());
      for (const shadow::LightSettingSpec& spec : shadow::lightSettingSpecs()) {
        const std::vector<std::string>& choices = spec.value.choices;
        const std::string now = spec.get(sh, light);
        int at = static_cast<int>(std::find(choices.begin(), choices.end(), now) - choices.begin());
        ImGui::SetNextItemWidth(90.0f);
        if (ImGui::Combo(spec.value.name, &at, [](void* data, int i, const char** out) {
              *out = (*static_cast<const std::vector<std::string>*>(data))[i].c_str();
              return true;
            }, const_cast<std::vector<std::string>*>(&choices), static_cast<int>(choices.size()))) {
          spec.set(sh, light, choices[at]);
          c.settings = true;
        }
      }
      ImGui::TextWrapped("%s", info.lightPlans[l].why.c_str());
      ImGui::PopID();
    }
    ImGui::TreePop();
  }
  if (info.hasLam) {
    char text[64];
    std::snprintf(text, sizeof text, "views %d/%d", info.viewsDone, info.viewsTotal);
    ImGui::ProgressBar(info.viewsTotal > 0 ? float(info.viewsDone) / float(info.viewsTotal) : 0.0f, ImVec2(-1, 0), text);
  }
}

}  // namespace penumbra::ui
