// Tiles of a still (render --tile I/N, penumbra merge): bands of whole rows, written as EXRs
// whose data window is the band and whose display window is the whole image.
#pragma once
#include <string>
#include <vector>

#include "core/image.h"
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

// The whole image from its tiles (EXRs written by render --tile, in any order): every tile must
// have the same image size and channels, and together they must hold every row exactly once.
// Throws InputError naming the file and the problem.
Image mergeTiles(const std::vector<std::string>& paths);

}  // namespace penumbra::app
