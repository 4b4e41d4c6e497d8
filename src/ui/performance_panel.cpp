// drawPerformancePanel: frame time graph, the frame's parts, precompute, layers, memory.
#include <imgui.h>

#include <algorithm>

#include "ui/panels.h"

namespace penumbra::ui {

void drawPerformancePanel(const FrameInfo& info) {
  if (!ImGui::CollapsingHeader("Performance", ImGuiTreeNodeFlags_DefaultOpen)) return;
  ImGui::Text("frame %.1f ms (%.1f fps)", info.frameMs, info.frameMs > 0 ? 1000.0 / info.frameMs : 0.0);
  if (!info.frameHistory.empty()) {
    float top = *std::max_element(info.frameHistory.begin(), info.frameHistory.end());
    ImGui::PlotLines("##frames", info.frameHistory.data(), static_cast<int>(info.frameHistory.size()), 0,
                     "frame interval (ms)", 0.0f, std::max(top, 33.4f), ImVec2(-1, 50));
  }
  ImGui::Text("work %.1f ms: rebuild %.1f, render %.1f", info.workMs, info.precomputeFrameMs, info.renderMs);
  ImGui::Text("precompute %.1f ms (views %.1f, merge %.1f), %d started", info.precomputeMs,
              info.precomputeViewsMs, info.precomputeMergeMs, info.precomputeStarts);
  if (info.hasLam) {
    ImGui::Text("views %d/%d, layers mean %.2f max %d", info.viewsDone, info.viewsTotal, info.layersMean,
                info.layersMax);
    ImGui::Text("memory: LAM %.1f MiB, fallback %.1f, build %.1f", info.lamBytes / 1048576.0,
                info.fallbackBytes / 1048576.0, info.scratchBytes / 1048576.0);
  }
  ImGui::Text("epsilon %.5f m, %zu of %zu triangles drawn", info.epsilonMetres, info.trianglesDrawn, info.triangles);
}

}  // namespace penumbra::ui
