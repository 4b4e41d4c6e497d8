// The key table.
#include "ui/key_bindings.h"

namespace penumbra::ui {

const std::vector<KeyBinding>& keyBindings() {
  static const std::vector<KeyBinding> keys = {
      {"Left drag", "orbit around the target"},
      {"Right drag", "look around (walkthrough)"},
      {"Scroll", "dolly towards / away from the target"},
      {"W A S D", "walk forward / left / back / right"},
      {"Q E", "walk down / up"},
      {"Shift", "walk 4x faster"},
      {"L + left drag", "move the light in its plane"},
      {"L + right drag", "turn the light"},
      {"L + scroll", "move the light along its direction"},
      {"R", "reset the camera to the scene's"},
      {"T", "restore the scene's camera and light"},
      {"F5", "reload the scene from its file (keeps the camera and light)"},
      {"1 2 3 4 5", "method none / hard / pcss / lam / accum"},
      {"] [", "light samples N x 2 / N / 2"},
      {"V, Shift+V", "next / previous view (colour, ATT, layers, LAM, error)"},
      {"Page Up / Down", "LAM layer shown + 1 / - 1"},
      {"= -", "exposure x 1.25 / / 1.25"},
      {"Space", "render a still of this view (again: cancel it)"},
      {"C", "show the still / the interactive image"},
      {"F9", "save the still: EXR (colour, ATT, rays) and PNG"},
      {"B", "run the quick accuracy-vs-time bench on the scene (again: cancel)"},
      {"H", "hide / show the panels"},
      {"F1", "this help"},
      {"F12", "screenshot: PNG and EXR of the view"},
      {"Esc", "quit (settings are saved)"},
  };
  return keys;
}

}  // namespace penumbra::ui
