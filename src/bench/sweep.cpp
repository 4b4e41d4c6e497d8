// The bench's sweep: which method at which settings, and the names of its files.
#include "bench/sweep.h"

#include <cctype>
#include <filesystem>
#include <map>

namespace penumbra::bench {

using shadow::Method;
using shadow::ShadowSettings;

ShadowSettings benchSettings(Method m, int samples, int lamSize, int cells) {
  ShadowSettings s;
  s.method = m;
  s.lightSamples = samples;
  s.lamSize = lamSize;
  s.lightCells = cells;
  return s;
}

std::string runParams(const ShadowSettings& s) {
  const std::string size = "size=" + std::to_string(s.lamSize);
  switch (s.method) {
    case Method::kNone: return "";
    case Method::kHard:
    case Method::kPcss: return size;
    case Method::kLam:
    case Method::kAccum: {
      std::string p = "N=" + std::to_string(s.lightSamples) + " " + size;
      if (s.weighting == shadow::LamWeighting::kIrradiance) p += " weighting=irradiance";
      return p;
    }
    case Method::kRaytrace:
    case Method::kCbrt: return "K=" + std::to_string(s.lightCells);
  }
  return "";
}

std::vector<std::pair<std::string, std::string>> paramKnobs(const std::string& params) {
  std::vector<std::pair<std::string, std::string>> knobs;
  size_t p = 0;
  while (p < params.size()) {
    size_t end = params.find(' ', p);
    if (end == std::string::npos) end = params.size();
    const std::string word = params.substr(p, end - p);
    const size_t eq = word.find('=');
    if (!word.empty()) knobs.emplace_back(word.substr(0, eq), eq == std::string::npos ? "" : word.substr(eq + 1));
    p = end + 1;
  }
  return knobs;
}

std::vector<BenchRun> benchRuns(bool quick) {
  std::vector<BenchRun> runs;
  auto add = [&](const ShadowSettings& s) { runs.push_back({s, runParams(s)}); };
  auto lam = [&](int n, int size) { add(benchSettings(Method::kLam, n, size)); };
  auto accum = [&](int n) { add(benchSettings(Method::kAccum, n, 512)); };
  auto cells = [&](Method m, int k) { add(benchSettings(m, 1, 512, k)); };
  add(benchSettings(Method::kHard));
  add(benchSettings(Method::kPcss));
  if (quick) {
    for (int size : {256, 512})
      for (int n : {16, 64}) lam(n, size);
    accum(16);
    cells(Method::kCbrt, 8);
    cells(Method::kRaytrace, 4);
    return runs;
  }
  for (int size : {256, 512, 1024})
    for (int n : {4, 16, 64, 256}) lam(n, size);
  ShadowSettings weighted = benchSettings(Method::kLam, 256, 512);
  weighted.weighting = shadow::LamWeighting::kIrradiance;
  add(weighted);
  for (int n : {4, 16, 64, 256}) accum(n);
  for (int k : {8, 16, 32}) cells(Method::kCbrt, k);
  for (int k : {4, 8, 16}) cells(Method::kRaytrace, k);
  return runs;
}

BenchConfig benchConfig(bool quick, int width, int height, int frames) {
  return BenchConfig{.width = width,
                     .height = height,
                     .frames = frames,
                     .repetitions = kRepetitions,
                     .referenceCells = quick ? 16 : 32,
                     .ratios = true,
                     .ratioWidth = quick ? 320 : 1280,
                     .ratioHeight = quick ? 180 : 720,
                     .ratioRepetitions = quick ? 1 : kRepetitions,
                     .quick = quick};
}

ShadowSettings referenceSettings(int cells) { return benchSettings(Method::kRaytrace, 1, 512, cells); }

std::string seriesOf(const ShadowSettings& s) {
  const std::string method = shadow::methodName(s.method);
  return estimatesOf(s) == Quantity::kIrradianceRatio ? method + " (irradiance)" : method;
}

Quantity estimatesOf(const ShadowSettings& s) {
  const bool votes = s.method == Method::kLam || s.method == Method::kAccum;  // both honour the weighting
  return votes && s.weighting == shadow::LamWeighting::kIrradiance ? Quantity::kIrradianceRatio : Quantity::kAtt;
}

std::string slug(const std::string& s) {
  std::string o;
  for (char c : s)
    if (c == ' ') o += '_';
    else if (std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_') o += c;
  return o;
}

std::vector<std::string> sceneNames(const std::vector<std::string>& paths) {
  std::vector<std::string> names;
  std::map<std::string, int> seen;
  for (const std::string& p : paths) {
    std::string stem = slug(std::filesystem::path(p).stem().string());
    if (stem.empty()) stem = "scene";
    int k = seen[stem]++;
    names.push_back(k == 0 ? stem : stem + "-" + std::to_string(k + 1));
  }
  return names;
}

}  // namespace penumbra::bench
