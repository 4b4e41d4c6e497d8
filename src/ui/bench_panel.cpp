// drawBenchPanel: runs `penumbra bench --quick` on the scene and shows its results table.
#include <imgui.h>

#include <algorithm>

#include "ui/panels.h"

namespace penumbra::ui {

namespace {
// The columns worth a glance; the rest is in results.csv.
const char* kColumns[] = {"method", "params", "precompute_ms", "frame_ms", "mae", "p99", "penumbra_mae"};
}  // namespace

void drawBenchPanel(const FrameInfo& info, PanelChanges& c) {
  const BenchView& b = info.bench;
  if (b.running || !b.rows.empty()) ImGui::SetNextItemOpen(true, ImGuiCond_Once);  // opens with the first run
  if (!ImGui::CollapsingHeader("Accuracy vs time")) return;
  if (!b.running) {
    c.startBench |= ImGui::Button("Run quick bench on this scene (B)");
  } else {
    c.cancelBench |= ImGui::Button("Cancel bench");
  }
  if (!b.status.empty()) ImGui::TextWrapped("%s", b.status.c_str());
  if (!b.folder.empty()) ImGui::TextDisabled("%s", b.folder.c_str());
  if (b.rows.empty()) return;
  std::vector<int> cols;
  for (const char* name : kColumns) {
    auto it = std::find(b.header.begin(), b.header.end(), name);
    if (it != b.header.end()) cols.push_back(static_cast<int>(it - b.header.begin()));
  }
  const ImGuiTableFlags flags = ImGuiTableFlags_Borders | ImGuiTableFlags_RowBg | ImGuiTableFlags_ScrollY |
                                ImGuiTableFlags_SizingFixedFit | ImGuiTableFlags_ScrollX;
  if (ImGui::BeginTable("bench", static_cast<int>(cols.size()), flags, ImVec2(0, 220))) {
    ImGui::TableSetupScrollFreeze(0, 1);
    for (int col : cols) ImGui::TableSetupColumn(b.header[col].c_str());
    ImGui::TableHeadersRow();
    for (const std::vector<std::string>& row : b.rows) {
      ImGui::TableNextRow();
      for (int col : cols) {
        ImGui::TableNextColumn();
        ImGui::TextUnformatted(col < static_cast<int>(row.size()) ? row[col].c_str() : "");
      }
    }
    ImGui::EndTable();
  }
}

}  // namespace penumbra::ui
