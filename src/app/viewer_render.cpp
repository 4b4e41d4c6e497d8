// Viewer: the progressive precompute, the 3-D view and its modes, stills, screenshots, bench.
#include <GLFW/glfw3.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "app/view_files.h"
#include "app/viewer.h"
#include "bench/bench_metrics.h"
#include "render/cpu_pass.h"
#include "render/window_target.h"
#include "core/error.h"
#include "core/image_io.h"

namespace penumbra::app {

namespace {

bool sameCamera(const scene::Camera& a, const scene::Camera& b) {
  return a.position == b.position && a.target == b.target && a.up == b.up && a.fovY == b.fovY;
}

// Equal for attenuation: geometry and shadows (colour and intensity do not change ATT).
bool sameLightGeometry(const scene::Light& a, const scene::Light& b) {
  return a.type == b.type && a.position == b.position && a.direction == b.direction && a.up == b.up &&
         a.size == b.size && a.radius == b.radius && a.shadows == b.shadows;
}

constexpr int kLeftPanelPixels = 360;
constexpr double kQuietRebuildFactor = 4.0;  // rebuild budget multiplier while nothing is dragged  // ui::drawPanels' left window and its margin

std::string sceneStem(const std::string& path) {
  std::string s = std::filesystem::path(path).stem().string();
  return s.empty() ? "scene" : s;
}

}  // namespace

void Viewer::stepPrecompute() {
  render::Renderer& r = *loaded_.renderer;
  info_.precomputeFrameMs = 0.0;
  restartedThisFrame_ = false;
  if (r.precomputeValid() && r.precomputeComplete()) {
    rebuild_.complete();
    return;
  }
  // Nobody waiting on the frame rate (no input for kSettleMs): a larger share per frame, so the
  // build finishes sooner.
  const double budget = state_.settings.rebuildBudgetMs * (interacting_ ? 1.0 : kQuietRebuildFactor);
  restartedThisFrame_ = !r.precomputeValid();
  const int views = rebuild_.viewsFor(budget, restartedThisFrame_);
  if (views == 0) return;  // not paid for yet: this frame votes nothing
  const int doneBefore = r.lamViewsDone();
  Stopwatch clock;
  r.precompute(views);
  info_.precomputeFrameMs = clock.elapsedMs();
  renderDirty_ = true;
  rebuild_.voted(r.lamViewsDone() - doneBefore, info_.precomputeFrameMs, restartedThisFrame_);
}

bool Viewer::adapting() const {
  return state_.settings.adaptiveResolution && (interacting_ || !loaded_.renderer->precomputeComplete());
}

void Viewer::renderView(int fw, int fh) {
  render::Renderer& r = *loaded_.renderer;
  const ui::ViewerSettings& s = state_.settings;
  float scale = s.renderScale;
  if (s.view == ui::ViewMode::kError) scale = 1.0f;  // compared pixel for pixel with the still
  else if (adapting()) scale = std::min(scale, adaptive_.scale());
  const int rw = std::max(16, static_cast<int>(std::lround(fw * scale)));
  const int rh = std::max(16, static_cast<int>(std::lround(fh * scale)));
  if (rw != r.frameWidth() || rh != r.frameHeight()) renderDirty_ = true;
  // Moving, as the resolution, the geometry may be coarser: by under half a pixel.
  const float detail = s.view != ui::ViewMode::kError && adapting() ? 0.5f : 0.0f;
  if (detail != r.geometryDetail()) renderDirty_ = true;  // at rest: the full meshes again
  r.setGeometryDetail(detail);
  info_.renderMs = 0.0;
  info_.viewRendered = renderDirty_;
  if (!renderDirty_) return;
  Stopwatch clock;
  r.renderFrame(state_.camera, rw, rh);
  info_.renderMs = clock.elapsedMs();
  info_.trianglesDrawn = r.trianglesDrawn();
  renderDirty_ = false;
  stillErrorStale_ = true;
}

void Viewer::present(int fw, int fh) {
  DisplayKey key;
  key.width = fw;
  key.height = fh;
  key.view = state_.settings.view;
  key.layer = state_.settings.layer;
  key.exposure = state_.settings.exposure;
  key.background = state_.settings.background;
  key.errorScale = state_.settings.errorScale;
  key.swipe = state_.swipe;
  key.showStill = state_.showStill;
  key.compare = state_.compare;
  key.stillAvailable = stillAvailable_;
  key.panels = state_.settings.panels;
  key.stillMatches = stillMatchesView();
  // Adapting, the plain colour or ATT view is presented at its own reduced size and the copy
  // to the window scales it up (filtered after the exposure and sRGB encoding, while moving
  // only): presenting at the window's size filtered the float image at every window pixel,
  // 14 ms of a 45 ms boxes frame at 720p on llvmpipe where the copy costs 5.
  const render::Renderer& r = *loaded_.renderer;
  const bool plainView = key.view == ui::ViewMode::kColor || key.view == ui::ViewMode::kAttenuation;
  const bool stillShown = stillAvailable_ && (key.showStill || key.compare);
  if (info_.viewRendered && adapting() && plainView && !stillShown && r.frameWidth() < fw && r.frameHeight() < fh) {
    reduced_.bind(r.frameWidth(), r.frameHeight());
    presentImage(r, r.frameWidth(), r.frameHeight());
    reduced_.blitToWindow(fw, fh);
    displayDirty_ = true;  // the cache no longer holds what the window shows
    return;
  }
  if (display_.bind(fw, fh) || displayDirty_ || info_.viewRendered || !(key == displayKey_)) {
    drawView(fw, fh);
    displayKey_ = key;
    displayDirty_ = false;
  }
  display_.blitToWindow();
}

void Viewer::presentImage(const render::Renderer& source, int width, int height) {
  const ui::ViewerSettings& s = state_.settings;
  if (s.view == ui::ViewMode::kAttenuation) presenter_->draw(source.shadowTexture(), 0, 0, width, height, 1.0f, true);
  else presenter_->draw(source.colorTexture(), 0, 0, width, height, s.exposure, false, s.background);
}

void Viewer::drawView(int fw, int fh) {
  const render::Renderer& r = *loaded_.renderer;
  const ui::ViewerSettings& s = state_.settings;
  render::clearViewport(fw, fh, {0.1f, 0.1f, 0.12f});
  const render::Renderer* still = stillAvailable_ ? loaded_.stillRenderer.get() : nullptr;
  auto drawInteractive = [&] {
    using M = ui::ViewMode;
    switch (s.view) {
      case M::kAttenuation: presentImage(r, fw, fh); return;
      case M::kLayerIndex: case M::kLayerCount: case M::kLayerDepth:
        if (!r.lam()) break;
        debug_->drawLam(r, static_cast<render::DebugMode>(static_cast<int>(s.view) - static_cast<int>(M::kLayerIndex)),
                        s.layer, 0, 0, fw, fh);
        return;
      case M::kLamImage: {  // ATT on the left, depth on the right, as the light's centre sees them
        if (!r.lam()) break;
        const int x0 = s.panels ? std::min(kLeftPanelPixels, fw / 2) : 0;  // beside the left panel
        const int half = (fw - x0) / 2;
        debug_->drawLam(r, render::DebugMode::kLamAtt, s.layer, x0, 0, half, fh);
        debug_->drawLam(r, render::DebugMode::kLamDepth, s.layer, x0 + half, 0, fw - x0 - half, fh);
        return;
      }
      case M::kError:
        if (!still || !stillMatchesView() || r.frameWidth() != still->frameWidth() ||
            r.frameHeight() != still->frameHeight())
          break;
        debug_->drawError(r.shadowTexture(), still->shadowTexture(), s.errorScale, 0, 0, fw, fh);
        return;
      case M::kColor: break;
    }
    presentImage(r, fw, fh);
  };
  auto drawStill = [&] { presentImage(*still, fw, fh); };
  // The still replaces the colour and ATT views only; the other views are the interactive
  // renderer's own (the error view shows both).
  const bool stillView = s.view == ui::ViewMode::kColor || s.view == ui::ViewMode::kAttenuation;
  if (still && stillView && state_.showStill && !state_.compare) {
    drawStill();
    return;
  }
  drawInteractive();
  if (still && stillView && state_.compare) {
    // Swipe: the still right of the line.
    const int x0 = std::clamp(static_cast<int>(std::lround(state_.swipe * fw)), 0, fw);
    render::ScissorRegion right(x0, 0, fw - x0, fh);
    drawStill();
  }
}

bool Viewer::stillMatchesView() const {
  if (!stillAvailable_) return false;
  int fw = 0, fh = 0;
  window_->framebufferSize(fw, fh);
  return sameCamera(still_.request.camera, state_.camera) &&
         sameLightGeometry(still_.request.light, lightForRenderer()) && still_.attenuation.width() == fw &&
         still_.attenuation.height() == fh;
}

void Viewer::startStill() {
  if (!loaded_.still) return;
  int fw = 0, fh = 0;
  window_->framebufferSize(fw, fh);
  if (fw <= 0 || fh <= 0) return;
  // The receivers: this view's G-buffer at the window's full resolution (GL thread).
  render::Renderer& r = *loaded_.renderer;
  r.renderFrame(state_.camera, fw, fh);
  StillRequest req;
  req.method = state_.settings.stillMethod;
  req.settings = state_.settings.shadow;
  req.light = lightForRenderer();
  req.camera = state_.camera;
  req.receivers = readReceivers(r);
  {  // the still's plan: which lights it traces (the still renderer shades with the same plan)
    shadow::ShadowSettings ss = req.settings;
    ss.method = req.method;
    const shadow::PlanView view = r.planViewOf(state_.camera, fw, fh);
    req.traced = render::cpuTracedLights(r.planWith(ss, &view));
  }
  loaded_.still->start(std::move(req));
  state_.message = std::string("tracing a still (") + shadow::methodName(state_.settings.stillMethod) + ")";
  state_.messageIsError = false;
}

void Viewer::pollStill() {
  if (!loaded_.still) return;
  StillResult res;
  std::string message;
  StillJob::Outcome o = loaded_.still->poll(res, message);
  if (o == StillJob::Outcome::kNone) return;
  if (o != StillJob::Outcome::kDone) {
    state_.message = message;
    state_.messageIsError = o == StillJob::Outcome::kFailed;
    return;
  }
  // Shade the still with the renderer's own shading, its ATT in place of each light's shadows.
  if (!loaded_.stillRenderer) loaded_.stillRenderer = std::make_unique<render::Renderer>(*loaded_.scene);
  render::Renderer& sr = *loaded_.stillRenderer;
  shadow::ShadowSettings ss = res.request.settings;
  ss.method = res.request.method;
  sr.setSettings(ss);
  sr.setLight(0, res.request.light);
  const int w = res.attenuation.width(), h = res.attenuation.height();
  sr.renderFrame(res.request.camera, w, h);
  for (size_t l = 0; l < res.lightFactors.size(); ++l)
    if (res.lightFactors[l].width() > 0) sr.setShadowImage(static_cast<int>(l), res.lightFactors[l].channel(0));
  sr.renderFrame(res.request.camera, w, h);
  still_ = std::move(res);
  stillAvailable_ = true;
  displayDirty_ = true;
  stillErrorStale_ = true;
  stillErrorValid_ = false;
  state_.showStill = stillMatchesView() && (state_.settings.view == ui::ViewMode::kColor ||
                                             state_.settings.view == ui::ViewMode::kAttenuation);
  char text[160];
  std::snprintf(text, sizeof text, "still done: %s %dx%d, %.0f ms tracing, %.1f rays/pixel",
                shadow::methodName(still_.request.method), w, h, still_.traceMs, still_.raysPerPixel);
  state_.message = text;
  state_.messageIsError = false;
}

void Viewer::updateStillError() {
  if (!stillMatchesView()) {
    stillErrorValid_ = false;
    return;
  }
  const render::Renderer& r = *loaded_.renderer;
  const render::Renderer* sr = loaded_.stillRenderer.get();
  if (!sr || !stillErrorStale_ || !r.precomputeComplete() || renderDirty_ || r.frameWidth() != sr->frameWidth() ||
      r.frameHeight() != sr->frameHeight())
    return;
  // Once per change: both ATT images read back, compared where both cover the pixel.
  const bench::ErrorMetrics e = bench::computeErrors(r.readShadow(), sr->readShadow());
  ui::StillInfo& si = info_.still;
  si.errorMean = e.mae;
  si.errorMax = e.max;
  si.errorP99 = e.p99;
  stillErrorValid_ = true;
  stillErrorStale_ = false;
}

void Viewer::saveStill() {
  if (!stillAvailable_ || !loaded_.stillRenderer) {
    state_.message = "no still to save yet: Space renders one";
    state_.messageIsError = true;
    return;
  }
  try {
    const std::string folder = outputFolder(state_.settings.screenshotDir);
    const std::string stem = uniqueStem(folder, "still-" + sceneStem(info_.scenePath), ".exr");
    Image colour = loaded_.stillRenderer->readColor();
    writeExr(stem + ".exr", withChannel(withChannel(colour, still_.attenuation, "Y"), still_.rays, "rays"));
    Image shown = exposed(colour, state_.settings.exposure);
    const glm::vec3 bg = state_.settings.background;
    if (bg != glm::vec3(0.0f)) compositeOver(shown, bg.x, bg.y, bg.z);  // as the window shows it
    writePng(stem + ".png", shown, PngEncoding::kSrgbColor);
    stillsSaved_.push_back(stem + ".exr");
    state_.message = "saved " + stem + ".exr and .png";
    state_.messageIsError = false;
  } catch (const std::exception& e) {
    state_.message = std::string("still not saved: ") + e.what();
    state_.messageIsError = true;
  }
}

void Viewer::screenshotNow(int fw, int fh) {
  try {
    const std::string folder = outputFolder(state_.settings.screenshotDir);
    const std::string stem = uniqueStem(folder, "penumbra-" + sceneStem(info_.scenePath), ".png");
    // PNG: the 3-D view as shown (any view mode, no panels); EXR: linear colour and ATT.
    writePng(stem + ".png", render::readDisplayed(0, 0, fw, fh), PngEncoding::kSrgbColor);
    const render::Renderer& r = *loaded_.renderer;
    writeExr(stem + ".exr", withChannel(r.readColor(), r.readShadow(), "Y"));
    screenshots_.push_back(stem + ".png");
    state_.message = "screenshot " + stem + ".png and .exr";
    state_.messageIsError = false;
  } catch (const std::exception& e) {
    state_.message = std::string("screenshot failed: ") + e.what();
    state_.messageIsError = true;
  }
}

void Viewer::pollBench() {
  const bool ended = bench_.poll();
  if (ended || (bench_.running() && sinceBenchStatus_.elapsedMs() > 500.0)) {
    benchStatus_ = bench_.status();  // the child's log is read twice a second at most
    sinceBenchStatus_.reset();
  }
  if (ended) takeBenchResults();
  ui::BenchView& b = info_.bench;
  b.running = bench_.running();
  b.status = benchStatus_;
  b.folder = bench_.folder();
}

void Viewer::takeBenchResults() {
  ui::BenchView& b = info_.bench;
  b.header = bench_.results().header;
  b.rows = bench_.results().rows;
  b.runs = bench::rowsFromCsv(b.header, b.rows);
}

void Viewer::fillFrameInfo() {
  const render::Renderer& r = *loaded_.renderer;
  info_.renderWidth = r.frameWidth();
  info_.renderHeight = r.frameHeight();
  info_.precomputeMs = r.precomputeTimings().totalMs();
  info_.precomputeViewsMs = r.precomputeTimings().viewsMs;
  info_.precomputeMergeMs = r.precomputeTimings().mergeMs;
  info_.precomputeStarts = precomputeStarts();
  info_.epsilonMetres = r.epsilonMetres();
  info_.hasLam = r.lam() != nullptr;
  info_.viewsDone = info_.viewsTotal = info_.layersUsed = info_.layersMax = 0;
  info_.lamBytes = info_.fallbackBytes = info_.scratchBytes = 0;
  info_.lightPlans.clear();
  for (size_t l = 0; l < r.plan().lights.size(); ++l) {
    const shadow::LightPlan& lp = r.plan().lights[l];
    info_.lightPlans.push_back({shadow::passName(lp.pass), lp.why});
    const render::Lam* lam = r.lam(static_cast<int>(l));
    if (!lam) continue;
    const render::LamStats& s = lam->stats();
    info_.viewsDone += s.viewsDone;
    info_.viewsTotal += s.viewsTotal;
    info_.layersUsed = std::max(info_.layersUsed, s.layersUsed);
    info_.layersMax = std::max(info_.layersMax, s.layersMax);
    if (lam == r.lam()) info_.layersMean = s.layersMean;  // the first LAM's
    info_.lamBytes += s.bytes;
    info_.fallbackBytes += s.fallbackBytes;
    info_.scratchBytes += s.scratchBytes;
  }
  info_.shadowInForce = r.settings();
  if (!r.plan().lights.empty()) {
    const shadow::LightPlan& lp = r.plan().lights[0];
    info_.shadowInForce.lightSamples = lp.samples;
    if (lp.resolution > 0) info_.shadowInForce.lamSize = lp.resolution;
  }
  info_.live = frameLog_.liveSince(liveSince_);
  ui::StillInfo& si = info_.still;
  si.running = loaded_.still && loaded_.still->running();
  si.progress = loaded_.still ? loaded_.still->progress() : 0.0f;
  si.available = stillAvailable_;
  si.atThisView = stillMatchesView();
  si.errorValid = stillErrorValid_;
  if (stillAvailable_) {
    si.method = shadow::methodName(still_.request.method);
    si.width = still_.attenuation.width();
    si.height = still_.attenuation.height();
    si.precomputeMs = still_.precomputeMs;
    si.traceMs = still_.traceMs;
    si.raysPerPixel = still_.raysPerPixel;
  }
}

}  // namespace penumbra::app
