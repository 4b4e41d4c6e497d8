// The one table of shadow settings: each one's name (the flag without "--", the --set key and
// the settings file's key), help, kind and range or choices, unit, default and whether a change
// invalidates the renderer's precompute. The command line, --set, the settings file, the
// previewer's slider ranges, Renderer::setSettings and `penumbra flags` (the README's table)
// all read it: adding a setting is one row here plus its use.
#pragma once
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "shadow/settings.h"

namespace penumbra::shadow {

struct SettingSpec {
  enum class Kind { kInteger, kNumber, kBoolean, kChoice };
  const char* name;
  const char* help;
  Kind kind;
  double lo = 0.0, hi = 0.0;         // kInteger, kNumber: the accepted range
  std::vector<std::string> choices;  // kChoice: the accepted names
  const char* unit = "";             // "texels", "metres", "MiB" or ""
  bool precompute = true;            // a change invalidates the precompute (false: CPU traces only)
  const char* autoWord = "";         // a word accepted besides the range ("auto": derived), or ""
  std::string (*get)(const ShadowSettings&) = nullptr;              // its value as text `set` takes
  void (*set)(ShadowSettings&, const std::string& checked) = nullptr;  // a value checkSetting passed
};

const std::vector<SettingSpec>& shadowSettingSpecs();

// The table's per-light rows: light I's value of `value.name` is the key "light.I.<name>" in
// --set, the previewer and `setLightSetting`, and "--light-<name> I=V" on the command line. A
// light without a value follows its scene file. `value` describes the values as a scalar row
// does (its get and set are null); these rows are not kept in the settings file (a scene's
// light indices mean nothing in another scene).
struct LightSettingSpec {
  SettingSpec value;
  std::string (*get)(const ShadowSettings&, int light) = nullptr;
  void (*set)(ShadowSettings&, int light, const std::string& checked) = nullptr;
  // The lights that have a value of this row.
  std::vector<int> (*lights)(const ShadowSettings&) = nullptr;
};
const std::vector<LightSettingSpec>& lightSettingSpecs();
// "light.I.<name>" split into light I and its row; nullopt when `key` is not of that form or
// names no per-light row. I is at most kMaxLightIndex.
inline constexpr int kMaxLightIndex = 1000000;
struct LightSettingKey {
  int light = 0;
  const LightSettingSpec* spec = nullptr;
};
std::optional<LightSettingKey> parseLightSettingKey(const std::string& key);
// Checks and sets light `light`'s value; throws InputError "light.I.<name>: <problem>".
void setLightSetting(ShadowSettings& s, int light, const LightSettingSpec& spec, const std::string& value);
// The command line's "I=V" for --light-<name>; throws InputError "--light-<name> <arg>: <problem>".
void applyLightSettingArgument(ShadowSettings& s, const LightSettingSpec& spec, const std::string& arg);
// The same for the row named `name` (InputError when no row has that name).
void applyLightSettingArgument(ShadowSettings& s, const std::string& name, const std::string& arg);
// A command line's (name, "I=V") pairs in order; one light's <name> given twice is refused
// ("--light-mode 0=hard: light 0's mode is given twice"), not last-wins.
void applyLightSettingArguments(ShadowSettings& s, const std::vector<std::pair<std::string, std::string>>& args);
// Every light index any per-light row has a value for, ascending, each once.
std::vector<int> lightsWithSettings(const ShadowSettings& s);
const SettingSpec* findShadowSetting(const std::string& name);  // null: not a shadow setting
// Empty when `value` is valid for `spec`, else the problem ("5000 is outside 1..1024").
std::string checkSetting(const SettingSpec& spec, const std::string& value);
// Checks and sets; throws InputError "<name>: <problem>" (or "<name>: unknown setting").
void setShadowSetting(ShadowSettings& s, const std::string& name, const std::string& value);
// The accepted values in words: "1..1024", "none|hard|...", "true|false", "0..1e9 or auto".
std::string valuesText(const SettingSpec& spec);
// Whether a and b differ in a setting the precompute depends on (each such row, scalar or per
// light): Renderer::setSettings invalidates exactly then.
bool precomputeSettingsDiffer(const ShadowSettings& a, const ShadowSettings& b);
// The table as Markdown, one row per setting (flag, meaning and values, default), the
// per-light rows last: the README's "Shadow flags" table, printed by `penumbra flags`.
std::string settingsMarkdown();

}  // namespace penumbra::shadow
