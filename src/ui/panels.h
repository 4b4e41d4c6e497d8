// The previewer's panels: scene, shadows, light, view, camera, performance (left window) and
// still, accuracy vs time (right window). They edit plain structs and report what the user
// asked for; the app applies it.
#pragma once
#include <array>
#include <map>
#include <string>
#include <vector>

#include "bench/bench_report.h"
#include "scene/scene.h"
#include "ui/frame_log.h"
#include "ui/settings_store.h"

namespace penumbra::ui {

// What the user edits, persisted (settings) or per session (the rest).
struct ViewerState {
  ViewerSettings settings;
  scene::Light light;       // light 0, as edited
  scene::Camera camera;     // the view's camera, as edited in the camera panel
  std::string openPath;     // the scene panel's path field
  bool showHelp = false;
  bool showStill = false;   // the still replaces the interactive image (C)
  bool compare = false;     // swipe: interactive left of the line, still right of it
  float swipe = 0.5f;       // the line, fraction of the view's width
  std::string message;      // status line: saved paths, errors
  bool messageIsError = false;
};

struct StillInfo {
  bool running = false;
  float progress = 0.0f;      // 0..1
  bool available = false;     // a finished still exists
  bool atThisView = false;    // ...and the camera, light and window match it (error view valid)
  std::string method;         // cbrt | raytrace
  int width = 0, height = 0;
  double precomputeMs = 0.0, traceMs = 0.0;  // BVH + depth images; tracing
  double raysPerPixel = 0.0;
  bool errorValid = false;    // the error numbers below compare with a finished LAM
  double errorMean = 0.0, errorMax = 0.0, errorP99 = 0.0;  // |interactive ATT - still ATT|
};

struct BenchView {
  bool running = false;
  std::string status;  // last progress line of the child, or how it ended
  std::string folder;  // where results.csv and results.md are
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  std::vector<bench::BenchRow> runs;  // rows read by column name (bench::rowsFromCsv): what the plot draws
};

// What the user saw this frame, for the panels.
struct FrameInfo {
  std::string scenePath;
  std::string loadError;      // the last failed open or reload, empty if none
  size_t triangles = 0;
  size_t trianglesDrawn = 0;  // by the last frame's G-buffer: fewer while moving (levels of detail)
  glm::dvec3 sceneOrigin{0.0};  // world coordinates of the scene's local origin (scene::Scene::origin)
  double frameMs = 0.0;       // interval since the previous frame
  double workMs = 0.0;        // CPU time of this frame's work, swap excluded
  double precomputeFrameMs = 0.0, renderMs = 0.0;  // the parts of workMs
  std::vector<float> frameHistory;  // recent frame intervals, ms
  int renderWidth = 0, renderHeight = 0;  // the 3-D view's resolution
  bool viewRendered = false;  // false: nothing changed, the last image was shown again
  double precomputeMs = 0.0;  // GPU time of the precompute so far (since its last restart)
  double precomputeViewsMs = 0.0, precomputeMergeMs = 0.0;
  int precomputeStarts = 0;   // how many times a precompute started (settings, light)
  bool hasLam = false;
  int viewsDone = 0, viewsTotal = 0;  // over every LAM
  int layersUsed = 0, layersMax = 0;
  double layersMean = 0.0;
  size_t lamBytes = 0, fallbackBytes = 0, scratchBytes = 0;  // over every LAM
  float epsilonMetres = 0.0f;
  // The plan in force, per light, live as the camera moves: its pass and why.
  struct LightPlanLine {
    std::string pass, why;
  };
  std::vector<LightPlanLine> lightPlans;
  StillInfo still;
  BenchView bench;
  // For the accuracy panel's marker: light 0's method and knobs as the renderer runs them (N
  // and the view size as its plan chose them), and the live frame time at them.
  shadow::ShadowSettings shadowInForce;
  LiveFrameTime live;
};

struct PanelChanges {
  bool settings = false;       // a shadow setting: the renderer rebuilds
  bool light = false;          // light 0 changed
  bool camera = false;         // edited in the camera panel
  bool resetCamera = false;
  bool restoreScene = false;   // the scene's camera and light
  bool open = false;           // open state.openPath
  bool reload = false;
  bool startStill = false, cancelStill = false, saveStill = false, goToStill = false;
  bool startBench = false, cancelBench = false;
  bool screenshot = false;
};

// Screen rectangles (x, y, w, h in window pixels) of a few widgets, by label, recorded while
// drawing: the stats file reports them so that window tests can drag a slider.
using WidgetRects = std::map<std::string, std::array<float, 4>>;

PanelChanges drawPanels(ViewerState& state, const FrameInfo& info, WidgetRects& rects);

// The sections, each drawn inside the current ImGui window.
void drawScenePanel(ViewerState& s, const FrameInfo& info, PanelChanges& c, WidgetRects& rects);
void drawShadowPanel(ViewerState& s, const FrameInfo& info, PanelChanges& c, WidgetRects& rects);
void drawLightPanel(ViewerState& s, PanelChanges& c, WidgetRects& rects);
void drawViewPanel(ViewerState& s, const FrameInfo& info, PanelChanges& c);
void drawCameraPanel(ViewerState& s, PanelChanges& c);
void drawPerformancePanel(const FrameInfo& info);
void drawStillPanel(ViewerState& s, const FrameInfo& info, PanelChanges& c, WidgetRects& rects);
void drawBenchPanel(const FrameInfo& info, PanelChanges& c);

// Records the last item's rectangle under `label`.
void recordItemRect(WidgetRects& rects, const char* label);

}  // namespace penumbra::ui
