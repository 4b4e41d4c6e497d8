// `penumbra init-test SCENE DIR`: a golden image of the scene and the CMake add_test that checks it.
#include <cstdio>
#include <filesystem>

#include "app/commands.h"
#include "compare/image_compare.h"
#include "core/atomic_file.h"
#include "core/error.h"

namespace penumbra::app {

namespace fs = std::filesystem;

CLI::App* addInitTestCommand(CLI::App& cli, InitTestOptions& o) {
  CLI::App* c = cli.add_subcommand(
      "init-test", "write DIR/<scene>_<method>.png (a golden image) and DIR/<scene>_<method>.cmake (its add_test)");
  c->add_option("scene", o.scene, "scene file (.json, .gltf, .glb)")->required();
  c->add_option("dir", o.dir, "folder for the golden image and the CMake snippet (created if missing)")->required();
  c->add_option("--method", o.method, "none|hard|pcss|lam|accum|raytrace|cbrt")
      ->check(CLI::IsMember({"none", "hard", "pcss", "lam", "accum", "raytrace", "cbrt"}))->capture_default_str();
  c->add_option("--width", o.width, "image width (pixels)")->check(integerIn(1, 4096))->capture_default_str();
  c->add_option("--height", o.height, "image height (pixels)")->check(integerIn(1, 4096))->capture_default_str();
  return c;
}

int runInitTest(InitTestOptions& o) {
  std::error_code ec;
  const bool existed = fs::exists(o.dir, ec);
  fs::create_directories(o.dir, ec);
  if (ec || !fs::is_directory(o.dir)) throw InputError(o.dir + ": cannot create the folder");
  const std::string name = fs::path(o.scene).stem().string() + "_" + o.method;
  const fs::path dir = fs::absolute(o.dir);
  const fs::path golden = dir / (name + ".png"), snippet = dir / (name + ".cmake");
  RenderOptions r;
  r.scene = o.scene;
  r.shadowArgs.emplace_back("method", o.method);
  r.width = o.width;
  r.height = o.height;
  r.out = golden.string();
  // A render that fails (a bad scene, device or flag) leaves no folder it made behind.
  auto dropMadeFolder = [&] {
    std::error_code e;
    if (!existed && fs::is_empty(dir, e)) fs::remove(dir, e);
  };
  int code = 0;
  try {
    code = runRender(r);
  } catch (...) {
    dropMadeFolder();
    throw;
  }
  if (code != 0) {
    dropMadeFolder();
    return code;
  }

  char tolerance[96];
  std::snprintf(tolerance, sizeof tolerance, "--max-diff %g --max-fraction %g", compare::kRecommendedMaxDiff,
                compare::kRecommendedMaxFraction);
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  const std::string text =
      "# Screenshot test of " + o.scene + " (" + o.method + "), written by `penumbra init-test`:\n"
      "# include() this file or paste the add_test into a CMakeLists.txt; rewrite the golden image\n"
      "# after an intended change with the same command and --update-expected.\n"
      "add_test(NAME " + name + "_screenshot COMMAND \"" + (ec ? std::string("penumbra") : exe.string()) +
      "\" render \"" + fs::absolute(o.scene).string() + "\"\n  --width " + std::to_string(o.width) + " --height " +
      std::to_string(o.height) + " --method " + o.method + " --out \"${CMAKE_CURRENT_BINARY_DIR}/" + name +
      ".png\"\n  --expect \"" + golden.string() + "\" " + tolerance + ")\n";
  writeTextAtomically(snippet.string(), text);
  std::printf("%s\n", snippet.string().c_str());
  return 0;
}

}  // namespace penumbra::app
