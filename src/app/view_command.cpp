// `penumbra view`: the previewer window (GLFW + ImGui). Without a display it renders the
// view headless to a PNG and prints its path.
#include <GLFW/glfw3.h>

#include <cstdio>
#include <cstdlib>
#include <deque>
#include <filesystem>

#include "app/camera_control.h"
#include "app/commands.h"
#include "core/error.h"
#include "core/image_io.h"
#include "core/timer.h"
#include "gpu/debug.h"
#include "platform/window.h"
#include "render/present.h"
#include "render/renderer.h"
#include "scene/load.h"
#include "ui/imgui_backend.h"
#include "ui/panels.h"

namespace penumbra::app {

CLI::App* addViewCommand(CLI::App& cli, ViewOptions& o) {
  CLI::App* c = cli.add_subcommand("view", "the previewer: a window with the scene lit, orbit camera");
  c->add_option("scene", o.scene, "scene file (.json, .gltf, .glb)")->required();
  c->add_option("--width", o.render.width, "window width (pixels)")->check(CLI::Range(16, 16384));
  c->add_option("--height", o.render.height, "window height (pixels)")->check(CLI::Range(16, 16384));
  c->add_option("--quit-after-frames", o.quitAfterFrames, "close after this many frames (testing)");
  c->add_option("--screenshot", o.screenshot, "write the last frame to this PNG on closing");
  addShadowOptions(*c, o.render);
  return c;
}

namespace {

// No display: the same view, rendered headless.
int renderHeadless(ViewOptions& o) {
  RenderOptions r = o.render;
  r.scene = o.scene;
  r.out = (std::filesystem::temp_directory_path() /
           ("penumbra-" + std::filesystem::path(o.scene).stem().string() + ".png")).string();
  std::fprintf(stderr, "penumbra: no display; rendering the view headless\n");
  return runRender(r);
}

constexpr int kLamViewsPerFrame = 16;  // progressive rebuild budget

}  // namespace

int runView(ViewOptions& o) {
  finishShadowOptions(o.render);
  const char* display = std::getenv("DISPLAY");
  if (!display || !*display) return renderHeadless(o);

  scene::Scene scene = scene::loadScene(o.scene);
  platform::Window window(o.render.width, o.render.height, "penumbra - " + o.scene);
  ui::ImGuiBackend imgui(window.handle());
  render::Renderer renderer(scene);
  render::Presenter presenter;
  ui::ViewerState state;
  state.settings = o.render.shadow;
  state.light = scene.lights.at(0);
  renderer.setSettings(state.settings);
  scene::Camera camera = scene.camera;
  const float sceneSize = std::max(scene.bounds().diagonal(), 1e-6f);

  ui::FrameInfo info;
  info.scenePath = o.scene;
  info.triangles = scene.triangleCount();
  std::deque<float> history;
  double lastX = 0, lastY = 0;
  glfwGetCursorPos(window.handle(), &lastX, &lastY);
  Stopwatch clock;
  int frames = 0;
  while (!window.shouldClose()) {
    window.pollEvents();
    float dt = static_cast<float>(clock.elapsedMs() / 1000.0);
    clock.reset();
    GLFWwindow* w = window.handle();

    // Input.
    CameraInput in;
    in.dt = dt;
    double x, y;
    glfwGetCursorPos(w, &x, &y);
    if (!imgui.wantsMouse() && glfwGetMouseButton(w, GLFW_MOUSE_BUTTON_LEFT) == GLFW_PRESS) {
      in.dx = static_cast<float>(x - lastX);
      in.dy = static_cast<float>(y - lastY);
    }
    lastX = x;
    lastY = y;
    if (!imgui.wantsKeyboard()) {
      auto key = [&](int k) { return glfwGetKey(w, k) == GLFW_PRESS ? 1.0f : 0.0f; };
      in.walk = {key(GLFW_KEY_D) - key(GLFW_KEY_A), key(GLFW_KEY_E) - key(GLFW_KEY_Q), key(GLFW_KEY_W) - key(GLFW_KEY_S)};
      in.fast = key(GLFW_KEY_LEFT_SHIFT) > 0.0f;
      if (key(GLFW_KEY_ESCAPE) > 0.0f) window.requestClose();
      if (key(GLFW_KEY_R) > 0.0f) camera = scene.camera;
      static bool f1Was = false;
      bool f1 = key(GLFW_KEY_F1) > 0.0f;
      if (f1 && !f1Was) state.showHelp = !state.showHelp;
      f1Was = f1;
    }
    updateCamera(camera, in, sceneSize);

    // Progressive precompute, then the frame.
    int fw = 0, fh = 0;
    window.framebufferSize(fw, fh);
    if (fw <= 0 || fh <= 0) continue;
    Stopwatch frameClock;
    renderer.precompute(kLamViewsPerFrame);
    renderer.renderFrame(camera, fw, fh);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glClearColor(0.1f, 0.1f, 0.12f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    presenter.draw(renderer.colorTexture(), 0, 0, fw, fh, state.exposure, false);

    imgui.beginFrame();
    ui::PanelChanges changes = ui::drawPanels(state, info);
    if (state.showHelp) ui::drawHelpOverlay();
    imgui.endFrame();
    window.swapBuffers();

    if (changes.settings) renderer.setSettings(state.settings);
    if (changes.light && state.light.orthonormalize()) renderer.setLight(0, state.light);
    if (changes.resetCamera) camera = scene.camera;

    info.frameMs = frameClock.elapsedMs();
    history.push_back(static_cast<float>(info.frameMs));
    if (history.size() > 120) history.pop_front();
    info.frameHistory.assign(history.begin(), history.end());
    info.precomputeMs = renderer.precomputeTimings().totalMs();
    if (const render::Lam* lam = renderer.lam()) {
      info.viewsDone = lam->stats().viewsDone;
      info.viewsTotal = lam->stats().viewsTotal;
      info.layersMean = lam->stats().layersMean;
      info.layersMax = lam->stats().layersMax;
      info.lamBytes = lam->stats().bytes;
    }
    if (o.quitAfterFrames > 0 && ++frames >= o.quitAfterFrames) window.requestClose();
  }
  if (!o.screenshot.empty()) writePng(o.screenshot, renderer.readColor(), PngEncoding::kSrgbColor);
  return 0;
}

}  // namespace penumbra::app
