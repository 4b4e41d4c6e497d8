// The previewer: a resizable GLFW window with the scene lit by the interactive renderer, ImGui
// panels over it, walkthrough and orbit cameras, live shadow settings with a progressive LAM
// rebuild, debug views, offline stills on a worker thread and the quick bench as a child.
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "ui/bench_job.h"
#include "render/display_cache.h"
#include "ui/still_job.h"
#include "core/timer.h"
#include "platform/window.h"
#include "render/debug_view.h"
#include "render/present.h"
#include "render/renderer.h"
#include "scene/scene.h"
#include "ui/camera_control.h"
#include "ui/frame_log.h"
#include "ui/imgui_backend.h"
#include "ui/input_events.h"
#include "ui/panels.h"
#include "ui/rebuild_scheduler.h"

namespace penumbra::app {

// The previewer's parts that live in ui (workers, camera control), by their short names here.
using ui::BenchJob;
using ui::CameraInput;
using ui::readReceivers;
using ui::StillJob;
using ui::StillRequest;
using ui::StillResult;
using ui::updateCamera;

struct ViewerConfig {
  std::string scenePath;
  ui::ViewerSettings settings;
  std::string settingsPath;  // where settings are saved on exit; empty: not saved
  int quitAfterFrames = 0;   // testing: close after this many frames (0: never)
  std::string screenshot;    // testing: PNG of the last frame's 3-D view on closing
  std::string statsFile;     // testing: JSON stats, rewritten twice a second and on exit
};

class Viewer {
 public:
  // Opens the window and loads the scene; throws InputError when that first load fails.
  explicit Viewer(ViewerConfig config);
  ~Viewer();
  Viewer(const Viewer&) = delete;
  Viewer& operator=(const Viewer&) = delete;
  // Runs until the window closes; saves the settings and the stats file. Returns 0.
  int run();

 private:
  // One scene with what depends on it; replaced as a whole on open and reload.
  struct Loaded {
    std::unique_ptr<scene::Scene> scene;
    std::unique_ptr<render::Renderer> renderer;
    std::unique_ptr<render::Renderer> stillRenderer;  // shades stills (method cbrt), lazily made
    std::unique_ptr<StillJob> still;
  };

  // viewer.cpp: scenes and the loop's outer steps.
  // Loads `path` (or takes `preloaded`) with a new renderer; on failure keeps the current scene
  // and shows the error. keepView: keep the camera and the edited light (reload).
  bool openScene(const std::string& path, bool keepView, std::unique_ptr<scene::Scene> preloaded = nullptr);
  void frame();
  void drawOverlays(int fbWidth, int fbHeight);
  void writeStats() const;
  // Light 0 as edited, a point light aimed at the scene as the renderer aims it.
  scene::Light lightForRenderer() const;

  // viewer_controls.cpp: keys, mouse, drops and the panels' requests.
  void handleInput(float dt);
  void handleKey(int key, int mods);
  void applyPanelChanges(const ui::PanelChanges& c);
  void markSettingsChanged();
  void markLightChanged();

  // viewer_render.cpp: precompute budget, the 3-D view, stills' results, screenshots.
  void stepPrecompute();
  // Is the 3-D view at its adaptive resolution now (moving, or the LAM being rebuilt)?
  bool adapting() const;
  void renderView(int fbWidth, int fbHeight);
  void present(int fbWidth, int fbHeight);
  void drawView(int fbWidth, int fbHeight);
  // `source`'s colour, or its ATT in the attenuation view, over (0, 0, width, height) of the
  // bound framebuffer: the interactive renderer's or the still's.
  void presentImage(const render::Renderer& source, int width, int height);
  void startStill();
  void pollStill();
  void updateStillError();
  void saveStill();
  void screenshotNow(int fbWidth, int fbHeight);
  void pollBench();
  // Copies the bench job's results into the frame info and reads them once: they change only
  // when a bench starts (cleared) or ends.
  void takeBenchResults();
  void fillFrameInfo();
  bool stillMatchesView() const;

  ViewerConfig config_;
  ui::InputEvents input_;
  std::unique_ptr<platform::Window> window_;
  std::unique_ptr<ui::ImGuiBackend> imgui_;
  std::unique_ptr<render::Presenter> presenter_;
  std::unique_ptr<render::DebugView> debug_;
  Loaded loaded_;
  BenchJob bench_;

  ui::ViewerState state_;
  ui::FrameInfo info_;
  ui::WidgetRects widgetRects_;
  float sceneSize_ = 1.0f;  // bounds diagonal, metres
  // The last shadow settings and light that rendered without an error, restored after one.
  shadow::ShadowSettings goodShadow_;
  scene::Light goodLight_;

  // Pending work for the renderer, set by input and panels, applied once per frame.
  bool settingsDirty_ = false, lightDirty_ = false, renderDirty_ = true;
  bool screenshotPending_ = false;
  Stopwatch sinceInteraction_;  // since the camera or the light last moved
  bool interacting_ = false;    // moved within the last kSettleMs
  bool ownsDrag_[2] = {false, false};  // the current drag started in the view, not on a panel

  // Progressive rebuild (ui/rebuild_scheduler.h): restarts coalesced, views voted from a time
  // credit; and the view's resolution while moving or rebuilding.
  Stopwatch uptime_;  // the scheduler's clock
  ui::RebuildScheduler rebuild_;
  bool restartedThisFrame_ = false;
  int earlierStarts_ = 0;  // precompute starts of the renderers of scenes opened before
  // Precompute starts since the previewer opened (whole or one light's), every scene's.
  int precomputeStarts() const { return earlierStarts_ + loaded_.renderer->precomputeStarts(); }
  ui::AdaptiveResolution adaptive_;

  // What the display cache holds; it is redrawn when this or the rendered image changes.
  struct DisplayKey {
    int width = 0, height = 0;
    ui::ViewMode view = ui::ViewMode::kColor;
    int layer = 0;
    float exposure = 0.0f, errorScale = 0.0f, swipe = 0.0f;
    glm::vec3 background{0.0f};
    bool showStill = false, compare = false, stillAvailable = false, panels = false, stillMatches = false;
    bool operator==(const DisplayKey&) const = default;
  };
  render::DisplayCache display_;
  DisplayKey displayKey_;
  bool displayDirty_ = true;
  // The colour or ATT view presented at its own reduced size while adapting, scaled up by the
  // copy to the window (present()).
  render::DisplayCache reduced_;

  // The still shown, and its error against the interactive image.
  bool stillAvailable_ = false;
  StillResult still_;  // images and the request (camera, light) it was traced for
  bool stillErrorValid_ = false;
  bool stillErrorStale_ = true;

  // Timing and the stats file.
  Stopwatch clock_;
  Stopwatch sinceStats_;
  ui::FrameLog frameLog_;
  int liveSince_ = 0;  // the first frame at the current shadow settings and scene (FrameLog::liveSince)
  double swapMs_ = 0.0;
  std::vector<std::string> screenshots_, stillsSaved_;  // paths written (PNG; EXR)
  std::string benchStatus_;
  Stopwatch sinceBenchStatus_;
};

}  // namespace penumbra::app
