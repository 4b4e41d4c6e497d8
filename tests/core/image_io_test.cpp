// Tests for core/image_io: EXR and PNG round trips, atomic writes.
#include "core/image_io.h"

#include <gtest/gtest.h>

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

TEST(ImageIo, FailedWriteLeavesNoFile) {
  fs::path p = tempDir() / "no_such_dir" / "x.exr";
  Image img(2, 2, {"Y"});
  EXPECT_THROW(writeExr(p.string(), img), InputError);
  EXPECT_FALSE(fs::exists(p));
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
