// Shadow-method flags.
#include "app/options.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <sstream>

#include "core/error.h"

namespace penumbra::app {

namespace {
template <typename T>
std::string rangeText(T lo, T hi) {
  std::ostringstream o;
  o << lo << ".." << hi;
  return o.str();
}
}  // namespace

CLI::Validator integerIn(long long lo, long long hi) {
  return CLI::Validator(
      [lo, hi](std::string& v) -> std::string {
        errno = 0;
        char* end = nullptr;
        long long x = std::strtoll(v.c_str(), &end, 10);
        if (v.empty() || *end != '\0' || errno == ERANGE) return "'" + v + "' is not an integer";
        if (x < lo || x > hi) return v + " is outside " + rangeText(lo, hi);
        return "";
      },
      "INT in " + rangeText(lo, hi));
}

CLI::Validator numberIn(double lo, double hi) {
  return CLI::Validator(
      [lo, hi](std::string& v) -> std::string {
        errno = 0;
        char* end = nullptr;
        double x = std::strtod(v.c_str(), &end);
        if (v.empty() || *end != '\0') return "'" + v + "' is not a number";
        if (!std::isfinite(x) || errno == ERANGE) return "'" + v + "' is not a finite number";
        if (x < lo || x > hi) return v + " is outside " + rangeText(lo, hi);
        return "";
      },
      "NUMBER in " + rangeText(lo, hi));
}

OutputKind RenderOptions::output() const {
  if (outputName == "attenuation") return OutputKind::kAttenuation;
  if (outputName == "irradiance-ratio") return OutputKind::kIrradianceRatio;
  return OutputKind::kColor;
}

void addShadowOptions(CLI::App& cmd, RenderOptions& o) {
  cmd.add_option("--method", o.methodName, "none|hard|pcss|lam|accum|raytrace|cbrt")
      ->check(CLI::IsMember({"none", "hard", "pcss", "lam", "accum", "raytrace", "cbrt"}))
      ->capture_default_str();
  cmd.add_option("--light-samples", o.shadow.lightSamples, "N light samples (lam, accum), 1..1024")
      ->check(integerIn(1, 1024))->capture_default_str();
  cmd.add_option("--lam-size", o.shadow.lamSize, "resolution of light views: LAM, shadow maps (texels)")
      ->check(integerIn(16, 8192))->capture_default_str();
  cmd.add_option("--bias", o.shadow.bias, "epsilon in metres (default: derived from scene scale and texel size)")
      ->check(numberIn(0.0, 1e9));
  cmd.add_option("--max-layers", o.shadow.maxLayers, "LAM layers per texel, 1..16")
      ->check(integerIn(1, 16))->capture_default_str();
  cmd.add_option("--lam-weighting", o.weightingName, "uniform (the paper's ATT) | irradiance")
      ->check(CLI::IsMember({"uniform", "irradiance"}))->capture_default_str();
  cmd.add_option("--light-cells", o.shadow.lightCells, "K: K x K light cells (raytrace, cbrt)")
      ->check(integerIn(1, 64))->capture_default_str();
  cmd.add_option("--depth-images", o.shadow.depthImages, "cbrt depth images")
      ->check(integerIn(1, 16))->capture_default_str();
  cmd.add_option("--depth-image-size", o.shadow.depthImageSize, "cbrt depth image resolution")
      ->check(integerIn(16, 8192))->capture_default_str();
  cmd.add_option("--tracer", o.tracerName, "cbrt tracer: image|embree")
      ->check(CLI::IsMember({"image", "embree"}))->capture_default_str();
  cmd.add_option("--coherence", o.coherenceName, "cbrt coherence sampler: on|off")
      ->check(CLI::IsMember({"on", "off"}))->capture_default_str();
  cmd.add_option("--seed", o.shadow.seed, "sample pattern seed")->capture_default_str();
  cmd.add_flag("--keep-samples", o.shadow.keepSamples,
               "keep N light samples even where the plan finds fewer resolve the penumbrae");
  cmd.add_flag("--single-view", o.shadow.singleView,
               "one view per light point even where the scene needs a hemicube's faces (a room), for comparison");
  cmd.add_option("--lam-budget", o.shadow.lamBudgetMiB,
                 "GPU memory for all LAMs together (MiB): the least important lights' LAMs get coarser first")
      ->check(integerIn(1, 1 << 20))->capture_default_str();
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
  auto m = shadow::parseMethod(o.methodName);
  if (!m) throw InputError("--method: unknown method '" + o.methodName + "'");
  o.shadow.method = *m;
  o.shadow.weighting = o.weightingName == "irradiance" ? shadow::LamWeighting::kIrradiance
                                                       : shadow::LamWeighting::kUniform;
  o.shadow.embreeTracer = o.tracerName == "embree";
  o.shadow.coherence = o.coherenceName == "on";
  o.shadow.lightModes.clear();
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
