// Viewer: the window, scene loading, the frame loop, settings and the stats file.
#include "app/viewer.h"

#include <GLFW/glfw3.h>
#include <imgui.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <thread>

#include "app/view_files.h"
#include "core/error.h"
#include "core/image_io.h"
#include "gpu/debug.h"
#include "scene/load.h"
#include "render/window_target.h"
#include "ui/help_overlay.h"

namespace penumbra::app {

namespace {

constexpr double kSettleMs = 250.0;     // after the last move, the view is re-rendered at full resolution
constexpr double kIdleFrameMs = 1000.0 / 60.0;  // idle frames are paced to 60 fps, leaving CPU to jobs

nlohmann::json vec(const glm::vec3& v) { return {v.x, v.y, v.z}; }

}  // namespace

Viewer::Viewer(ViewerConfig config) : config_(std::move(config)) {
  state_.settings = config_.settings;
  // Load before opening the window: a bad file on the command line fails like any command.
  auto first = std::make_unique<scene::Scene>(scene::loadScene(config_.scenePath));
  window_ = std::make_unique<platform::Window>(state_.settings.width, state_.settings.height, "penumbra");
  ui::installInputCallbacks(window_->handle(), &input_);  // before ImGui, which chains to them
  imgui_ = std::make_unique<ui::ImGuiBackend>(window_->handle());
  if (std::getenv("PENUMBRA_GL_DEBUG")) gpu::enableDebugOutput(true);
  presenter_ = std::make_unique<render::Presenter>();
  debug_ = std::make_unique<render::DebugView>();
  if (!openScene(config_.scenePath, false, std::move(first))) throw InputError(info_.loadError);
}

Viewer::~Viewer() {
  // The still's worker reads the scene: stop it before anything it uses goes.
  if (loaded_.still) loaded_.still->cancel();
  loaded_.still.reset();
}

scene::Light Viewer::lightForRenderer() const {
  scene::Light l = state_.light;
  if (!l.isArea() && loaded_.scene) {  // as the renderer aims a point light's views at the scene
    glm::vec3 d = loaded_.scene->bounds().centre() - l.position;
    if (glm::length(d) > 0.0f) l.direction = glm::normalize(d);
  }
  return l;
}

bool Viewer::openScene(const std::string& path, bool keepView, std::unique_ptr<scene::Scene> preloaded) {
  try {
    std::unique_ptr<scene::Scene> s = preloaded ? std::move(preloaded)
                                                : std::make_unique<scene::Scene>(scene::loadScene(path));
    auto renderer = std::make_unique<render::Renderer>(*s);
    // Replace in dependency order: the worker, the renderers, then the scene they reference.
    loaded_.still.reset();
    loaded_.stillRenderer.reset();
    if (loaded_.renderer) earlierStarts_ += loaded_.renderer->precomputeStarts();
    loaded_.renderer = std::move(renderer);
    loaded_.scene = std::move(s);
    loaded_.still = std::make_unique<StillJob>(*loaded_.scene);
  } catch (const std::exception& e) {
    info_.loadError = e.what();
    state_.message = e.what();
    state_.messageIsError = true;
    return false;
  }
  const scene::Scene& scene = *loaded_.scene;
  info_.loadError.clear();
  liveSince_ = frameLog_.frames();  // the live frame time restarts with the scene
  info_.scenePath = path;
  info_.triangles = scene.triangleCount();
  info_.sceneOrigin = scene.origin;
  state_.openPath = path;
  if (!keepView) {
    state_.camera = scene.camera;
    state_.light = scene.lights.at(0);
  }
  sceneSize_ = std::max(scene.bounds().diagonal(), 1e-6f);
  goodShadow_ = state_.settings.shadow;
  goodLight_ = state_.light;
  loaded_.renderer->setSettings(state_.settings.shadow);
  if (keepView) loaded_.renderer->setLight(0, lightForRenderer());
  stillAvailable_ = false;
  stillErrorValid_ = false;
  state_.showStill = false;
  renderDirty_ = displayDirty_ = true;
  settingsDirty_ = lightDirty_ = false;
  glfwSetWindowTitle(window_->handle(), ("penumbra - " + path).c_str());
  state_.message = std::string(keepView ? "reloaded " : "opened ") + path;
  state_.messageIsError = false;
  return true;
}

int Viewer::run() {
  while (!window_->shouldClose()) {
    frame();
    if (config_.quitAfterFrames > 0 && frameLog_.frames() >= config_.quitAfterFrames) window_->requestClose();
    if (!config_.statsFile.empty() && sinceStats_.elapsedMs() > 500.0) {
      writeStats();
      sinceStats_.reset();
    }
  }
  if (!config_.screenshot.empty())
    writePng(config_.screenshot, loaded_.renderer->readColor(), PngEncoding::kSrgbColor);
  glfwGetWindowSize(window_->handle(), &state_.settings.width, &state_.settings.height);
  if (!config_.settingsPath.empty()) {
    try {
      ui::saveSettingsFile(config_.settingsPath, state_.settings);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "penumbra: settings not saved: %s\n", e.what());
    }
  }
  if (!config_.statsFile.empty()) writeStats();
  return 0;
}

void Viewer::frame() {
  input_.beginFrame();
  window_->pollEvents();
  int fw = 0, fh = 0;
  window_->framebufferSize(fw, fh);
  imgui_->beginFrame();
  Stopwatch work;

  handleInput(static_cast<float>(std::max(info_.frameMs, 0.0) / 1000.0));
  const bool wasInteracting = interacting_;
  interacting_ = sinceInteraction_.elapsedMs() < kSettleMs;
  if (wasInteracting && !interacting_) renderDirty_ = true;  // settle at full resolution

  render::Renderer& r = *loaded_.renderer;
  bool rebuilding = false;
  try {
    if ((settingsDirty_ || lightDirty_) && rebuild_.mayRestart(uptime_.elapsedMs())) {
      const int startsBefore = r.precomputeStarts();
      if (settingsDirty_) r.setSettings(state_.settings.shadow);
      if (lightDirty_) r.setLight(0, lightForRenderer());  // restarts light 0's precompute only
      settingsDirty_ = lightDirty_ = false;
      renderDirty_ = true;
      // A change the precompute depends on: coalesce the next one.
      if (!r.precomputeValid() || r.precomputeStarts() != startsBefore) rebuild_.restarted(uptime_.elapsedMs());
    }
    stepPrecompute();
    rebuilding = r.plan().runsLamPrecompute() && !r.precomputeComplete();
    if (fw > 0 && fh > 0) {
      renderView(fw, fh);
      present(fw, fh);
      if (screenshotPending_) screenshotNow(fw, fh);
    }
    goodShadow_ = state_.settings.shadow;
    goodLight_ = state_.light;
  } catch (const std::exception& e) {
    // A setting the renderer cannot run (e.g. targets beyond the GL limits): say so in the
    // window and go back to the last settings that rendered.
    state_.message = std::string("render error: ") + e.what() + " (settings reverted)";
    state_.messageIsError = true;
    state_.settings.shadow = goodShadow_;
    state_.light = goodLight_;
    settingsDirty_ = lightDirty_ = renderDirty_ = displayDirty_ = true;
    render::bindWindow(fw, fh);
  }
  screenshotPending_ = false;
  pollStill();
  updateStillError();
  pollBench();
  fillFrameInfo();

  ui::PanelChanges changes;
  if (state_.settings.panels) changes = ui::drawPanels(state_, info_, widgetRects_);
  drawOverlays(fw, fh);
  if (state_.showHelp) ui::drawHelpOverlay(state_.showHelp);
  render::bindWindow(fw, fh);
  imgui_->endFrame();
  info_.workMs = work.elapsedMs();
  if (!info_.viewRendered && !rebuilding) {
    // Nothing to draw but the panels: pace the loop (swap included) instead of spinning a core.
    double left = kIdleFrameMs - clock_.elapsedMs() - swapMs_;
    if (left > 1.0) std::this_thread::sleep_for(std::chrono::duration<double, std::milli>(left));
  }
  Stopwatch swap;
  window_->swapBuffers();  // llvmpipe: also where the queued GL work is rasterized
  swapMs_ = swap.elapsedMs();
  applyPanelChanges(changes);

  // Bookkeeping: this frame's interval, by what it did.
  const float ms = static_cast<float>(clock_.elapsedMs());
  clock_.reset();
  info_.frameMs = ms;
  const ui::FrameKind kind = rebuilding            ? ui::FrameKind::kRebuild
                             : info_.viewRendered ? ui::FrameKind::kMoving
                                                  : ui::FrameKind::kIdle;
  frameLog_.add({ms, static_cast<float>(info_.precomputeFrameMs), static_cast<float>(info_.renderMs),
                 static_cast<float>(swapMs_), kind, info_.viewRendered ? info_.renderWidth : 0});
  info_.frameHistory = frameLog_.history();
  // The rebuild's own time is paid from its budget: the resolution adapts to the rest.
  if (info_.viewRendered && (interacting_ || rebuilding) && !restartedThisFrame_)
    adaptive_.update(ms - static_cast<float>(info_.precomputeFrameMs), state_.settings.targetFps);
}

void Viewer::drawOverlays(int fw, int fh) {
  ImDrawList* dl = ImGui::GetForegroundDrawList();
  const render::Lam* lam = loaded_.renderer->lam();
  char text[128];
  float y = static_cast<float>(fh) - 24.0f;
  if (lam && !lam->complete()) {
    std::snprintf(text, sizeof text, "LAM views %d/%d", lam->stats().viewsDone, lam->stats().viewsTotal);
    dl->AddText(ImVec2(360.0f, y), IM_COL32(255, 220, 90, 255), text);
  }
  if (loaded_.still && loaded_.still->running()) {
    std::snprintf(text, sizeof text, "still %.0f %%", 100.0f * loaded_.still->progress());
    dl->AddText(ImVec2(520.0f, y), IM_COL32(140, 200, 255, 255), text);
  }
  const bool stillView = state_.settings.view == ui::ViewMode::kColor || state_.settings.view == ui::ViewMode::kAttenuation;
  if (stillAvailable_ && stillView && state_.compare) {
    float x = state_.swipe * static_cast<float>(fw);
    dl->AddLine(ImVec2(x, 0.0f), ImVec2(x, static_cast<float>(fh)), IM_COL32(255, 255, 255, 200), 2.0f);
  } else if (stillAvailable_ && stillView && state_.showStill) {
    dl->AddText(ImVec2(360.0f, 12.0f), IM_COL32(140, 200, 255, 255), "still (C: interactive)");
  }
}

void Viewer::writeStats() const {
  const render::Renderer& r = *loaded_.renderer;
  nlohmann::json j;
  j["frames"] = frameLog_.frames();
  j["precompute_starts"] = precomputeStarts();
  j["scene"] = info_.scenePath;
  j["load_error"] = info_.loadError;
  j["message"] = state_.message;
  const scene::Camera& c = state_.camera;
  j["camera"] = {{"position", vec(c.position)}, {"target", vec(c.target)}, {"up", vec(c.up)},
                 {"fov_y_deg", c.fovY * 180.0 / 3.14159265358979}};
  j["light"] = {{"position", vec(state_.light.position)}, {"direction", vec(state_.light.direction)}};
  j["settings"] = ui::toJson(state_.settings);
  int fw = 0, fh = 0;
  window_->framebufferSize(fw, fh);
  j["window"] = {fw, fh};
  j["render"] = {r.frameWidth(), r.frameHeight()};
  j["precompute_ms"] = r.precomputeTimings().totalMs();
  if (const render::Lam* lam = r.lam()) {
    const render::LamStats& s = lam->stats();
    j["lam"] = {{"complete", lam->complete()}, {"views_done", s.viewsDone}, {"views_total", s.viewsTotal},
                {"layers_mean", s.layersMean}, {"layers_max", s.layersMax}, {"layers_used", s.layersUsed},
                {"bytes", s.bytes}};
  } else {
    j["lam"] = nullptr;
  }
  j["recent"] = frameLog_.recentJson();
  j["frame_ms"] = frameLog_.summaryJson();
  j["still"] = {{"available", stillAvailable_}, {"running", loaded_.still && loaded_.still->running()},
                {"at_this_view", info_.still.atThisView}, {"error_valid", stillErrorValid_},
                {"error_mean", info_.still.errorMean}, {"error_max", info_.still.errorMax}};
  j["bench"] = {{"running", bench_.running()}, {"status", benchStatus_}, {"rows", bench_.results().rows.size()}};
  j["triangles"] = r.triangleCount();
  j["triangles_drawn"] = r.trianglesDrawn();  // the last frame's G-buffer: fewer while moving
  j["screenshots"] = screenshots_;
  j["stills_saved"] = stillsSaved_;
  nlohmann::json w = nlohmann::json::object();
  for (const auto& [label, rect] : widgetRects_) w[label] = rect;
  j["widgets"] = w;
  try {
    writeJsonFile(config_.statsFile, j);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "penumbra: %s\n", e.what());
  }
}

}  // namespace penumbra::app
