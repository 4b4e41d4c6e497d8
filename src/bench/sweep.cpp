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
  s.keepSamples = true;  // measure the N asked for, not the plan's reduced one
  return s;
}

std::vector<BenchRun> benchRuns(bool quick) {
  std::vector<BenchRun> runs;
  auto lam = [&](int n, int size) {
    runs.push_back({benchSettings(Method::kLam, n, size), "N=" + std::to_string(n) + " size=" + std::to_string(size)});
  };
  auto accum = [&](int n) {
    runs.push_back({benchSettings(Method::kAccum, n, 512), "N=" + std::to_string(n) + " size=512"});
  };
  auto cells = [&](Method m, int k) { runs.push_back({benchSettings(m, 1, 512, k), "K=" + std::to_string(k)}); };
  runs.push_back({benchSettings(Method::kHard), "size=512"});
  runs.push_back({benchSettings(Method::kPcss), "size=512"});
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
  runs.push_back({weighted, "N=256 size=512 weighting=irradiance"});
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

std::string seriesOf(const BenchRun& run) {
  const std::string method = shadow::methodName(run.settings.method);
  return run.settings.weighting == shadow::LamWeighting::kIrradiance ? method + " (irradiance)" : method;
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
