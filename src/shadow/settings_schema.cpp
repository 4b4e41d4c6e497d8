// The shadow settings table, its checks and the Markdown it prints.
#include "shadow/settings_schema.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/error.h"
#include "core/parse.h"

namespace penumbra::shadow {

namespace {

using Kind = SettingSpec::Kind;

std::string number(double x) {
  std::ostringstream o;
  o.precision(9);
  o << x;
  return o.str();
}

int asInt(const std::string& v) { return static_cast<int>(std::stoll(v)); }
bool asBool(const std::string& v) { return v == "true" || v == "on" || v == "1" || v == "yes"; }

std::vector<SettingSpec> makeTable() {
  std::vector<SettingSpec> t;
  auto integer = [&](const char* name, const char* help, double lo, double hi, const char* unit, bool pre,
                     std::string (*get)(const ShadowSettings&), void (*set)(ShadowSettings&, const std::string&)) {
    SettingSpec s{name, help, Kind::kInteger, lo, hi, {}, unit, pre, "", get, set};
    t.push_back(s);
  };
  auto choice = [&](const char* name, const char* help, std::vector<std::string> names, bool pre,
                    std::string (*get)(const ShadowSettings&), void (*set)(ShadowSettings&, const std::string&)) {
    SettingSpec s{name, help, Kind::kChoice, 0, 0, std::move(names), "", pre, "", get, set};
    t.push_back(s);
  };
  auto boolean = [&](const char* name, const char* help, bool pre, std::string (*get)(const ShadowSettings&),
                     void (*set)(ShadowSettings&, const std::string&)) {
    SettingSpec s{name, help, Kind::kBoolean, 0, 0, {}, "", pre, "", get, set};
    t.push_back(s);
  };
  choice("method", "the shadow method", {"none", "hard", "pcss", "lam", "accum", "raytrace", "cbrt"}, true,
         [](const ShadowSettings& s) { return std::string(methodName(s.method)); },
         [](ShadowSettings& s, const std::string& v) { s.method = *parseMethod(v); });
  integer("light-samples", "light samples N for `lam` and `accum`; N = 1 is the light's centre", 1, 1024, "", true,
          [](const ShadowSettings& s) { return std::to_string(s.lightSamples); },
          [](ShadowSettings& s, const std::string& v) { s.lightSamples = asInt(v); });
  integer("lam-size", "resolution of every light view: LAM, shadow maps, accumulation", 16, 8192, "texels", true,
          [](const ShadowSettings& s) { return std::to_string(s.lamSize); },
          [](ShadowSettings& s, const std::string& v) { s.lamSize = asInt(v); });
  {
    SettingSpec b{"bias", "epsilon at the reference depth (Epsilon and bias); auto: derived from the scene and texel size",
                  Kind::kNumber, 0.0, 1e9, {}, "metres", true, "auto",
                  [](const ShadowSettings& s) { return s.bias < 0.0f ? std::string("auto") : number(s.bias); },
                  [](ShadowSettings& s, const std::string& v) { s.bias = v == "auto" ? -1.0f : std::stof(v); }};
    t.push_back(b);
  }
  integer("max-layers", "LAM layers per texel", 1, 16, "", true,
          [](const ShadowSettings& s) { return std::to_string(s.maxLayers); },
          [](ShadowSettings& s, const std::string& v) { s.maxLayers = asInt(v); });
  choice("lam-weighting", "LAM votes: uniform (the paper's ATT) or irradiance (weighted by cos_i cos_l / r^2)",
         {"uniform", "irradiance"}, true,
         [](const ShadowSettings& s) {
           return std::string(s.weighting == LamWeighting::kIrradiance ? "irradiance" : "uniform");
         },
         [](ShadowSettings& s, const std::string& v) {
           s.weighting = v == "irradiance" ? LamWeighting::kIrradiance : LamWeighting::kUniform;
         });
  integer("light-cells", "K: K x K light cells for `raytrace` and `cbrt`", 1, 64, "", false,
          [](const ShadowSettings& s) { return std::to_string(s.lightCells); },
          [](ShadowSettings& s, const std::string& v) { s.lightCells = asInt(v); });
  integer("depth-images", "CBRT's depth images (its image tracer)", 1, 16, "", false,
          [](const ShadowSettings& s) { return std::to_string(s.depthImages); },
          [](ShadowSettings& s, const std::string& v) { s.depthImages = asInt(v); });
  integer("depth-image-size", "CBRT's depth image resolution", 16, 8192, "texels", false,
          [](const ShadowSettings& s) { return std::to_string(s.depthImageSize); },
          [](ShadowSettings& s, const std::string& v) { s.depthImageSize = asInt(v); });
  choice("tracer", "CBRT's tracer: Embree, or the paper's depth images", {"image", "embree"}, false,
         [](const ShadowSettings& s) { return std::string(s.embreeTracer ? "embree" : "image"); },
         [](ShadowSettings& s, const std::string& v) { s.embreeTracer = v == "embree"; });
  choice("coherence", "CBRT's coherence sampler (off: every cell traced)", {"on", "off"}, false,
         [](const ShadowSettings& s) { return std::string(s.coherence ? "on" : "off"); },
         [](ShadowSettings& s, const std::string& v) { s.coherence = v == "on"; });
  integer("seed", "sample pattern (every method is deterministic for a seed)", 0, 2147483647, "", true,
          [](const ShadowSettings& s) { return std::to_string(s.seed); },
          [](ShadowSettings& s, const std::string& v) { s.seed = static_cast<uint32_t>(std::stoll(v)); });
  boolean("single-view", "one view per light point even where a room needs a hemicube's faces", true,
          [](const ShadowSettings& s) { return std::string(s.singleView ? "true" : "false"); },
          [](ShadowSettings& s, const std::string& v) { s.singleView = asBool(v); });
  integer("lam-budget", "GPU memory for all LAMs together: over it, the least important lights' LAMs get coarser first",
          1, 1 << 20, "MiB", true, [](const ShadowSettings& s) { return std::to_string(s.lamBudgetMiB); },
          [](ShadowSettings& s, const std::string& v) { s.lamBudgetMiB = asInt(v); });
  return t;
}

}  // namespace

const std::vector<SettingSpec>& shadowSettingSpecs() {
  static const std::vector<SettingSpec> table = makeTable();
  return table;
}

const SettingSpec* findShadowSetting(const std::string& name) {
  for (const SettingSpec& s : shadowSettingSpecs())
    if (name == s.name) return &s;
  return nullptr;
}

std::string checkSetting(const SettingSpec& spec, const std::string& value) {
  std::string problem;
  if (*spec.autoWord && value == spec.autoWord) return "";
  switch (spec.kind) {
    case Kind::kInteger:
      parseInteger(value, static_cast<long long>(spec.lo), static_cast<long long>(spec.hi), &problem);
      break;
    case Kind::kNumber: parseNumber(value, spec.lo, spec.hi, &problem); break;
    case Kind::kBoolean: parseBoolean(value, &problem); break;
    case Kind::kChoice: parseChoice(value, spec.choices, &problem); break;
  }
  return problem;
}

void setShadowSetting(ShadowSettings& s, const std::string& name, const std::string& value) {
  const SettingSpec* spec = findShadowSetting(name);
  if (!spec) throw InputError(name + ": unknown setting");
  std::string problem = checkSetting(*spec, value);
  if (!problem.empty()) throw InputError(name + ": " + problem);
  spec->set(s, value);
}

std::string valuesText(const SettingSpec& spec) {
  switch (spec.kind) {
    case Kind::kInteger:
    case Kind::kNumber: {
      std::string r = rangeText(spec.lo, spec.hi);
      if (*spec.unit) r += std::string(" ") + spec.unit;
      if (*spec.autoWord) r += std::string(" or ") + spec.autoWord;
      return r;
    }
    case Kind::kBoolean: return "true|false";
    case Kind::kChoice: {
      std::string all;
      for (const std::string& c : spec.choices) all += (all.empty() ? "" : "|") + c;
      return all;
    }
  }
  return "";
}

const std::vector<LightSettingSpec>& lightSettingSpecs() {
  static const std::vector<LightSettingSpec> table = [] {
    std::vector<LightSettingSpec> t;
    LightSettingSpec mode;
    mode.value = SettingSpec{"mode", "light I's shadow mode; scene: the scene file's `shadow_mode` (Scenes)",
                             Kind::kChoice, 0, 0, {"scene", "auto", "soft", "hard", "off"}, "", true, "",
                             nullptr, nullptr};
    mode.get = [](const ShadowSettings& s, int light) {
      auto it = s.lightModes.find(light);
      return std::string(it == s.lightModes.end() ? "scene" : scene::shadowModeName(it->second));
    };
    mode.set = [](ShadowSettings& s, int light, const std::string& v) {
      if (v == "scene") s.lightModes.erase(light);
      else s.lightModes[light] = *scene::parseShadowMode(v);
    };
    mode.lights = [](const ShadowSettings& s) {
      std::vector<int> l;
      for (const auto& [i, m] : s.lightModes) l.push_back(i);
      return l;
    };
    t.push_back(mode);
    return t;
  }();
  return table;
}

std::optional<LightSettingKey> parseLightSettingKey(const std::string& key) {
  const std::string head = "light.";
  if (key.compare(0, head.size(), head) != 0) return std::nullopt;
  const size_t dot = key.find('.', head.size());
  if (dot == std::string::npos) return std::nullopt;
  const std::string digits = key.substr(head.size(), dot - head.size());
  if (digits.empty() || digits.size() > 7 || digits.find_first_not_of("0123456789") != std::string::npos)
    return std::nullopt;
  const int light = std::stoi(digits);
  if (light > kMaxLightIndex) return std::nullopt;
  const std::string name = key.substr(dot + 1);
  for (const LightSettingSpec& spec : lightSettingSpecs())
    if (name == spec.value.name) return LightSettingKey{light, &spec};
  return std::nullopt;
}

void setLightSetting(ShadowSettings& s, int light, const LightSettingSpec& spec, const std::string& value) {
  const std::string key = "light." + std::to_string(light) + "." + spec.value.name;
  if (light < 0 || light > kMaxLightIndex) throw InputError(key + ": no such light index");
  const std::string problem = checkSetting(spec.value, value);
  if (!problem.empty()) throw InputError(key + ": " + problem);
  spec.set(s, light, value);
}

void applyLightSettingArgument(ShadowSettings& s, const LightSettingSpec& spec, const std::string& arg) {
  const std::string flag = std::string("--light-") + spec.value.name + " " + arg;
  const size_t eq = arg.find('=');
  std::string problem;
  const std::optional<long long> light =
      eq == std::string::npos ? std::nullopt : parseInteger(arg.substr(0, eq), 0, kMaxLightIndex, &problem);
  if (!light) throw InputError(flag + ": expected I=" + valuesText(spec.value) + " with I a light index");
  problem = checkSetting(spec.value, arg.substr(eq + 1));
  if (!problem.empty()) throw InputError(flag + ": " + problem);
  spec.set(s, static_cast<int>(*light), arg.substr(eq + 1));
}

void applyLightSettingArgument(ShadowSettings& s, const std::string& name, const std::string& arg) {
  for (const LightSettingSpec& spec : lightSettingSpecs())
    if (name == spec.value.name) return applyLightSettingArgument(s, spec, arg);
  throw InputError("--light-" + name + ": unknown per-light setting");
}

void applyLightSettingArguments(ShadowSettings& s, const std::vector<std::pair<std::string, std::string>>& args) {
  std::vector<std::string> seen;  // "<name> <I>": I is plain decimal once applied, so text compares
  for (const auto& [name, arg] : args) {
    applyLightSettingArgument(s, name, arg);
    const std::string light = arg.substr(0, arg.find('='));
    const std::string key = name + " " + light;
    if (std::find(seen.begin(), seen.end(), key) != seen.end())
      throw InputError("--light-" + name + " " + arg + ": light " + light + "'s " + name + " is given twice");
    seen.push_back(key);
  }
}

std::vector<int> lightsWithSettings(const ShadowSettings& s) {
  std::vector<int> all;
  for (const LightSettingSpec& spec : lightSettingSpecs())
    for (int l : spec.lights(s)) all.push_back(l);
  std::sort(all.begin(), all.end());
  all.erase(std::unique(all.begin(), all.end()), all.end());
  return all;
}

bool precomputeSettingsDiffer(const ShadowSettings& a, const ShadowSettings& b) {
  for (const SettingSpec& s : shadowSettingSpecs())
    if (s.precompute && s.get(a) != s.get(b)) return true;
  std::vector<int> lights = lightsWithSettings(a), more = lightsWithSettings(b);
  lights.insert(lights.end(), more.begin(), more.end());
  for (const LightSettingSpec& s : lightSettingSpecs())
    for (int l : lights)
      if (s.value.precompute && s.get(a, l) != s.get(b, l)) return true;
  return false;
}

std::string settingsMarkdown() {
  std::ostringstream o;
  const ShadowSettings defaults;
  o << "| flag | meaning | values | default |\n| --- | --- | --- | --- |\n";
  for (const SettingSpec& s : shadowSettingSpecs()) {
    o << "| `--" << s.name << (s.kind == Kind::kBoolean ? "" : " V") << "` | " << s.help << " | ";
    std::string values = s.kind == Kind::kBoolean ? std::string("a flag (`--set ") + s.name + "=true`)" : valuesText(s);
    for (size_t i = values.find('|'); i != std::string::npos; i = values.find('|', i + 2)) values.insert(i, "\\");
    o << values;
    o << " | " << s.get(defaults) << " |\n";
  }
  for (const LightSettingSpec& s : lightSettingSpecs()) {
    std::string values = valuesText(s.value);
    for (size_t i = values.find('|'); i != std::string::npos; i = values.find('|', i + 2)) values.insert(i, "\\");
    o << "| `--light-" << s.value.name << " I=V` (repeatable; `--set light.I." << s.value.name << "=V`) | "
      << s.value.help << " | " << values << " | " << s.get(defaults, 0) << " |\n";
  }
  return o.str();
}

}  // namespace penumbra::shadow
