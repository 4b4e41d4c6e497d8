// Image files through OpenEXR and libpng.
#include "core/image_io.h"

#include <png.h>

#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfInputFile.h>
#include <OpenEXR/ImfOutputFile.h>
#include <OpenEXR/ImfStringAttribute.h>
#include <cmath>
#include <cstdio>
#include <memory>
#include <vector>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/text_file.h"

namespace penumbra {

namespace {

// An image file's claimed size against the limits; InputError naming the file otherwise.
void checkImageSize(const std::string& path, const char* what, int64_t w, int64_t h) {
  if (w < 1 || h < 1 || w > kMaxImageSide || h > kMaxImageSide)
    throw InputError(path + ": " + what + " of " + std::to_string(w) + " x " + std::to_string(h) +
                     " pixels (images are read up to " + std::to_string(kMaxImageSide) + " per side)");
}

}  // namespace

void writeExr(const std::string& path, const Image& image) { writeExrBand(path, image, image.height(), 0); }

void writeExrBand(const std::string& path, const Image& image, int fullHeight, int firstRow,
                  const std::vector<std::pair<std::string, std::string>>& tags) {
  PENUMBRA_CHECK(firstRow >= 0 && firstRow + image.height() <= fullHeight, "writeExrBand: the band lies outside the image");
  writeAtomically(path, [&](const std::string& tmp) {
    try {
      const Imath::Box2i display(Imath::V2i(0, 0), Imath::V2i(image.width() - 1, fullHeight - 1));
      const Imath::Box2i data(Imath::V2i(0, firstRow), Imath::V2i(image.width() - 1, firstRow + image.height() - 1));
      Imf::Header header(display, data);
      for (const auto& [name, value] : tags) {
        PENUMBRA_CHECK(name.rfind("penumbra:", 0) == 0, "writeExrBand: a tag's name starts with penumbra:");
        header.insert(name, Imf::StringAttribute(value));
      }
      Imf::FrameBuffer fb;
      const size_t xStride = sizeof(float) * image.channelCount();
      const size_t yStride = xStride * image.width();
      // The frame buffer is addressed by absolute row: base points at row 0 of the whole image.
      char* base = reinterpret_cast<char*>(const_cast<float*>(image.data().data())) -
                   static_cast<ptrdiff_t>(firstRow) * static_cast<ptrdiff_t>(yStride);
      for (int c = 0; c < image.channelCount(); ++c) {
        header.channels().insert(image.channels()[c], Imf::Channel(Imf::FLOAT));
        fb.insert(image.channels()[c],
                  Imf::Slice(Imf::FLOAT, base + c * sizeof(float), xStride, yStride));
      }
      Imf::OutputFile file(tmp.c_str(), header);
      file.setFrameBuffer(fb);
      file.writePixels(image.height());
    } catch (const std::exception& e) {
      throw InputError(path + ": cannot write EXR: " + e.what());
    }
  });
}

Image readExr(const std::string& path, ExrBand* band) {
  checkInputFile(path);  // a FIFO or device would block OpenEXR's open
  try {
    Imf::InputFile file(path.c_str());
    Imath::Box2i dw = file.header().dataWindow();
    // Sizes from the header, checked before anything is allocated: a few bytes can claim any.
    checkImageSize(path, "EXR", static_cast<int64_t>(dw.max.x) - dw.min.x + 1, static_cast<int64_t>(dw.max.y) - dw.min.y + 1);
    {
      const Imath::Box2i disp = file.header().displayWindow();
      checkImageSize(path, "EXR display window", static_cast<int64_t>(disp.max.x) - disp.min.x + 1,
                     static_cast<int64_t>(disp.max.y) - disp.min.y + 1);
      int count = 0;
      for (auto it = file.header().channels().begin(); it != file.header().channels().end(); ++it) ++count;
      if (count < 1 || count > kMaxImageChannels)
        throw InputError(path + ": EXR with " + std::to_string(count) + " channels (1 to " +
                         std::to_string(kMaxImageChannels) + " are read)");
    }
    if (band) {
      const Imath::Box2i disp = file.header().displayWindow();
      band->width = disp.max.x - disp.min.x + 1;
      band->height = disp.max.y - disp.min.y + 1;
      band->firstRow = dw.min.y - disp.min.y;
      if (dw.min.x != disp.min.x || dw.max.x != disp.max.x)
        throw InputError(path + ": its data window is not the full width of its display window");
      for (auto it = file.header().begin(); it != file.header().end(); ++it) {
        const std::string name = it.name();
        if (name.rfind("penumbra:", 0) != 0) continue;
        const auto* text = dynamic_cast<const Imf::StringAttribute*>(&it.attribute());
        if (!text) throw InputError(path + ": its attribute " + name + " is not a string");
        band->tags.emplace_back(name, text->value());
      }
      for (auto it = file.header().channels().begin(); it != file.header().channels().end(); ++it)
        if (it.channel().type != Imf::FLOAT) band->allFloat = false;
    }
    int w = dw.max.x - dw.min.x + 1, h = dw.max.y - dw.min.y + 1;
    std::vector<std::string> names;
    for (auto it = file.header().channels().begin(); it != file.header().channels().end(); ++it)
      names.push_back(it.name());
    Image image(w, h, names);
    Imf::FrameBuffer fb;
    const size_t xStride = sizeof(float) * names.size();
    char* base = reinterpret_cast<char*>(image.data().data()) -
                 (static_cast<ptrdiff_t>(dw.min.x) + static_cast<ptrdiff_t>(dw.min.y) * w) * xStride;
    for (size_t c = 0; c < names.size(); ++c)
      fb.insert(names[c], Imf::Slice(Imf::FLOAT, base + c * sizeof(float), xStride, xStride * w));
    file.setFrameBuffer(fb);
    file.readPixels(dw.min.y, dw.max.y);
    return image;
  } catch (const InputError&) {
    throw;
  } catch (const std::exception& e) {
    throw InputError(path + ": cannot read EXR: " + e.what());
  }
}

namespace {

struct PngEncoder {
  png_structp png = nullptr;
  png_infop info = nullptr;
  ~PngEncoder() {
    if (png) png_destroy_write_struct(&png, info ? &info : nullptr);
  }
};

void appendBytes(png_structp png, png_bytep data, png_size_t n) {
  auto* out = static_cast<std::vector<unsigned char>*>(png_get_io_ptr(png));
  out->insert(out->end(), data, data + n);
}

std::vector<unsigned char> encodePngRows(int w, int h, int channels, int bitDepth, bool srgb,
                                         const std::vector<unsigned char>& rows) {
  std::vector<unsigned char> out;
  PngEncoder enc;
  enc.png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  if (enc.png) enc.info = png_create_info_struct(enc.png);
  if (!enc.png || !enc.info) throw InternalError("libpng: out of memory");
  if (setjmp(png_jmpbuf(enc.png))) throw InternalError("libpng failed to encode a PNG");
  png_set_write_fn(enc.png, &out, appendBytes, nullptr);
  int type = channels == 1 ? PNG_COLOR_TYPE_GRAY
             : channels == 3 ? PNG_COLOR_TYPE_RGB
                             : PNG_COLOR_TYPE_RGBA;
  png_set_IHDR(enc.png, enc.info, w, h, bitDepth, type, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  if (srgb) png_set_sRGB(enc.png, enc.info, PNG_sRGB_INTENT_PERCEPTUAL);
  png_write_info(enc.png, enc.info);
  const size_t stride = static_cast<size_t>(w) * channels * (bitDepth / 8);
  for (int y = 0; y < h; ++y)
    png_write_row(enc.png, const_cast<png_bytep>(rows.data() + y * stride));
  png_write_end(enc.png, nullptr);
  return out;
}

unsigned char toByte(float v) {
  return static_cast<unsigned char>(std::lround(255.0f * std::clamp(v, 0.0f, 1.0f)));
}

}  // namespace

std::vector<unsigned char> encodePng(const Image& image, PngEncoding encoding) {
  const int w = image.width(), h = image.height();
  std::vector<unsigned char> bytes;
  int channels = 1, bitDepth = 16;
  if (encoding == PngEncoding::kLinearGrey) {
    bytes.resize(static_cast<size_t>(w) * h * 2);
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        float v = std::clamp(image.at(x, y, 0), 0.0f, 1.0f);
        auto q = static_cast<unsigned>(std::lround(v * 65535.0f));
        size_t i = (static_cast<size_t>(y) * w + x) * 2;
        bytes[i] = static_cast<unsigned char>(q >> 8);  // PNG is big-endian
        bytes[i + 1] = static_cast<unsigned char>(q & 0xff);
      }
  } else {
    int r = image.channelIndex("R"), g = image.channelIndex("G"), b = image.channelIndex("B");
    int a = image.channelIndex("A");
    PENUMBRA_CHECK(r >= 0 && g >= 0 && b >= 0, "colour PNG needs R, G, B channels");
    const bool transfer = encoding == PngEncoding::kSrgbColor;
    auto encode = [&](float v) { return toByte(transfer ? linearToSrgb(v) : v); };
    channels = a >= 0 ? 4 : 3;
    bitDepth = 8;
    bytes.resize(static_cast<size_t>(w) * h * channels);
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        size_t i = (static_cast<size_t>(y) * w + x) * channels;
        bytes[i + 0] = encode(image.at(x, y, r));
        bytes[i + 1] = encode(image.at(x, y, g));
        bytes[i + 2] = encode(image.at(x, y, b));
        if (a >= 0) bytes[i + 3] = toByte(image.at(x, y, a));
      }
  }
  return encodePngRows(w, h, channels, bitDepth, bitDepth == 8, bytes);
}

void writePng(const std::string& path, const Image& image, PngEncoding encoding) {
  const std::vector<unsigned char> png = encodePng(image, encoding);
  writeAtomically(path, [&](const std::string& tmp) {
    FILE* fp = std::fopen(tmp.c_str(), "wb");
    if (!fp) throw InputError(path + ": cannot open for writing");
    const bool ok = std::fwrite(png.data(), 1, png.size(), fp) == png.size();
    if (std::fclose(fp) != 0 || !ok) throw InputError(path + ": write failed");
  });
}

Image readPng(const std::string& path) {
  checkInputFile(path);  // a FIFO or device would block libpng's open
  png_image img{};
  img.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&img, path.c_str()))
    throw InputError(path + ": cannot read PNG: " + img.message);
  struct Free {
    png_image& img;
    ~Free() { png_image_free(&img); }
  } release{img};
  checkImageSize(path, "PNG", img.width, img.height);  // from its header, before decoding
  const bool grey = (img.format & PNG_FORMAT_FLAG_COLOR) == 0;
  const bool alpha = (img.format & PNG_FORMAT_FLAG_ALPHA) != 0;
  // Read at the file's own depth: libpng's simplified API then applies no transfer curve
  // (it takes 8-bit data as sRGB and 16-bit data as linear, and converts only between them).
  const bool sixteen = (img.format & PNG_FORMAT_FLAG_LINEAR) != 0;
  std::vector<std::string> names;
  if (grey) {
    img.format = sixteen ? PNG_FORMAT_LINEAR_Y : PNG_FORMAT_GRAY;
    names = {"Y"};
  } else if (alpha) {
    img.format = sixteen ? PNG_FORMAT_LINEAR_RGB_ALPHA : PNG_FORMAT_RGBA;
    names = {"R", "G", "B", "A"};
  } else {
    img.format = sixteen ? PNG_FORMAT_LINEAR_RGB : PNG_FORMAT_RGB;
    names = {"R", "G", "B"};
  }
  Image out(static_cast<int>(img.width), static_cast<int>(img.height), names);
  if (sixteen) {
    std::vector<png_uint_16> buf(PNG_IMAGE_SIZE(img) / 2);
    if (!png_image_finish_read(&img, nullptr, buf.data(), 0, nullptr))
      throw InputError(path + ": cannot read PNG: " + img.message);
    for (size_t i = 0; i < buf.size(); ++i) out.data()[i] = buf[i] / 65535.0f;
    if (alpha) {  // libpng premultiplies 16-bit colour by alpha: undo it
      for (size_t i = 0; i + 3 < buf.size(); i += 4)
        if (buf[i + 3] > 0)
          for (size_t c = 0; c < 3; ++c) out.data()[i + c] = static_cast<float>(buf[i + c]) / buf[i + 3];
    }
  } else {
    std::vector<png_byte> buf(PNG_IMAGE_SIZE(img));
    if (!png_image_finish_read(&img, nullptr, buf.data(), 0, nullptr))
      throw InputError(path + ": cannot read PNG: " + img.message);
    for (size_t i = 0; i < buf.size(); ++i) out.data()[i] = buf[i] / 255.0f;
  }
  return out;
}

}  // namespace penumbra
