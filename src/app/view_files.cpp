// Output folders, unique names, framebuffer read-back and the JSON writer.
#include "app/view_files.h"

#include <algorithm>
#include <cmath>
#include <ctime>
#include <filesystem>

#include "core/atomic_file.h"
#include "core/error.h"

namespace penumbra::app {

namespace fs = std::filesystem;

std::string outputFolder(const std::string& configured) {
  if (configured.empty()) return fs::current_path().string();
  std::error_code ec;
  fs::create_directories(configured, ec);
  if (ec || !fs::is_directory(configured)) throw InputError(configured + ": cannot create the folder");
  return configured;
}

std::string uniqueStem(const std::string& folder, const std::string& prefix, const std::string& ext) {
  std::time_t now = std::time(nullptr);
  std::tm local{};
  localtime_r(&now, &local);
  char stamp[32];
  std::strftime(stamp, sizeof stamp, "%Y%m%d-%H%M%S", &local);
  std::string stem = (fs::path(folder) / (prefix + "-" + stamp)).string();
  std::string candidate = stem;
  for (int k = 2; fs::exists(candidate + ext); ++k) candidate = stem + "-" + std::to_string(k);
  return candidate;
}

Image exposed(Image colour, float exposure) {
  const int channels = std::min(colour.channelCount(), 3);
  for (int y = 0; y < colour.height(); ++y)
    for (int x = 0; x < colour.width(); ++x)
      for (int c = 0; c < channels; ++c) colour.at(x, y, c) *= exposure;
  return colour;
}

void writeJsonFile(const std::string& path, const nlohmann::json& j) {
  writeTextAtomically(path, j.dump(2) + "\n");
}

}  // namespace penumbra::app
