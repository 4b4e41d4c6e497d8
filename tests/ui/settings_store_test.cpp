// The previewer's settings: every key round-trips, bad keys and values fail with one line
// naming them, the file survives junk, and --set parses key=value.
#include <gtest/gtest.h>

#include <cctype>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "core/error.h"
#include "ui/settings_store.h"

namespace fs = std::filesystem;
using namespace penumbra;
using ui::ViewerSettings;

namespace {

// The bounds "lo..hi" at the end of a key's help line (hi may be written 2^31-1), if any.
bool helpRange(const std::string& help, double& lo, double& hi) {
  const size_t dots = help.rfind("..");
  if (dots == std::string::npos) return false;
  size_t start = dots;
  while (start > 0 && (std::isdigit(static_cast<unsigned char>(help[start - 1])) || help[start - 1] == '.' ||
                       help[start - 1] == '-' || help[start - 1] == 'e'))
    --start;
  const std::string low = help.substr(start, dots - start);  // strtod alone would take "1." of "1..2"
  char* end = nullptr;
  lo = std::strtod(low.c_str(), &end);
  if (low.empty() || *end != '\0') return false;
  const char* h = help.c_str() + dots + 2;
  hi = std::strtod(h, &end);
  if (end == h) return false;
  if (*end == '^') {  // a^b-c
    const char* e = end + 1;
    hi = std::pow(hi, std::strtod(e, &end));
    if (*end == '-') hi -= std::strtod(end + 1, &end);
  }
  return true;
}

// Texts for `key` that setSetting might take and that differ from `def`, its default value as
// JSON, derived from the value's type and the key's help line alone: a boolean flipped; a
// number moved within the help's lo..hi range; for a name, every word of the help (its
// a|b|c list among them), then numbers; an array with every element changed. Empty when
// the type is none of these (the test then fails: teach it the new kind of key).
std::vector<std::string> otherValues(const nlohmann::json& def, const std::string& help) {
  std::vector<std::string> out;
  auto number = [](double v) {
    std::ostringstream o;
    o.precision(9);
    o << v;
    return o.str();
  };
  double lo = 0.0, hi = 0.0;
  const bool ranged = helpRange(help, lo, hi);
  if (def.is_boolean()) {
    out.push_back(def.get<bool>() ? "false" : "true");
  } else if (def.is_number_integer() || def.is_number_unsigned()) {
    const double d = def.get<double>();
    for (double v : {d + 1.0, d - 1.0, lo, hi, d * 2.0})
      if (v != d && (!ranged || (v >= lo && v <= hi))) out.push_back(number(v));
  } else if (def.is_number_float()) {
    const double d = def.get<double>();
    for (double v : {0.5 * (d + hi), 0.5 * (d + lo), lo, hi, d + 1.0, d * 2.0})
      if (v != d && (!ranged || (v >= lo && v <= hi))) out.push_back(number(v));
  } else if (def.is_string()) {
    std::string word;
    for (char c : help + " ") {
      if (std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_') {
        word += c;
      } else if (!word.empty()) {
        if (word != def.get<std::string>()) out.push_back(word);
        word.clear();
      }
    }
    for (const char* v : {"0.5", "2", "penumbra-test-value"}) out.emplace_back(v);
  } else if (def.is_array() && !def.empty()) {
    std::string joined;
    for (size_t i = 0; i < def.size(); ++i) {
      if (!def[i].is_number()) return {};
      joined += (i ? "," : "") + number(def[i].get<double>() + 0.25 * double(i + 1));
    }
    out.push_back(joined);
  }
  return out;
}

}  // namespace

// Every key of ui::settingKeys(), each set to a value other than its default (derived from the
// default's type and the help line, so a new key is covered without editing this test):
// setting it changes that key and no other, and every value survives toJson -> applyJson ->
// getSetting. A key whose setter or getter does not work, or that the JSON drops, fails.
TEST(SettingsStore, EveryKeyRoundTripsThroughJson) {
  const ViewerSettings defaults;
  ViewerSettings s;
  std::map<std::string, nlohmann::json> expected;
  for (const ui::SettingKey& k : ui::settingKeys()) {
    const nlohmann::json def = ui::getSetting(defaults, k.name);
    bool set = false;
    for (const std::string& v : otherValues(def, k.help)) {
      ViewerSettings one;
      try {
        ui::setSetting(one, k.name, v);
      } catch (const InputError&) {
        continue;  // not a value this key takes: the next candidate
      }
      const nlohmann::json got = ui::getSetting(one, k.name);
      if (got == def) continue;  // taken, but it is the default again (e.g. rounding)
      for (const ui::SettingKey& other : ui::settingKeys()) {
        if (other.name == k.name) continue;
        EXPECT_EQ(ui::getSetting(one, other.name), ui::getSetting(defaults, other.name))
            << "setting " << k.name << "=" << v << " changed " << other.name;
      }
      ui::setSetting(s, k.name, v);
      expected[k.name] = got;
      set = true;
      break;
    }
    EXPECT_TRUE(set) << k.name << " (default " << def.dump() << ", help '" << k.help
                     << "'): no value other than the default could be set";
  }
  ASSERT_EQ(expected.size(), ui::settingKeys().size());
  nlohmann::json j = ui::toJson(s);
  EXPECT_EQ(j.size(), ui::settingKeys().size());
  ViewerSettings t;
  EXPECT_TRUE(ui::applyJson(t, j).empty());
  EXPECT_EQ(ui::toJson(t), j);
  for (const auto& [key, value] : expected) {
    EXPECT_EQ(ui::getSetting(s, key), value) << key;
    EXPECT_EQ(ui::getSetting(t, key), value) << key << " did not survive the JSON";
    EXPECT_NE(ui::getSetting(t, key), ui::getSetting(defaults, key)) << key << " is back to its default";
  }

  // The struct fields behind some of the keys, set by name.
  ui::setSetting(s, "light-samples", "32");
  ui::setSetting(s, "bias", "0.02");
  ui::setSetting(s, "method", "accum");
  ui::setSetting(s, "view", "layer-depth");
  ui::setSetting(s, "still-method", "raytrace");
  ui::setSetting(s, "screenshot-dir", "/tmp/shots");
  ui::setSetting(s, "adaptive-resolution", "false");
  ui::setSetting(s, "background", "0.25,0.5,2");
  j = ui::toJson(s);
  EXPECT_EQ(j.size(), ui::settingKeys().size());
  t = ViewerSettings();
  EXPECT_TRUE(ui::applyJson(t, j).empty());
  EXPECT_EQ(ui::toJson(t), j);
  EXPECT_EQ(t.shadow.lightSamples, 32);
  EXPECT_FLOAT_EQ(t.shadow.bias, 0.02f);
  EXPECT_EQ(t.shadow.method, shadow::Method::kAccum);
  EXPECT_EQ(t.view, ui::ViewMode::kLayerDepth);
  EXPECT_EQ(t.stillMethod, shadow::Method::kRaytrace);
  EXPECT_EQ(t.screenshotDir, "/tmp/shots");
  EXPECT_FALSE(t.adaptiveResolution);
  EXPECT_EQ(t.background, glm::vec3(0.25f, 0.5f, 2.0f));
  for (const char* bad : {"1,2", "1,2,3,4", "a,b,c", "-1,0,0", "nan,0,0"})
    EXPECT_THROW(ui::setSetting(t, "background", bad), InputError) << bad;
}

TEST(SettingsStore, KeysAreTheFlagNames) {
  for (const char* k : {"method", "light-samples", "lam-size", "bias", "max-layers", "lam-weighting", "light-cells",
                        "depth-images", "depth-image-size", "tracer", "coherence", "seed", "exposure"}) {
    ViewerSettings s;
    EXPECT_NO_THROW(ui::getSetting(s, k)) << k;
  }
}

TEST(SettingsStore, AutoBiasIsANameNotANumber) {
  ViewerSettings s;
  EXPECT_EQ(ui::getSetting(s, "bias"), "auto");
  ui::setSetting(s, "bias", "0.5");
  ui::setSetting(s, "bias", "auto");
  EXPECT_LT(s.shadow.bias, 0.0f);
}

TEST(SettingsStore, BadKeysAndValuesNameThemselves) {
  ViewerSettings s;
  auto message = [&](const std::string& arg) {
    try {
      ui::applySetArgument(s, arg);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message("nope=1").find("nope: unknown setting"), std::string::npos);
  EXPECT_NE(message("light-samples=0").find("outside 1..1024"), std::string::npos);
  EXPECT_NE(message("light-samples=12x").find("not an integer"), std::string::npos);
  EXPECT_NE(message("exposure=abc").find("not a number"), std::string::npos);
  EXPECT_NE(message("method=cbrt").find("still-method"), std::string::npos);
  EXPECT_NE(message("view=sideways").find("not one of"), std::string::npos);
  EXPECT_NE(message("light-samples").find("expected key=value"), std::string::npos);
  for (const std::string& m : {message("nope=1"), message("lam-size=1")}) {
    EXPECT_EQ(m.find('\n'), std::string::npos) << m;
    EXPECT_EQ(m.rfind("--set ", 0), 0u) << m;
  }
  EXPECT_EQ(s.shadow.lightSamples, ViewerSettings().shadow.lightSamples);  // failed sets change nothing
}

TEST(SettingsStore, JunkInTheFileIsSkippedWithWarnings) {
  ViewerSettings s;
  nlohmann::json j = {{"light-samples", 8}, {"lam-size", "huge"}, {"from-the-future", 1}};
  std::vector<std::string> w = ui::applyJson(s, j);
  EXPECT_EQ(w.size(), 2u);
  EXPECT_EQ(s.shadow.lightSamples, 8);
  EXPECT_EQ(s.shadow.lamSize, ViewerSettings().shadow.lamSize);
}

TEST(SettingsStore, FileRoundTripAndBadFiles) {
  fs::path dir = fs::temp_directory_path() / ("penumbra_settings_test_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  const std::string path = (dir / "penumbra" / "settings.json").string();
  ViewerSettings s;
  s.shadow.maxLayers = 7;
  s.exposure = 2.5f;
  ui::saveSettingsFile(path, s);  // makes the folder
  ViewerSettings t;
  EXPECT_TRUE(ui::loadSettingsFile(path, t).empty());
  EXPECT_EQ(t.shadow.maxLayers, 7);
  EXPECT_FLOAT_EQ(t.exposure, 2.5f);
  std::ofstream(path) << "{ not json";
  ViewerSettings u;
  std::vector<std::string> w = ui::loadSettingsFile(path, u);
  ASSERT_EQ(w.size(), 1u);
  EXPECT_NE(w[0].find("not valid JSON"), std::string::npos);
  EXPECT_TRUE(ui::loadSettingsFile((dir / "missing.json").string(), u).empty());
  fs::remove_all(dir);
}

TEST(SettingsStore, DefaultPathFollowsXdg) {
  const char* old = std::getenv("XDG_CONFIG_HOME");
  std::string saved = old ? old : "";
  ::setenv("XDG_CONFIG_HOME", "/tmp/xdg-test", 1);
  EXPECT_EQ(ui::defaultSettingsPath(), "/tmp/xdg-test/penumbra/settings.json");
  ::unsetenv("XDG_CONFIG_HOME");
  if (std::getenv("HOME")) {
    EXPECT_NE(ui::defaultSettingsPath().find("/.config/penumbra/settings.json"), std::string::npos);
  }
  if (old) ::setenv("XDG_CONFIG_HOME", saved.c_str(), 1);
}

namespace penumbra {
// Per-light modes (light.I.mode) are set and read back by --set for the session and left out
// of the settings file; lam-budget is an ordinary key.
TEST(SettingsStore, LightModesAreSessionSettingsAndTheBudgetAKey) {
  ui::ViewerSettings s;
  EXPECT_EQ(ui::getSetting(s, "light.3.mode"), "scene");
  ui::applySetArgument(s, "light.3.mode=hard");
  ui::applySetArgument(s, "light.0.mode=off");
  EXPECT_EQ(s.shadow.lightModes.at(3), scene::ShadowMode::kHard);
  EXPECT_EQ(ui::getSetting(s, "light.0.mode"), "off");
  EXPECT_FALSE(ui::toJson(s).contains("light.3.mode"));
  EXPECT_THROW(ui::applySetArgument(s, "light.3.mode=blurry"), InputError);
  EXPECT_THROW(ui::applySetArgument(s, "light.x.mode=hard"), InputError);
  EXPECT_THROW(ui::applySetArgument(s, "light..mode=hard"), InputError);
  EXPECT_THROW(ui::applySetArgument(s, "light.3.bogus=hard"), InputError);
  ui::applySetArgument(s, "light.3.mode=scene");  // back to the scene file's
  EXPECT_EQ(s.shadow.lightModes.count(3), 0u);
  ui::applySetArgument(s, "lam-budget=64");
  EXPECT_EQ(s.shadow.lamBudgetMiB, 64);
  EXPECT_THROW(ui::applySetArgument(s, "lam-budget=0"), InputError);
}
}  // namespace penumbra
