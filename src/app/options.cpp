// Shadow-method flags.
#include "app/options.h"

#include <cstdlib>

#include "core/error.h"
#include "core/parse.h"
#include "shadow/settings_schema.h"

namespace penumbra::app {

CLI::Validator integerIn(long long lo, long long hi) {
  return CLI::Validator(
      [lo, hi](std::string& v) -> std::string {
        std::string problem;
        parseInteger(v, lo, hi, &problem);
        return problem;
      },
      "INT in " + rangeText(double(lo), double(hi)));
}

CLI::Validator numberIn(double lo, double hi) {
  return CLI::Validator(
      [lo, hi](std::string& v) -> std::string {
        std::string problem;
        parseNumber(v, lo, hi, &problem);
        return problem;
      },
      "NUMBER in " + rangeText(lo, hi));
}

OutputKind RenderOptions::output() const {
  if (outputName == "attenuation") return OutputKind::kAttenuation;
  if (outputName == "irradiance-ratio") return OutputKind::kIrradianceRatio;
  return OutputKind::kColor;
}

void addShadowOptions(CLI::App& cmd, RenderOptions& o) {
  const shadow::ShadowSettings defaults;
  for (const shadow::SettingSpec& spec : shadow::shadowSettingSpecs()) {
    const std::string name = spec.name;
    const std::string help = std::string(spec.help) + " (" + shadow::valuesText(spec) + ")";
    if (spec.kind == shadow::SettingSpec::Kind::kBoolean) {
      cmd.add_flag_callback("--" + name, [&o, name] { o.shadowArgs.emplace_back(name, "true"); }, help);
      continue;
    }
    const shadow::SettingSpec* sp = &spec;
    cmd.add_option_function<std::string>(
           "--" + name, [&o, name](const std::string& v) { o.shadowArgs.emplace_back(name, v); }, help)
        ->check(CLI::Validator([sp](std::string& v) { return shadow::checkSetting(*sp, v); }, shadow::valuesText(spec)))
        ->default_str(spec.get(defaults));
  }
  cmd.add_option("--light-mode", o.lightModeArgs,
                 "I=auto|soft|hard|off: light I's shadow mode, over the scene file's \"shadow_mode\" (repeatable)");
}

void checkLightIndices(const RenderOptions& o, size_t lightCount) {
  for (const auto& [i, mode] : o.shadow.lightModes)
    if (i >= static_cast<int>(lightCount))
      throw InputError("--light-mode: light " + std::to_string(i) + " does not exist (the scene has " +
                       std::to_string(lightCount) + " lights)");
  if (o.light >= static_cast<int>(lightCount))
    throw InputError("--light: light " + std::to_string(o.light) + " does not exist (the scene has " +
                     std::to_string(lightCount) + " lights)");
}

void finishShadowOptions(RenderOptions& o) {
  for (const auto& [name, value] : o.shadowArgs) {
    try {
      shadow::setShadowSetting(o.shadow, name, value);
    } catch (const InputError& e) {
      throw InputError("--" + std::string(e.what()));
    }
  }
  for (const std::string& a : o.lightModeArgs) {
    const size_t eq = a.find('=');
    const std::string index = a.substr(0, eq);
    char* end = nullptr;
    long i = eq == std::string::npos || index.empty() ? -1 : std::strtol(index.c_str(), &end, 10);
    std::optional<scene::ShadowMode> mode =
        eq == std::string::npos ? std::nullopt : scene::parseShadowMode(a.substr(eq + 1));
    if (i < 0 || i > 1000000 || (end && *end != '\0') || !mode)
      throw InputError("--light-mode " + a + ": expected I=auto|soft|hard|off with I a light index");
    o.shadow.lightModes[static_cast<int>(i)] = *mode;
  }
}

}  // namespace penumbra::app
