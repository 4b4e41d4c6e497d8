// The previewer's panels: shadow settings, light, view mode, performance. They edit plain
// structs; the app applies what changed.
#pragma once
#include <string>
#include <vector>

#include "scene/light.h"
#include "shadow/settings.h"

namespace penumbra::ui {

enum class ViewMode { kColor, kAttenuation };

struct ViewerState {
  shadow::ShadowSettings settings;
  scene::Light light;  // light 0, as edited
  ViewMode viewMode = ViewMode::kColor;
  float exposure = 1.0f;
  bool showHelp = false;
};

// What the user saw this frame, for the performance panel.
struct FrameInfo {
  double frameMs = 0.0;
  std::vector<float> frameHistory;  // recent frame times, ms
  double precomputeMs = 0.0;
  int viewsDone = 0, viewsTotal = 0;
  double layersMean = 0.0;
  int layersMax = 0;
  size_t lamBytes = 0;
  std::string scenePath;
  size_t triangles = 0;
};

struct PanelChanges {
  bool settings = false;  // method or precompute parameters
  bool light = false;
  bool resetCamera = false;
};

PanelChanges drawPanels(ViewerState& state, const FrameInfo& info);
void drawHelpOverlay();

}  // namespace penumbra::ui
