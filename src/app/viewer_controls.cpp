// Viewer: keys, mouse (camera and light dragging), dropped files, and the panels' requests.
#include <GLFW/glfw3.h>
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "app/viewer.h"
#include "ui/light_edit.h"

namespace penumbra::app {

namespace {

bool isSceneFile(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext == ".json" || ext == ".gltf" || ext == ".glb";
}

// Keys that work even while a text field has the keyboard.
bool isGlobalKey(int key) {
  return key == GLFW_KEY_F1 || key == GLFW_KEY_F5 || key == GLFW_KEY_F9 || key == GLFW_KEY_F12;
}

constexpr float kLightTurnRadPerPixel = 0.005f;

}  // namespace

void Viewer::markSettingsChanged() {
  settingsDirty_ = true;
  liveSince_ = frameLog_.frames();  // frames from the next one on time the new settings
  stillErrorValid_ = false;
  sinceInteraction_.reset();  // a slider being dragged: keep the frame rate up as when moving
}

void Viewer::markLightChanged() {
  lightDirty_ = true;
  stillErrorValid_ = false;
  sinceInteraction_.reset();
}

void Viewer::handleInput(float dt) {
  const ImGuiIO& io = ImGui::GetIO();
  for (const std::string& path : input_.drops) {
    if (isSceneFile(path)) {
      openScene(path, false);
      break;
    }
    state_.message = path + ": not a scene (.json, .gltf, .glb)";
    state_.messageIsError = true;
  }
  const bool keyboardFree = !io.WantCaptureKeyboard;
  for (const ui::InputEvents::Key& k : input_.pressed)
    if (keyboardFree || isGlobalKey(k.key)) handleKey(k.key, k.mods);

  // A drag belongs to the view when its press was not on a panel. Motion while L was held
  // moves the light (the camera when a text field has the keyboard, as L is typed then).
  for (int b = 0; b < 2; ++b)
    if (input_.pressedNow[b]) ownsDrag_[b] = !io.WantCaptureMouse;
  glm::vec2 drag[2], lightDrag[2];
  for (int b = 0; b < 2; ++b) {
    drag[b] = ownsDrag_[b] ? input_.drag[b] : glm::vec2(0.0f);
    lightDrag[b] = ownsDrag_[b] ? input_.lightDrag[b] : glm::vec2(0.0f);
    if (!keyboardFree) {
      drag[b] += lightDrag[b];
      lightDrag[b] = glm::vec2(0.0f);
    }
    if (!input_.button[b]) ownsDrag_[b] = false;
  }
  float scroll = io.WantCaptureMouse ? 0.0f : input_.scroll;
  float lightScroll = io.WantCaptureMouse ? 0.0f : input_.lightScroll;
  if (!keyboardFree) {
    scroll += lightScroll;
    lightScroll = 0.0f;
  }

  scene::Camera& cam = state_.camera;
  scene::Light& l = state_.light;
  bool lightMoved = false;
  if (lightDrag[0] != glm::vec2(0.0f)) {
    // The light follows the mouse in its own plane, at its distance from the camera.
    float dist = glm::length(l.position - cam.position);
    float metresPerPixel = 2.0f * dist * std::tan(0.5f * cam.fovY) / std::max(io.DisplaySize.y, 1.0f);
    glm::vec3 fwd = glm::normalize(cam.target - cam.position);
    glm::vec3 camRight = glm::normalize(glm::cross(fwd, cam.up));
    glm::vec3 camUp = glm::cross(camRight, fwd);
    glm::vec3 d = (lightDrag[0].x * camRight - lightDrag[0].y * camUp) * metresPerPixel;
    l.position += d - glm::dot(d, l.direction) * l.direction;
    lightMoved = true;
  }
  if (lightDrag[1] != glm::vec2(0.0f)) {
    ui::turnLight(l, -lightDrag[1].x * kLightTurnRadPerPixel, -lightDrag[1].y * kLightTurnRadPerPixel);
    lightMoved = true;
  }
  if (lightScroll != 0.0f) {
    l.position -= l.direction * (lightScroll * 0.02f * sceneSize_);  // wheel up: away from what it lights
    lightMoved = true;
  }
  if (lightMoved) markLightChanged();

  CameraInput in;
  in.orbitDx = drag[0].x;
  in.orbitDy = drag[0].y;
  in.lookDx = drag[1].x;
  in.lookDy = drag[1].y;
  in.scroll = scroll;
  in.dt = std::min(dt, 0.25f);  // a stalled frame does not teleport the camera
  in.speed = state_.settings.cameraSpeed;
  if (keyboardFree) {
    auto key = [&](int k) { return input_.held(k) ? 1.0f : 0.0f; };
    in.walk = {key(GLFW_KEY_D) - key(GLFW_KEY_A), key(GLFW_KEY_E) - key(GLFW_KEY_Q),
               key(GLFW_KEY_W) - key(GLFW_KEY_S)};
    in.fast = input_.held(GLFW_KEY_LEFT_SHIFT) || input_.held(GLFW_KEY_RIGHT_SHIFT);
  }
  if (updateCamera(cam, in, sceneSize_)) {
    renderDirty_ = true;
    sinceInteraction_.reset();
    stillErrorValid_ = false;
    state_.showStill = false;  // the still is of the view it was traced at
  }
}

void Viewer::handleKey(int key, int mods) {
  ui::ViewerSettings& s = state_.settings;
  const bool shift = (mods & GLFW_MOD_SHIFT) != 0;
  switch (key) {
    case GLFW_KEY_ESCAPE: window_->requestClose(); break;
    case GLFW_KEY_F1: state_.showHelp = !state_.showHelp; break;
    case GLFW_KEY_F5: openScene(info_.scenePath, true); break;
    case GLFW_KEY_F12: screenshotPending_ = true; break;
    case GLFW_KEY_R: {
      ui::PanelChanges c;
      c.resetCamera = true;
      applyPanelChanges(c);
      break;
    }
    case GLFW_KEY_T: {
      ui::PanelChanges c;
      c.restoreScene = true;
      applyPanelChanges(c);
      break;
    }
    case GLFW_KEY_H: s.panels = !s.panels; break;
    case GLFW_KEY_F9: saveStill(); break;
    case GLFW_KEY_B: {
      ui::PanelChanges c;
      (bench_.running() ? c.cancelBench : c.startBench) = true;
      applyPanelChanges(c);
      break;
    }
    case GLFW_KEY_C: state_.showStill = stillAvailable_ && !state_.showStill; break;
    case GLFW_KEY_SPACE:
      if (loaded_.still && loaded_.still->running()) loaded_.still->cancel();
      else startStill();
      break;
    case GLFW_KEY_1: case GLFW_KEY_2: case GLFW_KEY_3: case GLFW_KEY_4: case GLFW_KEY_5: {
      const shadow::Method m[] = {shadow::Method::kNone, shadow::Method::kHard, shadow::Method::kPcss,
                                  shadow::Method::kLam, shadow::Method::kAccum};
      s.shadow.method = m[key - GLFW_KEY_1];
      markSettingsChanged();
      break;
    }
    case GLFW_KEY_RIGHT_BRACKET:
    case GLFW_KEY_LEFT_BRACKET: {
      int n = key == GLFW_KEY_RIGHT_BRACKET ? s.shadow.lightSamples * 2 : s.shadow.lightSamples / 2;
      s.shadow.lightSamples = std::clamp(n, 1, 1024);
      markSettingsChanged();
      break;
    }
    case GLFW_KEY_V: {
      const int count = static_cast<int>(ui::ViewMode::kError) + 1;
      int v = (static_cast<int>(s.view) + (shift ? count - 1 : 1)) % count;
      s.view = static_cast<ui::ViewMode>(v);
      break;
    }
    case GLFW_KEY_PAGE_UP: s.layer = std::min(s.layer + 1, 15); break;
    case GLFW_KEY_PAGE_DOWN: s.layer = std::max(s.layer - 1, 0); break;
    case GLFW_KEY_EQUAL:
    case GLFW_KEY_KP_ADD: s.exposure = std::min(s.exposure * 1.25f, 100.0f); break;
    case GLFW_KEY_MINUS:
    case GLFW_KEY_KP_SUBTRACT: s.exposure = std::max(s.exposure / 1.25f, 0.01f); break;
    default: break;
  }
}

void Viewer::applyPanelChanges(const ui::PanelChanges& c) {
  const scene::Scene& scene = *loaded_.scene;
  if (c.settings) markSettingsChanged();
  if (c.light) markLightChanged();
  if (c.camera) {
    renderDirty_ = true;
    sinceInteraction_.reset();
  }
  if (c.resetCamera || c.restoreScene) {
    state_.camera = scene.camera;
    renderDirty_ = true;
  }
  if (c.restoreScene) {
    state_.light = scene.lights.at(0);
    markLightChanged();
  }
  if (c.goToStill && stillAvailable_) {
    state_.camera = still_.request.camera;
    state_.light = still_.request.light;
    markLightChanged();
    renderDirty_ = true;
  }
  if (c.startStill) startStill();
  if (c.cancelStill && loaded_.still) loaded_.still->cancel();
  if (c.saveStill) saveStill();
  if (c.screenshot) screenshotPending_ = true;
  if (c.startBench && !bench_.running()) {
    try {
      bench_.start(info_.scenePath);
      takeBenchResults();  // the last run's table goes
      benchStatus_ = "bench started";
    } catch (const std::exception& e) {
      benchStatus_ = e.what();
    }
  }
  if (c.cancelBench) bench_.cancel();
  // Last: these replace the scene (and `scene` with it).
  if (c.open) openScene(state_.openPath, false);
  else if (c.reload) openScene(info_.scenePath, true);
}

}  // namespace penumbra::app
