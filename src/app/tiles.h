// Tiles of a still (render --tile I/N, penumbra merge): bands of whole rows, written as EXRs
// whose data window is the band and whose display window is the whole image.
#pragma once
#include <string>
#include <vector>

#include "core/image.h"
#include "app/options.h"
#include "core/image_io.h"

namespace penumbra::app {

struct TileSpec {
  int index = 0;  // 1 .. count
  int count = 0;  // 0: no tiling
};
// "I/N" with 1 <= I <= N <= 4096; throws InputError "--tile: ..." otherwise.
TileSpec parseTile(const std::string& text);

// Rows [begin, end) of tile t of an image `height` rows tall: the image's bands of `align` rows
// (the coherent tracer's scan tiles; the last may be shorter) shared out as evenly as whole
// bands allow, in order. Throws InputError when there are fewer bands than tiles.
struct RowRange {
  int begin = 0, end = 0;
};
RowRange tileRows(int height, TileSpec t, int align);

// What makes a tile part of one still, written into its EXR header (ExrBand::tags):
//  - "penumbra:tile": "I/N";
//  - "penumbra:settings": every setting that shapes the pixels, "name=value" joined by "; "
//    (the shadow settings table's rows and per-light rows, output, light, size, background);
//  - "penumbra:inputs": how many files the scene read and the CRC-32 of their bytes, so a tile
//    of another scene, or of the same path edited between tiles, is refused.
using TileTags = std::vector<std::pair<std::string, std::string>>;
TileTags tileTags(const RenderOptions& o, TileSpec t, const std::vector<std::string>& sceneFiles);

// The whole image from its tiles (EXRs written by render --tile, in any order): every tile must
// carry the tags above, with one N, the same settings and inputs, distinct I; have the same image
// size and channels, all 32-bit float and finite; and together hold every row exactly once.
// Throws InputError naming the file and the problem.
Image mergeTiles(const std::vector<std::string>& paths);

}  // namespace penumbra::app
