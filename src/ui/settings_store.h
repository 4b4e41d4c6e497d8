// The previewer's persistent settings: one struct, one table of keys named as the command-line
// flags (light-samples, lam-size, ...), `--set key=value` parsing, and the JSON file they live in.
#pragma once
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/math.h"
#include "shadow/settings.h"

namespace penumbra::ui {

// What the 3-D view shows.
enum class ViewMode {
  kColor,        // shaded colour
  kAttenuation,  // light 0's shadow factor (ATT), grey
  kLayerIndex,   // the LAM layer each pixel's surface falls in (colour per layer)
  kLayerCount,   // how many LAM layers the pixel's LAM texel holds
  kLayerDepth,   // the depth of LAM layer `layer` at the pixel's texel
  kLamImage,     // LAM layer `layer` as the light's centre sees it (ATT | depth)
  kError,        // |interactive ATT - still ATT| as a heat map (needs a still at this view)
};
const char* viewModeName(ViewMode m);

struct ViewerSettings {
  shadow::ShadowSettings shadow;  // interactive method (none..accum) and every shadow knob
  shadow::Method stillMethod = shadow::Method::kCbrt;  // the still's tracer: cbrt or raytrace
  ViewMode view = ViewMode::kColor;
  int layer = 0;                 // LAM layer shown by the layer views, 0 = nearest the light
  float exposure = 1.0f;         // linear multiplier before sRGB encoding
  glm::vec3 background{0.0f};    // linear RGB behind the scene where nothing is drawn (as
                                 // `render --background`; black by default in both)
  float errorScale = 4.0f;       // heat map: |dATT| * errorScale = 1 is full red
  float renderScale = 1.0f;      // 3-D view resolution as a fraction of the window's
  bool adaptiveResolution = true;  // lower the resolution while the view moves, for targetFps
  float targetFps = 30.0f;       // what adaptive resolution aims for, frames per second
  float rebuildBudgetMs = 15.0f; // progressive LAM rebuild: time per frame while moving or dragging
                                 // (4x that otherwise), ms
  float cameraSpeed = 1.0f;      // walk speed multiplier (1: 0.3 scene diagonals per second)
  int width = 1280, height = 720;  // window size, pixels (the last one used)
  std::string screenshotDir;     // F12 and still saves go here; empty: the working directory
  bool panels = true;            // the ImGui panels are shown
};

// One key: its name (as the flag without "--"), a help line, and its value as JSON.
struct SettingKey {
  std::string name;
  std::string help;
};
const std::vector<SettingKey>& settingKeys();

// Sets `key` from its text `value`; throws InputError "<key>: <problem>" for an unknown key
// or a bad value (out of range, not a number, not one of the names).
void setSetting(ViewerSettings& s, const std::string& key, const std::string& value);
// "key=value" as given to --set; throws InputError "--set <arg>: <problem>".
void applySetArgument(ViewerSettings& s, const std::string& keyEqualsValue);
// The value of `key` as JSON (numbers, booleans, names); throws InputError for an unknown key.
nlohmann::json getSetting(const ViewerSettings& s, const std::string& key);

nlohmann::json toJson(const ViewerSettings& s);
// Applies every key of `j` it knows; returns one warning per unknown key or bad value (the
// value is skipped, the rest is applied), so an old or hand-edited file never stops the app.
std::vector<std::string> applyJson(ViewerSettings& s, const nlohmann::json& j);

// $XDG_CONFIG_HOME/penumbra/settings.json, else $HOME/.config/penumbra/settings.json; empty
// when neither variable is set.
std::string defaultSettingsPath();
// Reads `path` into `s` when it exists; returns warnings (unreadable file, bad JSON, bad keys).
std::vector<std::string> loadSettingsFile(const std::string& path, ViewerSettings& s);
// Writes `s` to `path` atomically, creating its folder; throws InputError on failure.
void saveSettingsFile(const std::string& path, const ViewerSettings& s);

}  // namespace penumbra::ui
