// Image files: OpenEXR (float32, named channels) and PNG (8-bit sRGB colour or 16-bit grey).
#pragma once
#include <string>
#include <utility>
#include <vector>

#include "core/image.h"

namespace penumbra {

// The largest image read (per side, pixels: the largest penumbra renders) and the most
// channels; files claiming more are refused before their pixels are allocated.
constexpr int kMaxImageSide = 16384;
constexpr int kMaxImageChannels = 64;

// Writes every channel as float32 (names as in the image: R, G, B, A, Y, ...). The file is
// written under a temporary name and renamed, so a failure never leaves a partial file.
void writeExr(const std::string& path, const Image& image);
// A band of rows of a larger image, as an EXR stores it (render --tile, penumbra merge): the
// whole image's size (its display window) and the band's first row (its data window starts
// there, at full width). A whole image is the band from row 0 of its own height.
struct ExrBand {
  int width = 0, height = 0;  // the whole image, pixels
  int firstRow = 0;
  // The header's string attributes named "penumbra:..." (written by writeExrBand's `tags`,
  // read back by readExr), in name order.
  std::vector<std::pair<std::string, std::string>> tags;
  bool allFloat = true;  // readExr: every channel is stored as 32-bit float (as penumbra writes)
};
// Writes `rows` as the band of a fullHeight-row image that starts at row firstRow (0 at the
// top), atomically, like writeExr, with `tags` as string attributes (names "penumbra:...").
void writeExrBand(const std::string& path, const Image& rows, int fullHeight, int firstRow,
                  const std::vector<std::pair<std::string, std::string>>& tags = {});
// Reads every channel of an EXR as float32 (its data window); `band`, if given, gets the
// windows. Throws InputError naming the file on failure: not a regular file (refused unopened),
// larger than kMaxImageSide per side or kMaxImageChannels channels, or unreadable.
Image readExr(const std::string& path, ExrBand* band = nullptr);

enum class PngEncoding {
  kSrgbColor,   // channels R, G, B (and A if present), linear -> sRGB, 8 bits
  kLinearGrey,  // the first channel, clamped to [0, 1], 16 bits, no transfer curve
  kDisplayColor,  // R, G, B (and A) already display-referred: clamped to [0, 1], 8 bits, as is
};
// Written atomically, like writeExr.
void writePng(const std::string& path, const Image& image, PngEncoding encoding);
// The PNG file's bytes, in memory (for embedding; writePng writes the same bytes).
std::vector<unsigned char> encodePng(const Image& image, PngEncoding encoding);
// Reads an 8- or 16-bit PNG as floats in [0, 1], the values as stored (no transfer curve
// undone), channels named R, G, B, A or Y. The same refusals as readExr.
Image readPng(const std::string& path);

}  // namespace penumbra
