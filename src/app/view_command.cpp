// `penumbra view`: the previewer window (app/viewer.h). Settings come from the settings file,
// then the explicit flags, then --set. Without a display it renders the view headless to a
// PNG and prints its path.
#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include "app/commands.h"
#include "shadow/settings_schema.h"
#include "app/viewer.h"
#include "core/error.h"
#include "core/text.h"
#include "ui/key_bindings.h"
#include "ui/settings_store.h"

namespace penumbra::app {

namespace {

// The view command's options that ViewOptions does not hold; CLI11 writes here while parsing.
struct ViewExtras {
  CLI::App* command = nullptr;
  std::string statsFile;
  std::string settingsFile;
  bool noSettings = false;
};
ViewExtras& extras() {
  static ViewExtras e;
  return e;
}

std::string settingsHelp() {
  std::string s = "\nSettings (--set key=value; saved on exit in the settings file):\n";
  auto line = [&](std::string name, const char* what) {
    name.resize(std::max<size_t>(name.size() + 1, 21), ' ');
    s += "  " + name + what + "\n";
  };
  for (const ui::SettingKey& k : ui::settingKeys()) line(k.name, k.help.c_str());
  s += "\nKeys in the window (F1 shows them there):\n";
  for (const ui::KeyBinding& k : ui::keyBindings()) line(k.keys, k.action);
  return s;
}

// Flags given on the command line override the settings file, key by key.
void applyExplicitFlags(const ViewOptions& o, ui::ViewerSettings& s) {
  const CLI::App& c = *extras().command;
  auto given = [&](const char* flag) { return c.count(flag) > 0; };
  for (const auto& [name, value] : o.render.shadowArgs) {
    std::optional<shadow::Method> m = name == "method" ? shadow::parseMethod(value) : std::nullopt;
    if (m && shadow::isCpuMethod(*m)) {
      s.stillMethod = *m;  // offline: the still's tracer; the view keeps its method
      std::fprintf(stderr, "penumbra: --method %s is offline: it is the still's tracer (Space)\n",
                   shadow::methodName(*m));
      continue;
    }
    shadow::setShadowSetting(s.shadow, name, value);  // checked when parsed
  }
  shadow::applyLightSettingArguments(s.shadow, o.render.lightArgs);  // checked by finishShadowOptions
  if (given("--width")) s.width = o.render.width;
  if (given("--height")) s.height = o.render.height;
}

// No display: the same view, rendered headless with the same settings.
int renderHeadless(const ViewOptions& o, const ui::ViewerSettings& s) {
  RenderOptions r = o.render;
  r.scene = o.scene;
  r.shadow = s.shadow;  // the flags are in it already
  r.shadowArgs.clear();
  r.lightArgs.clear();
  r.width = s.width;
  r.height = s.height;
  std::error_code ec;
  std::filesystem::path tmp = std::filesystem::temp_directory_path(ec);
  if (ec) {
    const char* env = std::getenv("TMPDIR");
    throw InputError(std::string(env ? env : "the temporary folder") +
                     ": no display, and the headless view cannot be written there: " + ec.message());
  }
  r.out = (tmp / ("penumbra-" + std::filesystem::path(o.scene).stem().string() + ".png")).string();
  int code = runRender(r);  // its errors are the one line: say "no display" only on success
  std::fprintf(stderr, "penumbra: no display; rendered the view headless\n");
  return code;
}

}  // namespace

CLI::App* addViewCommand(CLI::App& cli, ViewOptions& o) {
  ViewExtras& e = extras();
  CLI::App* c = cli.add_subcommand("view", "the previewer: a window with the scene lit, panels, cameras, stills");
  e.command = c;
  c->add_option("scene", o.scene, "scene file (.json, .gltf, .glb)")->required();
  c->add_option("--width", o.render.width, "window width (pixels)")->check(integerIn(16, 16384));
  c->add_option("--height", o.render.height, "window height (pixels)")->check(integerIn(16, 16384));
  c->add_option("--set", o.sets, "set a previewer setting: key=value (repeatable; keys below)");
  c->add_option("--settings", e.settingsFile,
                "settings file (default: $XDG_CONFIG_HOME/penumbra/settings.json or ~/.config/penumbra/...)");
  c->add_flag("--no-settings", e.noSettings, "neither read nor save the settings file");
  c->add_option("--quit-after-frames", o.quitAfterFrames, "close after this many frames (testing)");
  c->add_option("--screenshot", o.screenshot, "write the last frame to this PNG on closing (testing)");
  c->add_option("--stats-file", e.statsFile,
                "write JSON: frames, precompute starts, camera, LAM progress, frame times (twice a second and "
                "on exit; testing)");
  addShadowOptions(*c, o.render);
  c->footer(settingsHelp());
  return c;
}

int runView(ViewOptions& o) {
  const ViewExtras& e = extras();
  finishShadowOptions(o.render);
  ui::ViewerSettings settings;
  const std::string settingsPath = e.noSettings ? "" : e.settingsFile.empty() ? ui::defaultSettingsPath() : e.settingsFile;
  for (const std::string& w : ui::loadSettingsFile(settingsPath, settings))
    std::fprintf(stderr, "penumbra: %s\n", printable(w).c_str());
  applyExplicitFlags(o, settings);
  for (const std::string& arg : o.sets) ui::applySetArgument(settings, arg);  // InputError: exit 2

  const char* display = std::getenv("DISPLAY");
  if (!display || !*display) return renderHeadless(o, settings);

  ViewerConfig config;
  config.scenePath = o.scene;
  config.settings = settings;
  config.settingsPath = settingsPath;
  config.quitAfterFrames = o.quitAfterFrames;
  config.screenshot = o.screenshot;
  config.statsFile = e.statsFile;
  Viewer viewer(std::move(config));
  return viewer.run();
}

}  // namespace penumbra::app
