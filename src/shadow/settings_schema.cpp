// The shadow settings table, its checks and the Markdown it prints.
#include "shadow/settings_schema.h"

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
  boolean("keep-samples", "keep N where the plan would use fewer (The render plan)", true,
          [](const ShadowSettings& s) { return std::string(s.keepSamples ? "true" : "false"); },
          [](ShadowSettings& s, const std::string& v) { s.keepSamples = asBool(v); });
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

bool precomputeSettingsDiffer(const ShadowSettings& a, const ShadowSettings& b) {
  for (const SettingSpec& s : shadowSettingSpecs())
    if (s.precompute && s.get(a) != s.get(b)) return true;
  return a.lightModes != b.lightModes;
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
  return o.str();
}

}  // namespace penumbra::shadow
