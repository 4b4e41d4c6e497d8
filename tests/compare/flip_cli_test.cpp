// `penumbra compare --metric flip` and `render --expect --metric flip` run as a user would:
// exit 0 on identical images, 3 above the tolerance, 2 (one line naming the file) on EXR or grey.
#include <gtest/gtest.h>

#include <filesystem>

#include "cli_run.h"
#include "core/image_io.h"

namespace fs = std::filesystem;
using namespace penumbra;
using namespace penumbra::test;

namespace {

std::string q(const fs::path& p) { return "'" + p.string() + "'"; }

// A 24 x 16 colour image and the same with a 3 x 3 block changed from dark to light.
void writePair(const fs::path& expected, const fs::path& actual) {
  Image img(24, 16, {"R", "G", "B"});
  for (int y = 0; y < 16; ++y)
    for (int x = 0; x < 24; ++x) {
      img.at(x, y, 0) = static_cast<float>(x) / 23.0f;
      img.at(x, y, 1) = static_cast<float>(y) / 15.0f;
      img.at(x, y, 2) = 0.2f;
    }
  writePng(expected.string(), img, PngEncoding::kDisplayColor);
  for (int y = 6; y < 9; ++y)
    for (int x = 10; x < 13; ++x)
      for (int c = 0; c < 3; ++c) img.at(x, y, c) = 0.95f;
  writePng(actual.string(), img, PngEncoding::kDisplayColor);
}

}  // namespace

TEST(FlipCli, IdenticalImagesExitZeroWithOneLineNamingTheMetric) {
  fs::path e = tempDir() / "fid_e.png", a = tempDir() / "fid_a.png";
  writePair(e, a);
  CliRun r = runPenumbra("compare " + q(e) + " " + q(e) + " --metric flip");
  EXPECT_EQ(r.code, 0) << r.out << r.err;
  EXPECT_EQ(lineCount(r.out), 1) << r.out;
  EXPECT_EQ(r.out.rfind("PASS: 0 of 384 pixels", 0), 0u) << r.out;
  EXPECT_NE(r.out.find("max 0, mean 0, p99 0; channels R,G,B; metric flip at 67.02 ppd"), std::string::npos) << r.out;
}

TEST(FlipCli, AboveTheToleranceExitsThree) {
  fs::path e = tempDir() / "fab_e.png", a = tempDir() / "fab_a.png", diff = tempDir() / "fab_diff.png",
           report = tempDir() / "fab.html";
  writePair(e, a);
  fs::remove(diff);
  fs::remove(report);
  CliRun r = runPenumbra("compare " + q(e) + " " + q(a) + " --metric flip --max-diff 0.1 --diff " + q(diff) +
                         " --report " + q(report));
  EXPECT_EQ(r.code, 3) << r.out << r.err;
  EXPECT_EQ(lineCount(r.out), 1) << r.out;
  EXPECT_EQ(r.out.rfind("FAIL: ", 0), 0u) << r.out;
  EXPECT_TRUE(r.err.empty()) << r.err;
  EXPECT_TRUE(fs::exists(diff));
  EXPECT_NE(slurp(report).find("flip at 67.02 ppd"), std::string::npos);
  // FLIP is at most 1: --max-diff 1 passes anything; a wide enough --max-fraction passes too.
  EXPECT_EQ(runPenumbra("compare " + q(e) + " " + q(a) + " --metric flip --max-diff 1").code, 0);
  EXPECT_EQ(runPenumbra("compare " + q(e) + " " + q(a) + " --metric flip --max-diff 0.1 --max-fraction 0.5").code, 0);
  // --ppd changes the figures and is named.
  CliRun ppd = runPenumbra("compare " + q(e) + " " + q(a) + " --metric flip --ppd 20");
  EXPECT_EQ(ppd.code, 3);
  EXPECT_NE(ppd.out.find("metric flip at 20 ppd"), std::string::npos) << ppd.out;
  EXPECT_NE(ppd.out.substr(ppd.out.find("max ")), r.out.substr(r.out.find("max "))) << ppd.out;
}

TEST(FlipCli, ExrGreyAndOtherChannelsExitTwoWithOneLine) {
  fs::path e = tempDir() / "fx_e.png", a = tempDir() / "fx_a.png", ee = tempDir() / "fx_e.exr",
           ea = tempDir() / "fx_a.exr", g = tempDir() / "fx_grey.png";
  writePair(e, a);
  writeExr(ee.string(), readPng(e.string()));
  writeExr(ea.string(), readPng(a.string()));
  writePng(g.string(), Image(24, 16, {"Y"}, 0.5f), PngEncoding::kLinearGrey);
  struct Case {
    std::string args, named;
  };
  for (const Case& c : {Case{q(ee) + " " + q(ea), "fx_e.exr"}, Case{q(g) + " " + q(g), "fx_grey.png"},
                        Case{q(e) + " " + q(a) + " --channel G", "--channel"},
                        Case{q(e) + " " + q(a) + " --ppd 0.5", "--ppd"}}) {
    CliRun r = runPenumbra("compare " + c.args + " --metric flip");
    EXPECT_EQ(r.code, 2) << c.args << r.out << r.err;
    EXPECT_EQ(lineCount(r.err), 1) << r.err;
    EXPECT_NE(r.err.find(c.named), std::string::npos) << r.err;
    EXPECT_TRUE(r.out.empty()) << r.out;
  }
  // The same EXRs compare by absolute difference.
  EXPECT_EQ(runPenumbra("compare " + q(ee) + " " + q(ee)).code, 0);
}

TEST(FlipCli, RenderExpectTakesTheFlipFlags) {
  const std::string base =
      "render " + scenePath("boxes.json") + " --width 48 --height 36 --method hard --lam-size 128 ";
  fs::path golden = tempDir() / "fgolden_hard.png", out = tempDir() / "fout.png";
  ASSERT_EQ(runPenumbra(base + "--out " + q(golden)).code, 0);
  CliRun pass = runPenumbra(base + "--out " + q(out) + " --expect " + q(golden) + " --metric flip");
  EXPECT_EQ(pass.code, 0) << pass.out << pass.err;
  EXPECT_NE(pass.out.find("metric flip at 67.02 ppd"), std::string::npos) << pass.out;
  // No shadow: the shadowed floor differs by far more than FLIP 0.1.
  CliRun fail = runPenumbra("render " + scenePath("boxes.json") + " --width 48 --height 36 --method none --out " +
                            q(out) + " --expect " + q(golden) + " --metric flip --max-diff 0.1 --ppd 30");
  EXPECT_EQ(fail.code, 3) << fail.out << fail.err;
  EXPECT_NE(fail.out.find("metric flip at 30 ppd"), std::string::npos) << fail.out;
  // An EXR render cannot be checked with FLIP: refused (before or after rendering), exit 2.
  fs::path exr = tempDir() / "fout.exr";
  ASSERT_EQ(runPenumbra(base + "--out " + q(exr)).code, 0);
  CliRun refused = runPenumbra(base + "--out " + q(exr) + " --expect " + q(exr) + " --metric flip");
  EXPECT_EQ(refused.code, 2) << refused.out << refused.err;
  EXPECT_NE(refused.err.find("fout.exr"), std::string::npos) << refused.err;
}
