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
  for (const shadow::LightSettingSpec& spec : shadow::lightSettingSpecs()) {
    const std::string name = spec.value.name;
    cmd.add_option_function<std::vector<std::string>>(
        "--light-" + name,
        [&o, name](const std::vector<std::string>& args) {
          for (const std::string& a : args) o.lightArgs.emplace_back(name, a);
        },
        std::string("I=") + shadow::valuesText(spec.value) + ": " + spec.value.help + " (repeatable)");
  }
}

void checkLightIndices(const RenderOptions& o, size_t lightCount) {
  for (const auto& [name, arg] : o.lightArgs) {
    const std::string index = arg.substr(0, arg.find('='));  // checked by finishShadowOptions
    if (std::stoll(index) >= static_cast<long long>(lightCount))
      throw InputError("--light-" + name + ": light " + index + " does not exist (the scene has " +
                       std::to_string(lightCount) + " lights)");
  }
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
  shadow::applyLightSettingArguments(o.shadow, o.lightArgs);
}

}  // namespace penumbra::app
