// The settings key table, its parsers, and the settings file.
#include "ui/settings_store.h"

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <sstream>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/json_depth.h"
#include "core/parse.h"
#include "core/text_file.h"
#include "shadow/settings_schema.h"

namespace penumbra::ui {

namespace {

using shadow::Method;
using Json = nlohmann::json;

[[noreturn]] void bad(const std::string& key, const std::string& what) { throw InputError(key + ": " + what); }

// core/parse's checks, throwing "<key>: <problem>".
int parseInt(const std::string& key, const std::string& v, int lo, int hi) {
  std::string problem;
  std::optional<long long> x = penumbra::parseInteger(v, lo, hi, &problem);
  if (!x) bad(key, problem);
  return static_cast<int>(*x);
}

float parseFloat(const std::string& key, const std::string& v, float lo, float hi) {
  std::string problem;
  std::optional<double> x = penumbra::parseNumber(v, lo, hi, &problem);
  if (!x) bad(key, problem);
  return static_cast<float>(*x);
}

bool parseBool(const std::string& key, const std::string& v) {
  std::string problem;
  std::optional<bool> x = penumbra::parseBoolean(v, &problem);
  if (!x) bad(key, problem);
  return *x;
}

int parseChoice(const std::string& key, const std::string& v, const std::vector<std::string>& names) {
  std::string problem;
  std::optional<int> x = penumbra::parseChoice(v, names, &problem);
  if (!x) bad(key, problem);
  return *x;
}

const std::vector<std::string> kInteractiveMethods = {"none", "hard", "pcss", "lam", "accum"};
const std::vector<std::string> kViewModes = {"color",       "attenuation", "layer-index", "layer-count",
                                             "layer-depth", "lam-image",   "error"};

struct Entry {
  SettingKey key;
  std::function<void(ViewerSettings&, const std::string&)> set;
  std::function<Json(const ViewerSettings&)> get;
};

// The table: every key the file, --set and the tests know. Ranges match the command-line flags.
const std::vector<Entry>& entries() {
  static const std::vector<Entry> table = [] {
    std::vector<Entry> t;
    auto add = [&](const char* name, const char* help, auto set, auto get) {
      t.push_back({{name, help}, set, get});
    };
    add("method", "interactive shadows: none|hard|pcss|lam|accum",
        [](ViewerSettings& s, const std::string& v) {
          if (v == "raytrace" || v == "cbrt") bad("method", v + " is an offline method: set still-method=" + v);
          s.shadow.method = *shadow::parseMethod(kInteractiveMethods[parseChoice("method", v, kInteractiveMethods)]);
        },
        [](const ViewerSettings& s) { return Json(shadow::methodName(s.shadow.method)); });
    // Every other shadow setting from the one table (shadow/settings_schema.h): numbers and
    // booleans as JSON numbers and booleans, names (and "auto") as strings.
    for (const shadow::SettingSpec& spec : shadow::shadowSettingSpecs()) {
      if (std::string(spec.name) == "method") continue;  // above: the interactive methods only
      const shadow::SettingSpec* sp = &spec;
      t.push_back({{spec.name, std::string(spec.help) + ", " + shadow::valuesText(spec)},
                   [sp](ViewerSettings& s, const std::string& v) { shadow::setShadowSetting(s.shadow, sp->name, v); },
                   [sp](const ViewerSettings& s) {
                     const std::string v = sp->get(s.shadow);
                     if (*sp->autoWord && v == sp->autoWord) return Json(v);
                     switch (sp->kind) {
                       case shadow::SettingSpec::Kind::kInteger: return Json(std::stoll(v));
                       case shadow::SettingSpec::Kind::kNumber: return Json(std::stod(v));
                       case shadow::SettingSpec::Kind::kBoolean: return Json(v == "true");
                       case shadow::SettingSpec::Kind::kChoice: break;
                     }
                     return Json(v);
                   }});
    }
    add("still-method", "the still's tracer: cbrt|raytrace",
        [](ViewerSettings& s, const std::string& v) {
          s.stillMethod = parseChoice("still-method", v, {"cbrt", "raytrace"}) == 1 ? Method::kRaytrace : Method::kCbrt;
        },
        [](const ViewerSettings& s) { return Json(shadow::methodName(s.stillMethod)); });
    add("view", "color|attenuation|layer-index|layer-count|layer-depth|lam-image|error",
        [](ViewerSettings& s, const std::string& v) { s.view = static_cast<ViewMode>(parseChoice("view", v, kViewModes)); },
        [](const ViewerSettings& s) { return Json(viewModeName(s.view)); });
    add("layer", "LAM layer shown by the layer views, 0..15",
        [](ViewerSettings& s, const std::string& v) { s.layer = parseInt("layer", v, 0, 15); },
        [](const ViewerSettings& s) { return Json(s.layer); });
    add("exposure", "linear multiplier before display, 0.01..100",
        [](ViewerSettings& s, const std::string& v) { s.exposure = parseFloat("exposure", v, 0.01f, 100.0f); },
        [](const ViewerSettings& s) { return Json(s.exposure); });
    add("background", "linear R,G,B behind the scene where nothing is drawn, each 0..1e6 (as render --background)",
        [](ViewerSettings& s, const std::string& text) {
          // R,G,B on the command line; the settings file's JSON array [R,G,B] reads the same.
          const bool bracketed = text.size() >= 2 && text.front() == '[' && text.back() == ']';
          const std::string v = bracketed ? text.substr(1, text.size() - 2) : text;
          glm::vec3 c(0.0f);
          size_t start = 0;
          for (int i = 0; i < 3; ++i) {
            size_t comma = v.find(',', start);
            if ((i < 2) != (comma != std::string::npos)) bad("background", "expected R,G,B");
            c[i] = parseFloat("background", v.substr(start, comma == std::string::npos ? std::string::npos : comma - start),
                              0.0f, 1e6f);
            start = comma + 1;
          }
          s.background = c;
        },
        [](const ViewerSettings& s) { return Json::array({s.background.x, s.background.y, s.background.z}); });
    add("error-scale", "error heat map gain: |dATT| * scale = 1 is red, 1..100",
        [](ViewerSettings& s, const std::string& v) { s.errorScale = parseFloat("error-scale", v, 1.0f, 100.0f); },
        [](const ViewerSettings& s) { return Json(s.errorScale); });
    add("render-scale", "3-D view resolution / window resolution, 0.125..1",
        [](ViewerSettings& s, const std::string& v) { s.renderScale = parseFloat("render-scale", v, 0.125f, 1.0f); },
        [](const ViewerSettings& s) { return Json(s.renderScale); });
    add("adaptive-resolution", "lower the resolution while the view moves: true|false",
        [](ViewerSettings& s, const std::string& v) { s.adaptiveResolution = parseBool("adaptive-resolution", v); },
        [](const ViewerSettings& s) { return Json(s.adaptiveResolution); });
    add("target-fps", "what adaptive resolution aims for, 5..240",
        [](ViewerSettings& s, const std::string& v) { s.targetFps = parseFloat("target-fps", v, 5.0f, 240.0f); },
        [](const ViewerSettings& s) { return Json(s.targetFps); });
    add("rebuild-budget-ms", "progressive LAM rebuild budget per frame (ms), 1..1000",
        [](ViewerSettings& s, const std::string& v) { s.rebuildBudgetMs = parseFloat("rebuild-budget-ms", v, 1.0f, 1000.0f); },
        [](const ViewerSettings& s) { return Json(s.rebuildBudgetMs); });
    add("camera-speed", "walk speed multiplier, 0.01..100",
        [](ViewerSettings& s, const std::string& v) { s.cameraSpeed = parseFloat("camera-speed", v, 0.01f, 100.0f); },
        [](const ViewerSettings& s) { return Json(s.cameraSpeed); });
    add("width", "window width (pixels), 16..16384",
        [](ViewerSettings& s, const std::string& v) { s.width = parseInt("width", v, 16, 16384); },
        [](const ViewerSettings& s) { return Json(s.width); });
    add("height", "window height (pixels), 16..16384",
        [](ViewerSettings& s, const std::string& v) { s.height = parseInt("height", v, 16, 16384); },
        [](const ViewerSettings& s) { return Json(s.height); });
    add("screenshot-dir", "folder for F12 screenshots and saved stills (empty: the working directory)",
        [](ViewerSettings& s, const std::string& v) { s.screenshotDir = v; },
        [](const ViewerSettings& s) { return Json(s.screenshotDir); });
    add("panels", "show the panels: true|false",
        [](ViewerSettings& s, const std::string& v) { s.panels = parseBool("panels", v); },
        [](const ViewerSettings& s) { return Json(s.panels); });
    return t;
  }();
  return table;
}

const Entry& find(const std::string& key) {
  for (const Entry& e : entries())
    if (key == e.key.name) return e;
  throw InputError(key + ": unknown setting (penumbra view --help lists them)");
}

// A JSON value as the text --set would take.
std::string asText(const Json& v) {
  if (v.is_string()) return v.get<std::string>();
  if (v.is_boolean()) return v.get<bool>() ? "true" : "false";
  return v.dump();
}

}  // namespace

const char* viewModeName(ViewMode m) { return kViewModes.at(static_cast<size_t>(m)).c_str(); }

const std::vector<SettingKey>& settingKeys() {
  static const std::vector<SettingKey> keys = [] {
    std::vector<SettingKey> k;
    for (const Entry& e : entries()) k.push_back(e.key);
    return k;
  }();
  return keys;
}

// "light.I.<name>": the settings table's per-light rows (shadow::lightSettingSpecs), for this
// session only (a scene's light indices mean nothing in another scene, so the settings file
// does not keep them).
void setSetting(ViewerSettings& s, const std::string& key, const std::string& value) {
  if (std::optional<shadow::LightSettingKey> k = shadow::parseLightSettingKey(key)) {
    shadow::setLightSetting(s.shadow, k->light, *k->spec, value);
    return;
  }
  find(key).set(s, value);
}

nlohmann::json getSetting(const ViewerSettings& s, const std::string& key) {
  if (std::optional<shadow::LightSettingKey> k = shadow::parseLightSettingKey(key))
    return Json(k->spec->get(s.shadow, k->light));
  return find(key).get(s);
}

void applySetArgument(ViewerSettings& s, const std::string& arg) {
  size_t eq = arg.find('=');
  if (eq == std::string::npos || eq == 0) throw InputError("--set " + arg + ": expected key=value");
  try {
    setSetting(s, arg.substr(0, eq), arg.substr(eq + 1));
  } catch (const InputError& e) {
    throw InputError("--set " + arg + ": " + e.what());
  }
}

nlohmann::json toJson(const ViewerSettings& s) {
  Json j = Json::object();
  for (const Entry& e : entries()) j[e.key.name] = e.get(s);
  return j;
}

std::vector<std::string> applyJson(ViewerSettings& s, const nlohmann::json& j) {
  std::vector<std::string> warnings;
  if (!j.is_object()) return {"settings: not a JSON object"};
  for (auto it = j.begin(); it != j.end(); ++it) {
    try {
      setSetting(s, it.key(), asText(it.value()));
    } catch (const InputError& e) {
      warnings.push_back(e.what());
    }
  }
  return warnings;
}

std::string defaultSettingsPath() {
  namespace fs = std::filesystem;
  const char* xdg = std::getenv("XDG_CONFIG_HOME");
  if (xdg && *xdg) return (fs::path(xdg) / "penumbra" / "settings.json").string();
  const char* home = std::getenv("HOME");
  if (home && *home) return (fs::path(home) / ".config" / "penumbra" / "settings.json").string();
  return "";
}

std::vector<std::string> loadSettingsFile(const std::string& path, ViewerSettings& s) {
  std::error_code ec;
  if (path.empty() || !std::filesystem::exists(std::filesystem::symlink_status(path, ec))) return {};
  std::string text;
  try {
    text = readInputFile(path);  // regular files only: a FIFO must not block the start
    checkJsonDepth(path, text);
  } catch (const InputError& e) {
    return {std::string(e.what()) + "; using defaults"};
  }
  Json j = Json::parse(text, nullptr, false);
  if (j.is_discarded()) return {path + ": not valid JSON; using defaults"};
  std::vector<std::string> w = applyJson(s, j);
  for (std::string& m : w) m = path + ": " + m;
  return w;
}

void saveSettingsFile(const std::string& path, const ViewerSettings& s) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (fs::path(path).has_parent_path()) fs::create_directories(fs::path(path).parent_path(), ec);
  if (ec) throw InputError(path + ": cannot create its folder: " + ec.message());
  writeTextAtomically(path, toJson(s).dump(2) + "\n");
}

}  // namespace penumbra::ui
