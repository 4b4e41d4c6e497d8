// Tiles of a still: parsing I/N, the rows of a tile, and merging the tiles' EXRs.
#include "app/tiles.h"

#include <zlib.h>

#include <algorithm>
#include <cstdio>

#include "core/error.h"
#include "core/parse.h"
#include "core/text_file.h"
#include "shadow/settings_schema.h"

namespace penumbra::app {

TileSpec parseTile(const std::string& text) {
  const size_t slash = text.find('/');
  if (slash == std::string::npos) throw InputError("--tile: '" + text + "' is not I/N (for example 2/8)");
  std::string problem;
  const auto count = parseInteger(text.substr(slash + 1), 1, 4096, &problem);
  if (!count) throw InputError("--tile: N: " + problem);
  const auto index = parseInteger(text.substr(0, slash), 1, *count, &problem);
  if (!index) throw InputError("--tile: I: " + problem);
  return {static_cast<int>(*index), static_cast<int>(*count)};
}

RowRange tileRows(int height, TileSpec t, int align) {
  PENUMBRA_CHECK(t.count >= 1 && t.index >= 1 && t.index <= t.count && align >= 1 && height >= 1, "tileRows");
  const long long bands = (height + align - 1) / align;
  if (bands < t.count)
    throw InputError("--tile " + std::to_string(t.index) + "/" + std::to_string(t.count) + ": an image " +
                     std::to_string(height) + " rows tall has only " + std::to_string(bands) + " bands of " +
                     std::to_string(align) + " rows to share out");
  auto start = [&](long long i) { return static_cast<int>(std::min<long long>(height, i * bands / t.count * align)); };
  return {start(t.index - 1), start(t.index)};
}

namespace {

constexpr const char* kTileTag = "penumbra:tile";
constexpr const char* kSettingsTag = "penumbra:settings";
constexpr const char* kInputsTag = "penumbra:inputs";

const std::string* findTag(const TileTags& tags, const char* name) {
  for (const auto& [n, v] : tags)
    if (n == name) return &v;
  return nullptr;
}

// The first "name=value" of a's settings that b lacks (a and b differ), for the message.
std::string firstDifference(const std::string& a, const std::string& b) {
  auto items = [](const std::string& s) {
    std::vector<std::string> out;
    for (size_t at = 0; at <= s.size();) {
      size_t end = s.find("; ", at);
      if (end == std::string::npos) end = s.size();
      out.push_back(s.substr(at, end - at));
      at = end + 2;
    }
    return out;
  };
  const std::vector<std::string> ia = items(a), ib = items(b);
  for (const std::string& x : ia)
    if (std::find(ib.begin(), ib.end(), x) == ib.end()) return x;
  return a;
}

}  // namespace

TileTags tileTags(const RenderOptions& o, TileSpec t, const std::vector<std::string>& sceneFiles) {
  std::string settings;
  auto add = [&](const std::string& name, const std::string& value) {
    settings += (settings.empty() ? "" : "; ") + name + "=" + value;
  };
  for (const shadow::SettingSpec& spec : shadow::shadowSettingSpecs()) add(spec.name, spec.get(o.shadow));
  for (const shadow::LightSettingSpec& spec : shadow::lightSettingSpecs())
    for (int l : spec.lights(o.shadow))
      add("light." + std::to_string(l) + "." + spec.value.name, spec.get(o.shadow, l));
  add("output", o.outputName);
  add("light", std::to_string(o.light));
  add("size", std::to_string(o.width) + "x" + std::to_string(o.height));
  std::string background;
  for (float v : o.background) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.9g", v);
    background += (background.empty() ? "" : ",") + std::string(buf);
  }
  add("background", background.empty() ? "none" : background);
  // Each file's bytes, then the list of their CRCs and sizes: one CRC for all.
  std::string list;
  for (const std::string& f : sceneFiles) {
    const std::string bytes = readInputFile(f);
    uLong crc = crc32(0L, Z_NULL, 0);
    for (size_t at = 0; at < bytes.size();) {  // zlib takes at most 4 GiB a call
      const uInt n = static_cast<uInt>(std::min<size_t>(bytes.size() - at, 1u << 30));
      crc = crc32(crc, reinterpret_cast<const Bytef*>(bytes.data() + at), n);
      at += n;
    }
    list += std::to_string(crc) + ":" + std::to_string(bytes.size()) + ";";
  }
  char inputs[64];
  std::snprintf(inputs, sizeof inputs, "%zu files, CRC-32 %08lx", sceneFiles.size(),
                crc32(crc32(0L, Z_NULL, 0), reinterpret_cast<const Bytef*>(list.data()), static_cast<uInt>(list.size())));
  return {{kTileTag, std::to_string(t.index) + "/" + std::to_string(t.count)},
          {kSettingsTag, settings},
          {kInputsTag, inputs}};
}

Image mergeTiles(const std::vector<std::string>& paths) {
  if (paths.empty()) throw InputError("merge: no tiles given");
  ExrBand first;  // the first tile's windows and tags: every other tile is held to them
  TileSpec firstSpec;
  Image whole;
  std::vector<int> owner;    // per row: the tile that holds it, -1 none
  std::vector<int> byIndex;  // per I: the tile given for it, -1 none
  for (size_t i = 0; i < paths.size(); ++i) {
    ExrBand band;
    const Image tile = readExr(paths[i], &band);
    // Tags: a tile of render --tile, of the same still as the first tile.
    const std::string* tileTag = findTag(band.tags, kTileTag);
    const std::string* settings = findTag(band.tags, kSettingsTag);
    const std::string* inputs = findTag(band.tags, kInputsTag);
    if (!tileTag || !settings || !inputs)
      throw InputError(paths[i] + ": not a tile written by render --tile (its header has no " +
                       (!tileTag ? kTileTag : !settings ? kSettingsTag : kInputsTag) + ")");
    TileSpec spec;
    try {
      spec = parseTile(*tileTag);
    } catch (const InputError&) {
      throw InputError(paths[i] + ": its " + kTileTag + " '" + *tileTag + "' is not I/N");
    }
    if (!band.allFloat) throw InputError(paths[i] + ": a channel is not stored as 32-bit float (render --tile writes float)");
    if (!tile.allFinite()) throw InputError(paths[i] + ": holds a non-finite value (NaN or infinity)");
    if (i == 0) {
      first = band;
      firstSpec = spec;
      byIndex.assign(spec.count + 1, -1);
      whole = Image(band.width, band.height, tile.channels());
      owner.assign(band.height, -1);
    } else {
      const std::string& firstSettings = *findTag(first.tags, kSettingsTag);
      const std::string& firstInputs = *findTag(first.tags, kInputsTag);
      if (spec.count != firstSpec.count)
        throw InputError(paths[i] + ": tile " + *tileTag + ", but " + paths[0] + " is one of " +
                         std::to_string(firstSpec.count) + " tiles");
      if (*settings != firstSettings)
        throw InputError(paths[i] + ": rendered with other settings than " + paths[0] + " (" +
                         firstDifference(*settings, firstSettings) + ")");
      if (*inputs != firstInputs)
        throw InputError(paths[i] + ": rendered from other scene files than " + paths[0] + " (" + *inputs +
                         " against " + firstInputs + ")");
      if (band.width != first.width || band.height != first.height)
        throw InputError(paths[i] + ": a tile of a " + std::to_string(band.width) + " x " + std::to_string(band.height) +
                         " image, but " + paths[0] + " is one of " + std::to_string(first.width) + " x " +
                         std::to_string(first.height));
      if (tile.channels() != whole.channels()) throw InputError(paths[i] + ": its channels differ from " + paths[0] + "'s");
    }
    if (byIndex[spec.index] >= 0)
      throw InputError(paths[i] + ": tile " + *tileTag + " is also " + paths[byIndex[spec.index]]);
    byIndex[spec.index] = static_cast<int>(i);
    if (band.firstRow < 0 || band.firstRow + tile.height() > band.height)
      throw InputError(paths[i] + ": its rows lie outside its image");
    for (int y = 0; y < tile.height(); ++y) {
      const int row = band.firstRow + y;
      if (owner[row] >= 0)
        throw InputError(paths[i] + ": row " + std::to_string(row) + " is also in " + paths[owner[row]]);
      owner[row] = static_cast<int>(i);
      for (int x = 0; x < tile.width(); ++x)
        for (int c = 0; c < tile.channelCount(); ++c) whole.at(x, row, c) = tile.at(x, y, c);
    }
  }
  const auto gap = std::find(owner.begin(), owner.end(), -1);
  if (gap != owner.end())
    throw InputError(paths[0] + ": the tiles given leave row " + std::to_string(gap - owner.begin()) +
                     " of the image empty (a tile is missing)");
  return whole;
}

}  // namespace penumbra::app
