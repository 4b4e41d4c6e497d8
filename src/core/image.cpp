// Image: storage and small helpers.
#include "core/image.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"

namespace penumbra {

Image::Image(int width, int height, std::vector<std::string> channels, float fill)
    : width_(width), height_(height), channels_(std::move(channels)) {
  PENUMBRA_CHECK(width >= 0 && height >= 0 && !channels_.empty(), "bad image shape");
  data_.assign(static_cast<size_t>(width) * height * channels_.size(), fill);
}

int Image::channelIndex(const std::string& name) const {
  for (size_t i = 0; i < channels_.size(); ++i)
    if (channels_[i] == name) return static_cast<int>(i);
  return -1;
}

Image Image::channel(int c, const std::string& name) const {
  PENUMBRA_CHECK(c >= 0 && c < channelCount(), "channel out of range");
  Image out(width_, height_, {name.empty() ? channels_[c] : name});
  for (int y = 0; y < height_; ++y)
    for (int x = 0; x < width_; ++x) out.at(x, y, 0) = at(x, y, c);
  return out;
}

bool Image::allFinite() const {
  return std::all_of(data_.begin(), data_.end(), [](float v) { return std::isfinite(v); });
}

void Image::flipVertically() {
  size_t row = static_cast<size_t>(width_) * channels_.size();
  for (int y = 0; y < height_ / 2; ++y)
    std::swap_ranges(data_.begin() + y * row, data_.begin() + (y + 1) * row,
                     data_.begin() + (height_ - 1 - y) * row);
}

Image withChannel(const Image& image, const Image& source, const std::string& name) {
  PENUMBRA_CHECK(source.width() == image.width() && source.height() == image.height() && source.channelCount() > 0,
                 "withChannel: the source image differs in size");
  std::vector<std::string> names = image.channels();
  names.push_back(name);
  Image out(image.width(), image.height(), names);
  const int n = image.channelCount();
  for (int y = 0; y < image.height(); ++y)
    for (int x = 0; x < image.width(); ++x) {
      for (int c = 0; c < n; ++c) out.at(x, y, c) = image.at(x, y, c);
      out.at(x, y, n) = source.at(x, y, 0);
    }
  return out;
}

void compositeOver(Image& colour, float r, float g, float b) {
  const int cr = colour.channelIndex("R"), cg = colour.channelIndex("G"), cb = colour.channelIndex("B");
  const int ca = colour.channelIndex("A");
  PENUMBRA_CHECK(cr >= 0 && cg >= 0 && cb >= 0 && ca >= 0, "compositeOver needs R, G, B, A");
  for (int y = 0; y < colour.height(); ++y)
    for (int x = 0; x < colour.width(); ++x) {
      const float t = 1.0f - std::clamp(colour.at(x, y, ca), 0.0f, 1.0f);
      colour.at(x, y, cr) += r * t;
      colour.at(x, y, cg) += g * t;
      colour.at(x, y, cb) += b * t;
      colour.at(x, y, ca) = 1.0f;
    }
}

float linearToSrgb(float v) {
  v = std::clamp(v, 0.0f, 1.0f);
  return v <= 0.0031308f ? 12.92f * v : 1.055f * std::pow(v, 1.0f / 2.4f) - 0.055f;
}

void throwInternal(const char* expr, const char* file, int line, const std::string& what) {
  throw InternalError(std::string(file) + ":" + std::to_string(line) + ": check failed (" + expr +
                      "): " + what);
}

}  // namespace penumbra
