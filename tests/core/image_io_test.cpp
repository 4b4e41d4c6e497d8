// Tests for core/image_io: EXR and PNG round trips, atomic writes.
#include "core/image_io.h"

#include <gtest/gtest.h>
#include <png.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "core/error.h"

namespace penumbra {

namespace fs = std::filesystem;

static fs::path tempDir() {
  fs::path d = fs::temp_directory_path() / ("penumbra_core_test_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}

TEST(ImageIo, ExrRoundTripKeepsChannelsAndRows) {
  Image img(5, 3, {"Y", "A"});
  for (int y = 0; y < 3; ++y)
    for (int x = 0; x < 5; ++x) {
      img.at(x, y, 0) = x * 0.1f + y;
      img.at(x, y, 1) = (x + y) % 2;
    }
  fs::path p = tempDir() / "rt.exr";
  writeExr(p.string(), img);
  Image back = readExr(p.string());
  ASSERT_EQ(back.width(), 5);
  ASSERT_EQ(back.height(), 3);
  int yc = back.channelIndex("Y"), ac = back.channelIndex("A");
  ASSERT_GE(yc, 0);
  ASSERT_GE(ac, 0);
  for (int y = 0; y < 3; ++y)
    for (int x = 0; x < 5; ++x) {
      EXPECT_EQ(back.at(x, y, yc), img.at(x, y, 0));
      EXPECT_EQ(back.at(x, y, ac), img.at(x, y, 1));
    }
}

TEST(ImageIo, GreyPng16IsLinearAndExact) {
  Image img(4, 2, {"Y"});
  for (int i = 0; i < 8; ++i) img.data()[i] = i / 7.0f;
  fs::path p = tempDir() / "grey.png";
  writePng(p.string(), img, PngEncoding::kLinearGrey);
  Image back = readPng(p.string());
  ASSERT_EQ(back.channelCount(), 1);
  for (int i = 0; i < 8; ++i) EXPECT_NEAR(back.data()[i], i / 7.0f, 1.0f / 65535.0f);
}

TEST(ImageIo, ColourPngIsSrgbEncoded) {
  Image img(1, 1, {"R", "G", "B"});
  img.data() = {0.0f, 0.21586f, 1.0f};  // linear 0.21586 is sRGB 128/255
  fs::path p = tempDir() / "c.png";
  writePng(p.string(), img, PngEncoding::kSrgbColor);
  Image back = readPng(p.string());
  EXPECT_NEAR(back.data()[0], 0.0f, 1e-6f);
  EXPECT_NEAR(back.data()[1], 128.0f / 255.0f, 1.0f / 255.0f);
  EXPECT_NEAR(back.data()[2], 1.0f, 1e-6f);
}

// Writes a PNG through libpng's simplified API, independently of writePng.
static void writeRawPng(const fs::path& p, int w, int h, png_uint_32 format, const void* pixels) {
  png_image img{};
  img.version = PNG_IMAGE_VERSION;
  img.width = static_cast<png_uint_32>(w);
  img.height = static_cast<png_uint_32>(h);
  img.format = format;
  ASSERT_TRUE(png_image_write_to_file(&img, p.string().c_str(), 0, pixels, 0, nullptr)) << img.message;
}

TEST(ImageIo, EightBitGreyPngIsReadAsStored) {
  const unsigned char grey[3] = {0, 128, 255};
  fs::path p = tempDir() / "grey8.png";
  writeRawPng(p, 3, 1, PNG_FORMAT_GRAY, grey);
  Image back = readPng(p.string());
  ASSERT_EQ(back.channels(), std::vector<std::string>{"Y"});
  for (int x = 0; x < 3; ++x) EXPECT_EQ(back.at(x, 0, 0), grey[x] / 255.0f);
}

TEST(ImageIo, SixteenBitColourPngIsReadExactly) {
  const png_uint_16 rgb[6] = {0, 1, 65535, 12345, 40000, 65534};
  fs::path p = tempDir() / "rgb16.png";
  writeRawPng(p, 2, 1, PNG_FORMAT_LINEAR_RGB, rgb);
  Image back = readPng(p.string());
  ASSERT_EQ(back.channels(), (std::vector<std::string>{"R", "G", "B"}));
  for (int i = 0; i < 6; ++i) EXPECT_EQ(back.data()[i], rgb[i] / 65535.0f) << i;
}

TEST(ImageIo, EncodePngIsTheFileWritePngWrites) {
  Image img(3, 2, {"R", "G", "B"});
  for (size_t i = 0; i < img.data().size(); ++i) img.data()[i] = static_cast<float>(i) / 17.0f;
  fs::path p = tempDir() / "same.png";
  writePng(p.string(), img, PngEncoding::kSrgbColor);
  std::ifstream in(p, std::ios::binary);
  std::vector<unsigned char> file((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(file, encodePng(img, PngEncoding::kSrgbColor));
  // kDisplayColor stores the values as they are, without the transfer curve.
  fs::path q = tempDir() / "display.png";
  writePng(q.string(), img, PngEncoding::kDisplayColor);
  Image back = readPng(q.string());
  for (size_t i = 0; i < img.data().size(); ++i)
    EXPECT_EQ(back.data()[i], std::round(img.data()[i] * 255.0f) / 255.0f) << i;
}

TEST(ImageIo, FailedWriteLeavesNoFile) {
  fs::path p = tempDir() / "no_such_dir" / "x.exr";
  Image img(2, 2, {"Y"});
  EXPECT_THROW(writeExr(p.string(), img), InputError);
  EXPECT_FALSE(fs::exists(p));
}

// The write succeeds but the rename into place fails: the destination is an existing,
// non-empty folder (rename(2) refuses to put a file over a directory). The folder and its
// content stay as they were, and the temporary (core/atomic_file.cpp names it
// .<stem>.tmp<pid><ext> beside the destination) is gone: the folder holding the destination
// lists nothing else.
TEST(ImageIo, FailedRenameLeavesTheDestinationAndNoTemporary) {
  const fs::path dir = tempDir() / "rename_fails";
  fs::remove_all(dir);
  fs::create_directories(dir);
  Image img(4, 3, {"Y"});
  for (float& v : img.data()) v = 0.5f;
  Image rgb(4, 3, {"R", "G", "B"});
  for (const std::string name : {"x.exr", "x.png"}) {
    const fs::path dest = dir / name;
    fs::create_directories(dest);
    std::ofstream(dest / "keep.txt") << "old";
    const std::string tmp = (dir / ("." + dest.stem().string() + ".tmp" + std::to_string(::getpid()) +
                                    dest.extension().string())).string();
    try {
      if (name == "x.exr")
        writeExr(dest.string(), img);
      else
        writePng(dest.string(), rgb, PngEncoding::kSrgbColor);
      ADD_FAILURE() << name << ": writing over a folder did not fail";
    } catch (const InputError& e) {
      // The rename's failure, not the open's: the message names the destination.
      EXPECT_NE(std::string(e.what()).find(dest.string()), std::string::npos) << e.what();
    }
    EXPECT_TRUE(fs::is_directory(dest)) << name;
    std::vector<std::string> inside;
    for (const auto& f : fs::directory_iterator(dest)) inside.push_back(f.path().filename().string());
    EXPECT_EQ(inside, std::vector<std::string>{"keep.txt"}) << name;
    std::ifstream in(dest / "keep.txt");
    std::string kept((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    EXPECT_EQ(kept, "old") << name;
    EXPECT_FALSE(fs::exists(tmp)) << tmp;
    std::vector<std::string> beside;
    for (const auto& f : fs::directory_iterator(dir)) beside.push_back(f.path().filename().string());
    std::sort(beside.begin(), beside.end());
    const std::vector<std::string> folders =
        name == "x.exr" ? std::vector<std::string>{"x.exr"} : std::vector<std::string>{"x.exr", "x.png"};
    EXPECT_EQ(beside, folders) << name << ": a temporary was left behind";
  }
  fs::remove_all(dir);
}

TEST(ImageIo, UnreadableFileIsInputError) {
  fs::path p = tempDir() / "garbage.exr";
  std::ofstream(p) << "not an exr";
  try {
    readExr(p.string());
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("garbage.exr"), std::string::npos);
  }
}

}  // namespace penumbra
