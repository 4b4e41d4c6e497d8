// Command-line options shared by the modes, and their registration with CLI11.
#pragma once
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "compare/image_compare.h"
#include "shadow/settings.h"

namespace penumbra::app {

enum class OutputKind { kColor, kAttenuation, kIrradianceRatio };

// The tolerance and output flags of `penumbra compare`, shared by `render --expect`
// (app/compare_command.cpp).
struct CompareFlags {
  compare::CompareOptions options;
  std::string metric = "abs";
  std::string mask;  // "" or "coverage"
  std::string diffPath, reportPath;
};

struct RenderOptions {
  std::string scene;
  std::string out;
  std::string outputName = "color";
  int width = 1280;
  int height = 720;
  int frames = 1;
  std::string statsPath;
  shadow::ShadowSettings shadow;
  // The shadow settings given on the command line, (name, value) in order, as the settings
  // table (shadow/settings_schema.h) names them; finishShadowOptions applies them to `shadow`.
  std::vector<std::pair<std::string, std::string>> shadowArgs;
  bool compareBruteForce = false;  // --compare-brute-force: cbrt also traces every cell, for its speed-up
  std::optional<std::string> tile;  // --tile I/N: write only tile I of N (app/tiles.h)
  std::string expectPath;       // --expect: compare the image with this golden file
  bool updateExpected = false;  // --update-expected: rewrite the golden file instead
  CompareFlags expect;
  std::vector<float> background;  // --background R,G,B: colour output made opaque over it
  int light = 0;                  // --light: the light --output attenuation / irradiance-ratio shows
  // The per-light rows given (--light-mode I=MODE, ...): (row name, "I=V") in order.
  std::vector<std::pair<std::string, std::string>> lightArgs;

  OutputKind output() const;
};

// Validators for numeric flags, with messages that say what is wrong: "'abc' is not an
// integer", "5000 is outside 1..1024", "'nan' is not a finite number" (CLI::Range lets NaN
// through and calls "abc" out of range).
CLI::Validator integerIn(long long lo, long long hi);
CLI::Validator numberIn(double lo, double hi);

// Adds one flag per row of the shadow settings table (shadow/settings_schema.h: --method,
// --light-samples, ...; booleans as flags without a value), each checked by the table and
// recorded in o.shadowArgs, and one --light-<name> I=V per per-light row (--light-mode),
// recorded in o.lightArgs.
void addShadowOptions(CLI::App& cmd, RenderOptions& o);
// Light indices the flags name (--light-<name>, --light) against the scene's light count:
// InputError naming the flag when one does not exist.
void checkLightIndices(const RenderOptions& o, size_t lightCount);
// Applies o.shadowArgs to o.shadow, then o.lightArgs; throws InputError naming
// the flag.
void finishShadowOptions(RenderOptions& o);

}  // namespace penumbra::app
