// Tiles of a still: parsing I/N, the rows of a tile, and merging the tiles' EXRs.
#include "app/tiles.h"

#include <algorithm>

#include "core/error.h"
#include "core/parse.h"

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

Image mergeTiles(const std::vector<std::string>& paths) {
  if (paths.empty()) throw InputError("merge: no tiles given");
  ExrBand first;
  Image whole;
  std::vector<int> owner;  // per row: the tile that holds it, -1 none
  for (size_t i = 0; i < paths.size(); ++i) {
    ExrBand band;
    const Image tile = readExr(paths[i], &band);
    if (i == 0) {
      first = band;
      whole = Image(band.width, band.height, tile.channels());
      owner.assign(band.height, -1);
    } else if (band.width != first.width || band.height != first.height) {
      throw InputError(paths[i] + ": a tile of a " + std::to_string(band.width) + " x " + std::to_string(band.height) +
                       " image, but " + paths[0] + " is one of " + std::to_string(first.width) + " x " +
                       std::to_string(first.height));
    } else if (tile.channels() != whole.channels()) {
      throw InputError(paths[i] + ": its channels differ from " + paths[0] + "'s");
    }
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
