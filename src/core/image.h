// Image: a float image with named channels, row 0 at the top, and its statistics helpers.
#pragma once
#include <string>
#include <vector>

namespace penumbra {

// Pixels are stored row-major, row 0 at the image's top, channels interleaved.
class Image {
 public:
  Image() = default;
  Image(int width, int height, std::vector<std::string> channels, float fill = 0.0f);

  int width() const { return width_; }
  int height() const { return height_; }
  int channelCount() const { return static_cast<int>(channels_.size()); }
  const std::vector<std::string>& channels() const { return channels_; }
  // Index of the named channel, or -1.
  int channelIndex(const std::string& name) const;

  float& at(int x, int y, int c) { return data_[index(x, y, c)]; }
  float at(int x, int y, int c) const { return data_[index(x, y, c)]; }
  std::vector<float>& data() { return data_; }
  const std::vector<float>& data() const { return data_; }

  // One channel as a single-channel image named `name` (default: the same name).
  Image channel(int c, const std::string& name = "") const;
  // True when every value is finite.
  bool allFinite() const;
  // Flip rows: converts between row-0-at-top and GL's row-0-at-bottom read-backs.
  void flipVertically();

 private:
  size_t index(int x, int y, int c) const {
    return (static_cast<size_t>(y) * width_ + x) * channels_.size() + c;
  }
  int width_ = 0;
  int height_ = 0;
  std::vector<std::string> channels_;
  std::vector<float> data_;
};

// `image` with one more channel, `name`, holding channel 0 of `source` (same size): how EXR
// stills gather colour, attenuation and ray counts into one file.
Image withChannel(const Image& image, const Image& source, const std::string& name);

// Composites a colour image (R, G, B premultiplied by the coverage A) over an opaque linear
// background: RGB += background * (1 - A), A = 1.
void compositeOver(Image& colour, float r, float g, float b);

// Linear to sRGB transfer (IEC 61966-2-1), input clamped to [0, 1].
float linearToSrgb(float linear);

}  // namespace penumbra
