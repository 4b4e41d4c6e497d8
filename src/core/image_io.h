// Image files: OpenEXR (float32, named channels) and PNG (8-bit sRGB colour or 16-bit grey).
#pragma once
#include <string>
#include <vector>

#include "core/image.h"

namespace penumbra {

// Writes every channel as float32 (names as in the image: R, G, B, A, Y, ...). The file is
// written under a temporary name and renamed, so a failure never leaves a partial file.
void writeExr(const std::string& path, const Image& image);
// A band of rows of a larger image, as an EXR stores it (render --tile, penumbra merge): the
// whole image's size (its display window) and the band's first row (its data window starts
// there, at full width). A whole image is the band from row 0 of its own height.
struct ExrBand {
  int width = 0, height = 0;  // the whole image, pixels
  int firstRow = 0;
};
// Writes `rows` as the band of a fullHeight-row image that starts at row firstRow (0 at the
// top), atomically, like writeExr.
void writeExrBand(const std::string& path, const Image& rows, int fullHeight, int firstRow);
// Reads every channel of an EXR as float32 (its data window); `band`, if given, gets the
// windows. Throws InputError naming the file on failure.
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
// undone), channels named R, G, B, A or Y.
Image readPng(const std::string& path);

}  // namespace penumbra
