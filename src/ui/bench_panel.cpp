// drawBenchPanel: runs `penumbra bench --quick` on the scene, draws its plot with the current
// settings marked on it (ui/accuracy_plot.h), and its results table below, collapsible.
#include <imgui.h>

#include <algorithm>

#include "ui/accuracy_plot.h"
#include "ui/panels.h"

namespace penumbra::ui {

namespace {

// The columns worth a glance; the rest is in results.csv.
const char* kColumns[] = {"method", "params", "precompute_ms", "frame_ms", "mae", "irr_mae", "p99", "penumbra_mae"};

constexpr float kPlotHeight = 230.0f;
// Room around the plot's area for the tick labels: left, top, right, bottom (pixels).
// (the left one is at least the widest error label's width: see drawPlot).
constexpr float kPadLeft = 42.0f, kPadTop = 8.0f, kPadRight = 12.0f, kPadBottom = 18.0f;
constexpr float kHoverRadius = 6.0f;

ImU32 colourOf(uint32_t rgb, int alpha = 255) {
  return IM_COL32((rgb >> 16) & 0xff, (rgb >> 8) & 0xff, rgb & 0xff, alpha);
}

const ImU32 kGrid = IM_COL32(70, 70, 80, 255), kLabel = IM_COL32(170, 170, 180, 255);
const ImU32 kFront = IM_COL32(235, 235, 235, 200), kMarker = IM_COL32(255, 220, 60, 255);

void drawPlot(const FrameInfo& info) {
  const CurrentRun now{info.shadowInForce, info.live.medianMs, info.live.frames};
  const ImVec2 origin = ImGui::GetCursorScreenPos();
  const float width = std::max(ImGui::GetContentRegionAvail().x, 120.0f);
  ImGui::InvisibleButton("accuracy plot", ImVec2(width, kPlotHeight));
  const bool hovered = ImGui::IsItemHovered();
  const std::vector<bench::BenchRow>& runs = info.bench.runs;
  // Laid out once to learn the error labels, then with room for the widest of them.
  float padLeft = kPadLeft;
  for (const PlotTick& t : layoutAccuracyPlot(runs, PlotRect{}, &now).yTicks)
    padLeft = std::max(padLeft, ImGui::CalcTextSize(t.label.c_str()).x + 8.0f);
  const PlotRect rect{origin.x + padLeft, origin.y + kPadTop, width - padLeft - kPadRight,
                      kPlotHeight - kPadTop - kPadBottom};
  const AccuracyPlot p = layoutAccuracyPlot(runs, rect, &now);

  ImDrawList* dl = ImGui::GetWindowDrawList();
  const ImVec2 lo(rect.x, rect.y), hi(rect.x + rect.w, rect.y + rect.h);
  dl->AddRectFilled(lo, hi, IM_COL32(22, 22, 28, 255));
  dl->PushClipRect(ImVec2(origin.x, origin.y), ImVec2(origin.x + width, origin.y + kPlotHeight), true);
  for (const PlotTick& t : p.xTicks) {
    dl->AddLine(ImVec2(t.pos, lo.y), ImVec2(t.pos, hi.y), kGrid);
    const float w = ImGui::CalcTextSize(t.label.c_str()).x;
    dl->AddText(ImVec2(std::clamp(t.pos - w / 2, origin.x, origin.x + width - w), hi.y + 2), kLabel, t.label.c_str());
  }
  for (const PlotTick& t : p.yTicks) {
    dl->AddLine(ImVec2(lo.x, t.pos), ImVec2(hi.x, t.pos), kGrid);
    const ImVec2 size = ImGui::CalcTextSize(t.label.c_str());
    dl->AddText(ImVec2(lo.x - 4 - size.x, t.pos - size.y / 2), kLabel, t.label.c_str());
  }
  dl->AddRect(lo, hi, kLabel);
  // "What does 10 more ms buy": a faint line that much to the right of the current settings.
  if (p.marker.shown) dl->AddLine(ImVec2(p.marker.moreX, lo.y), ImVec2(p.marker.moreX, hi.y), IM_COL32(255, 220, 60, 90));
  // Frame range bars (fastest to slowest repetition) with end caps, then the points, the front, the marker.
  for (const PlotPoint& pt : p.points) {
    if (!pt.hasBar) continue;
    const ImU32 c = colourOf(pt.rgb, 200);
    dl->AddLine(ImVec2(pt.barLo, pt.y), ImVec2(pt.barHi, pt.y), c, 1.2f);
    dl->AddLine(ImVec2(pt.barLo, pt.y - 3), ImVec2(pt.barLo, pt.y + 3), c);
    dl->AddLine(ImVec2(pt.barHi, pt.y - 3), ImVec2(pt.barHi, pt.y + 3), c);
  }
  std::vector<ImVec2> line;
  for (const auto& q : p.frontLine) line.emplace_back(q[0], q[1]);
  if (line.size() >= 2) dl->AddPolyline(line.data(), static_cast<int>(line.size()), kFront, ImDrawFlags_None, 1.0f);
  for (const PlotPoint& pt : p.points) {
    dl->AddRectFilled(ImVec2(pt.x - 3, pt.y - 3), ImVec2(pt.x + 3, pt.y + 3), colourOf(pt.rgb));
    if (pt.front) dl->AddCircle(ImVec2(pt.x, pt.y), 6.0f, kFront);
  }
  const SettingsMarker& m = p.marker;
  if (m.nearest >= 0) {
    const PlotPoint& pt = p.points[static_cast<size_t>(m.nearest)];
    dl->AddCircle(ImVec2(pt.x, pt.y), 9.0f, kMarker, 0, 2.0f);
  }
  if (m.shown) {
    const ImVec2 c(m.x, m.y);
    dl->AddLine(ImVec2(c.x - 7, c.y), ImVec2(c.x + 7, c.y), kMarker, 2.0f);
    dl->AddLine(ImVec2(c.x, c.y - 7), ImVec2(c.x, c.y + 7), kMarker, 2.0f);
    if (m.estimate.measured) dl->AddCircleFilled(c, 3.5f, kMarker);
    else dl->AddText(ImVec2(c.x + 6, c.y - 16), kMarker, "estimated");
  }
  dl->AddText(ImVec2(hi.x - ImGui::CalcTextSize("frame ms").x - 3, lo.y + 2), kLabel, "frame ms");
  dl->AddText(ImVec2(lo.x + 3, lo.y + 2), kLabel, "error");
  dl->PopClipRect();

  if (hovered) {
    const ImVec2 mouse = ImGui::GetIO().MousePos;
    const int i = pointAt(p, mouse.x, mouse.y, kHoverRadius);
    const float dx = mouse.x - m.x, dy = mouse.y - m.y;
    if (i >= 0) {
      const bench::BenchRow& r = p.rows[static_cast<size_t>(i)];
      ImGui::SetTooltip("%s%s", bench::describeRun(r).c_str(), p.points[static_cast<size_t>(i)].front ? "\nPareto front" : "");
    } else if (m.shown && dx * dx + dy * dy <= 4 * kHoverRadius * kHoverRadius) {
      ImGui::SetTooltip("%s", m.label.c_str());
    }
  }

  // Legend: the series (wrapping), then what the marks mean.
  const float avail = ImGui::GetContentRegionAvail().x;
  float used = 0.0f;
  for (size_t s = 0; s < p.series.size(); ++s) {
    const std::string& label = p.seriesLabels[s];
    const float w = 14.0f + ImGui::CalcTextSize(label.c_str()).x + ImGui::GetStyle().ItemSpacing.x * 2;
    if (s > 0 && used + w <= avail) ImGui::SameLine();
    else used = 0.0f;
    used += w;
    const uint32_t rgb = bench::seriesColourRgb(s);
    ImGui::ColorButton(("##series" + std::to_string(s)).c_str(),
                       ImVec4(((rgb >> 16) & 0xff) / 255.0f, ((rgb >> 8) & 0xff) / 255.0f, (rgb & 0xff) / 255.0f, 1.0f),
                       ImGuiColorEditFlags_NoTooltip, ImVec2(10, 10));
    ImGui::SameLine(0.0f, 4.0f);
    ImGui::TextUnformatted(label.c_str());
  }
  ImGui::PushTextWrapPos(0.0f);
  ImGui::TextDisabled("ringed, joined: Pareto front; bars: frame min-max over the repetitions; yellow cross: now, ringed: the nearest "
                      "run, line: %.0f ms more", kMoreMs);
  ImGui::TextUnformatted(m.label.c_str());
  if (!p.rows.empty())
    ImGui::TextDisabled("bench images %dx%d; live frames: the 3-D view at %d px wide", p.rows[0].width, p.rows[0].height,
                        info.live.frames > 0 ? info.live.renderWidth : info.renderWidth);
  ImGui::PopTextWrapPos();
}

void drawTable(const BenchView& b) {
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
  drawPlot(info);
  if (ImGui::TreeNode("Table (results.csv)")) {
    drawTable(b);
    ImGui::TreePop();
  }
}

}  // namespace penumbra::ui
