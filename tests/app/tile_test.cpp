// `render --tile I/N` and `penumbra merge`: a still split into tiles and joined again is the
// whole still, every channel bit for bit; bad tiles and bad --tile values are exit 2 with one line.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "cli_run.h"
#include "core/image_io.h"

namespace penumbra::test {
namespace {

// The still (96 x 72, boxes, 8^2 cells: 5 bands of 16 rows, 2 of them shared by tile 1 of 3)
// rendered whole and as 3 tiles.
const std::string kStill = "render " + scenePath("boxes.json") + " --width 96 --height 72 --light-cells 8";

void expectSameImage(const Image& a, const Image& b) {
  ASSERT_EQ(a.width(), b.width());
  ASSERT_EQ(a.height(), b.height());
  ASSERT_EQ(a.channels(), b.channels());
  for (size_t i = 0; i < a.data().size(); ++i) ASSERT_EQ(a.data()[i], b.data()[i]) << "value " << i;
}

class TiledStill : public ::testing::TestWithParam<const char*> {};

TEST_P(TiledStill, MergedTilesAreTheWholeImage) {
  const std::string m = GetParam();
  const bool traced = m != "lam";
  auto raysOf = [](const std::string& statsFile) {
    return nlohmann::json::parse(slurp(tempDir() / statsFile))["rays"]["total"].get<uint64_t>();
  };
  ASSERT_EQ(runPenumbra(kStill + " --method " + m + " --out whole_" + m + ".exr --stats whole_" + m + ".json").code, 0);
  uint64_t tileRays = 0;
  for (int i = 1; i <= 3; ++i) {
    const std::string tile = "t" + std::to_string(i) + "_" + m + ".exr", stats = "t" + std::to_string(i) + ".json";
    ASSERT_EQ(runPenumbra(kStill + " --method " + m + " --tile " + std::to_string(i) + "/3 --out " + tile +
                          " --stats " + stats).code, 0);
    if (traced) tileRays += raysOf(stats);
    ExrBand band;
    const Image t = readExr((tempDir() / tile).string(), &band);
    EXPECT_EQ(band.width, 96);
    EXPECT_EQ(band.height, 72);
    EXPECT_EQ(band.firstRow % 16, 0) << "a tile starts on the coherent tracer's scan tiles";
    EXPECT_LT(t.height(), 72);
  }
  CliRun merged = runPenumbra("merge t3_" + m + ".exr t1_" + m + ".exr t2_" + m + ".exr --out merged_" + m + ".exr");
  ASSERT_EQ(merged.code, 0) << merged.err;
  expectSameImage(readExr((tempDir() / ("whole_" + m + ".exr")).string()),
                  readExr((tempDir() / ("merged_" + m + ".exr")).string()));
  // Each tile traces only its own rows: the tiles' rays add up to the whole image's.
  if (traced) {
    EXPECT_EQ(tileRays, raysOf("whole_" + m + ".json"));
  }
}

// cbrt: coherence carries from pixel to pixel within a scan tile, so this is where a band
// boundary could change pixels; raytrace: brute force; lam: the GPU frame, cropped.
INSTANTIATE_TEST_SUITE_P(Methods, TiledStill, ::testing::Values("cbrt", "raytrace", "lam"),
                         [](const ::testing::TestParamInfo<const char*>& i) { return std::string(i.param); });

TEST(TiledStill, BadTilesAndBadTileValuesAreExitTwoWithOneLine) {
  ASSERT_EQ(runPenumbra(kStill + " --method raytrace --tile 1/2 --out a.exr").code, 0);
  ASSERT_EQ(runPenumbra(kStill + " --method raytrace --tile 2/2 --out b.exr").code, 0);
  ASSERT_EQ(runPenumbra("render " + scenePath("boxes.json") + " --width 80 --height 72 --light-cells 8"
                        " --method raytrace --tile 2/2 --out narrow.exr").code, 0);
  struct Bad {
    std::string args, says;
  };
  const Bad bad[] = {
      {"merge a.exr --out m.exr", "leave row 32 of the image empty"},
      {"merge a.exr a.exr b.exr --out m.exr", "tile 1/2 is also a.exr"},
      {"merge a.exr narrow.exr --out m.exr", "narrow.exr: rendered with other settings than a.exr (size=80x72)"},
      {"merge a.exr b.exr --out a.exr", "a.exr"},  // never overwrites a tile
      {"merge a.exr nothere.exr --out m.exr", "nothere.exr"},
      {kStill + " --tile 0/3 --out x.exr", "--tile: I: "},
      {kStill + " --tile 2 --out x.exr", "is not I/N"},
      {kStill + " --tile 1/3 --out x.png", "--tile writes an EXR"},
      {kStill + " --tile 6/6 --out x.exr", "has only 5 bands of 16 rows"},
  };
  for (const Bad& b : bad) {
    CliRun r = runPenumbra(b.args);
    EXPECT_EQ(r.code, 2) << b.args;
    EXPECT_EQ(lineCount(r.err), 1) << b.args << ": " << r.err;
    EXPECT_NE(r.err.find(b.says), std::string::npos) << b.args << ": " << r.err;
  }
  EXPECT_FALSE(std::filesystem::exists(tempDir() / "m.exr"));
  EXPECT_FALSE(std::filesystem::exists(tempDir() / "x.exr"));
}

}  // namespace
}  // namespace penumbra::test
