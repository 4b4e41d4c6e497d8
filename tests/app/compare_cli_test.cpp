// `penumbra compare`, `render --expect` and `init-test` run as a user would: exit codes 0, 2, 3,
// the one summary line, the diff image and the report, PENUMBRA_THREADS.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "cli_run.h"
#include "core/image_io.h"

namespace fs = std::filesystem;
using namespace penumbra;
using namespace penumbra::test;

namespace {

std::string q(const fs::path& p) { return "'" + p.string() + "'"; }

// A 20 x 10 colour image (the values as stored) and the same with one pixel changed by 0.2.
void writePair(const fs::path& expected, const fs::path& actual, bool alpha = false) {
  Image img(20, 10, alpha ? std::vector<std::string>{"R", "G", "B", "A"} : std::vector<std::string>{"R", "G", "B"});
  for (size_t i = 0; i < img.data().size(); ++i) img.data()[i] = static_cast<float>(i % 7) / 10.0f;
  writePng(expected.string(), img, PngEncoding::kDisplayColor);
  img.at(13, 4, 1) += 0.2f;
  writePng(actual.string(), img, PngEncoding::kDisplayColor);
}

int countOf(const std::string& s, const std::string& what) {
  int n = 0;
  for (size_t at = s.find(what); at != std::string::npos; at = s.find(what, at + 1)) ++n;
  return n;
}

}  // namespace

TEST(CompareCli, IdenticalImagesExitZeroWithOneLine) {
  fs::path e = tempDir() / "id_e.png", a = tempDir() / "id_a.png";
  writePair(e, a);
  CliRun r = runPenumbra("compare " + q(e) + " " + q(e));
  EXPECT_EQ(r.code, 0) << r.out << r.err;
  EXPECT_EQ(lineCount(r.out), 1) << r.out;
  EXPECT_EQ(r.out.rfind("PASS: 0 of 200 pixels", 0), 0u) << r.out;
}

TEST(CompareCli, OneChangedPixelExitsThreeWithItsFraction) {
  fs::path e = tempDir() / "px_e.png", a = tempDir() / "px_a.png";
  writePair(e, a);
  CliRun r = runPenumbra("compare " + q(e) + " " + q(a) + " --max-diff 0.1");
  EXPECT_EQ(r.code, 3) << r.out << r.err;
  EXPECT_EQ(lineCount(r.out), 1) << r.out;
  EXPECT_EQ(r.out.rfind("FAIL: 1 of 200 pixels differ by more than 0.1 (fraction 0.005, allowed 0)", 0), 0u) << r.out;
  EXPECT_TRUE(r.err.empty()) << r.err;
  // Within the tolerance, or within the allowed fraction: exit 0.
  EXPECT_EQ(runPenumbra("compare " + q(e) + " " + q(a) + " --max-diff 0.25").code, 0);
  EXPECT_EQ(runPenumbra("compare " + q(e) + " " + q(a) + " --max-diff 0.1 --max-fraction 0.005").code, 0);
  EXPECT_EQ(runPenumbra("compare " + q(e) + " " + q(a) + " --channel R,B").code, 0);  // G changed
  EXPECT_EQ(runPenumbra("compare " + q(e) + " " + q(a) + " --channel G").code, 3);
}

TEST(CompareCli, SizeChannelAndFormatMismatchesExitTwoWithOneLine) {
  fs::path e = tempDir() / "mm_e.png", a = tempDir() / "mm_a.png", rgba = tempDir() / "mm_rgba.png",
           small = tempDir() / "mm_small.png", exr = tempDir() / "mm.exr";
  writePair(e, a);
  writePair(rgba, tempDir() / "mm_rgba2.png", true);
  writePng(small.string(), Image(4, 4, {"R", "G", "B"}, 0.5f), PngEncoding::kSrgbColor);
  writeExr(exr.string(), Image(20, 10, {"R", "G", "B"}, 0.5f));
  for (const fs::path& other : {small, rgba, exr}) {
    CliRun r = runPenumbra("compare " + q(e) + " " + q(other));
    EXPECT_EQ(r.code, 2) << other << r.out << r.err;
    EXPECT_EQ(lineCount(r.err), 1) << r.err;
    EXPECT_NE(r.err.find(other.filename().string()), std::string::npos) << r.err;
    EXPECT_TRUE(r.out.empty()) << r.out;
  }
  CliRun missing = runPenumbra("compare " + q(e) + " " + q(tempDir() / "nope.png"));
  EXPECT_EQ(missing.code, 2);
  EXPECT_NE(missing.err.find("nope.png"), std::string::npos) << missing.err;
  EXPECT_EQ(runPenumbra("compare " + q(e) + " " + q(a) + " --channel Z").code, 2);
  EXPECT_EQ(runPenumbra("compare " + q(e) + " " + q(a) + " --mask coverage").code, 2);  // no A
  EXPECT_EQ(runPenumbra("compare " + q(e) + " " + q(a) + " --metric blurry").code, 2);  // flip: flip_cli_test
  EXPECT_EQ(runPenumbra("compare " + q(e) + " " + q(a) + " --max-fraction 2").code, 2);
}

TEST(CompareCli, ExrChannelsCompare) {
  fs::path e = tempDir() / "c_e.exr", a = tempDir() / "c_a.exr";
  Image img(8, 8, {"Y", "A", "rays"}, 0.25f);
  writeExr(e.string(), img);
  img.at(0, 0, 2) = 40.0f;
  writeExr(a.string(), img);
  EXPECT_EQ(runPenumbra("compare " + q(e) + " " + q(a)).code, 0);  // Y by default
  CliRun r = runPenumbra("compare " + q(e) + " " + q(a) + " --channel rays --max-diff 39");
  EXPECT_EQ(r.code, 3) << r.out << r.err;
  EXPECT_NE(r.out.find("max 39.75"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("channels rays"), std::string::npos) << r.out;
}

TEST(CompareCli, DiffImageAndReportAreWritten) {
  fs::path e = tempDir() / "r_e.png", a = tempDir() / "r_a.png", diff = tempDir() / "r_diff.png",
           report = tempDir() / "r_report.html";
  writePair(e, a);
  fs::remove(diff);
  fs::remove(report);
  CliRun r = runPenumbra("compare " + q(e) + " " + q(a) + " --diff " + q(diff) + " --report " + q(report));
  EXPECT_EQ(r.code, 3) << r.out << r.err;
  Image heat = readPng(diff.string());
  EXPECT_EQ(heat.width(), 20);
  EXPECT_EQ(heat.height(), 10);
  EXPECT_NE(heat.at(13, 4, 0), heat.at(0, 0, 0));  // the changed pixel stands out
  const std::string html = slurp(report);
  EXPECT_EQ(countOf(html, "src=\"data:image/png;base64,"), 3) << html.substr(0, 400);
  EXPECT_NE(html.find("FAIL"), std::string::npos);
  // An output in a missing folder is refused before any work, and nothing is written.
  fs::path bad = tempDir() / "no_such_dir" / "d.png";
  CliRun b = runPenumbra("compare " + q(e) + " " + q(a) + " --diff " + q(bad));
  EXPECT_EQ(b.code, 2);
  EXPECT_EQ(lineCount(b.err), 1) << b.err;
  EXPECT_FALSE(fs::exists(bad));
  EXPECT_EQ(runPenumbra("compare " + q(e) + " " + q(a) + " --report " + q(tempDir() / "r.txt")).code, 2);
}

TEST(CompareCli, RenderExpectPassesUpdatesAndFails) {
  const std::string scene = scenePath("boxes.json");
  const std::string base = "render " + scene + " --width 48 --height 36 --method hard --lam-size 128 ";
  fs::path golden = tempDir() / "golden_hard.png", out = tempDir() / "out_hard.png";
  fs::remove(golden);
  // No golden yet: refused before rendering.
  CliRun none = runPenumbra(base + "--out " + q(out) + " --expect " + q(golden));
  EXPECT_EQ(none.code, 2) << none.err;
  EXPECT_NE(none.err.find("golden_hard.png"), std::string::npos) << none.err;
  EXPECT_EQ(runPenumbra(base + "--out " + q(out) + " --update-expected").code, 2);  // without --expect
  EXPECT_EQ(runPenumbra(base + "--out " + q(tempDir() / "o.exr") + " --expect " + q(golden) +
                        " --update-expected").code, 2);  // .exr against .png
  // --update-expected writes it; the same render then passes.
  CliRun upd = runPenumbra(base + "--out " + q(out) + " --expect " + q(golden) + " --update-expected");
  ASSERT_EQ(upd.code, 0) << upd.err;
  ASSERT_TRUE(fs::exists(golden));
  CliRun pass = runPenumbra(base + "--out " + q(out) + " --expect " + q(golden) + " --max-diff 0");
  EXPECT_EQ(pass.code, 0) << pass.out << pass.err;
  EXPECT_NE(pass.out.find("PASS: 0 of 1728 pixels"), std::string::npos) << pass.out;
  // Another method's shadow differs: exit 3, the image is still written, and the diff too.
  fs::path diff = tempDir() / "hard_vs_none.png";
  fs::remove(diff);
  CliRun fail = runPenumbra("render " + scene + " --width 48 --height 36 --method none --out " + q(out) +
                            " --expect " + q(golden) + " --max-diff 0.02 --diff " + q(diff));
  EXPECT_EQ(fail.code, 3) << fail.out << fail.err;
  EXPECT_NE(fail.out.find("FAIL: "), std::string::npos) << fail.out;
  EXPECT_TRUE(fs::exists(diff));
}

TEST(CompareCli, ThreadCountFromTheEnvironmentIsChecked) {
  fs::path e = tempDir() / "t_e.png", a = tempDir() / "t_a.png";
  writePair(e, a);
  EXPECT_EQ(runPenumbra("compare " + q(e) + " " + q(e), "PENUMBRA_THREADS=1").code, 0);
  CliRun bad = runPenumbra("compare " + q(e) + " " + q(e), "PENUMBRA_THREADS=0");
  EXPECT_EQ(bad.code, 2);
  EXPECT_NE(bad.err.find("PENUMBRA_THREADS"), std::string::npos) << bad.err;
  EXPECT_EQ(runPenumbra("compare " + q(e) + " " + q(e), "PENUMBRA_THREADS=two").code, 2);
}

TEST(CompareCli, InitTestWritesAGoldenAndAnAddTestThatPassesAndCanFail) {
  fs::path dir = tempDir() / "init_test", project = tempDir() / "init_project";
  fs::remove_all(dir);
  fs::remove_all(project);
  CliRun r = runPenumbra("init-test " + scenePath("boxes.json") + " " + q(dir) + " --method hard --width 40 --height 30");
  ASSERT_EQ(r.code, 0) << r.out << r.err;
  const fs::path golden = dir / "boxes_hard.png", snippet = dir / "boxes_hard.cmake";
  EXPECT_NE(r.out.find(snippet.string()), std::string::npos) << r.out;
  Image g = readPng(golden.string());
  EXPECT_EQ(g.width(), 40);
  EXPECT_EQ(g.height(), 30);
  const std::string text = slurp(snippet);
  EXPECT_NE(text.find("add_test(NAME boxes_hard_screenshot"), std::string::npos) << text;
  EXPECT_NE(text.find("--expect \"" + golden.string() + "\""), std::string::npos) << text;
  // The snippet in a CMake project of its own: ctest passes, and fails once the golden differs.
  fs::create_directories(project);
  std::ofstream(project / "CMakeLists.txt") << "cmake_minimum_required(VERSION 3.25)\nproject(user NONE)\n"
                                               "enable_testing()\ninclude(\"" << snippet.string() << "\")\n";
  const std::string build = q(project / "build");
  ASSERT_EQ(std::system(("cmake -S " + q(project) + " -B " + build + " >/dev/null 2>&1").c_str()), 0);
  EXPECT_EQ(std::system(("ctest --test-dir " + build + " >/dev/null 2>&1").c_str()), 0);
  ASSERT_EQ(runPenumbra("render " + scenePath("boxes.json") + " --width 40 --height 30 --method none --out " + q(golden)).code, 0);
  EXPECT_NE(std::system(("ctest --test-dir " + build + " >/dev/null 2>&1").c_str()), 0);
  EXPECT_EQ(runPenumbra("init-test /nonexistent/scene.json " + q(dir)).code, 2);
  // A failed render leaves no folder that init-test made, and keeps one that was there.
  const fs::path fresh = tempDir() / "init_fresh";
  fs::remove_all(fresh);
  EXPECT_EQ(runPenumbra("init-test /nonexistent/scene.json " + q(fresh)).code, 2);
  EXPECT_FALSE(fs::exists(fresh));
  EXPECT_EQ(runPenumbra("init-test " + scenePath("boxes.json") + " " + q(fresh) + " --gpu-device 999").code, 2);
  EXPECT_FALSE(fs::exists(fresh));
  EXPECT_TRUE(fs::is_directory(dir));
}

TEST(CompareCli, RenderBackgroundMakesTheColourOpaqueOverIt) {
  const std::string base = "render " + scenePath("boxes.json") + " --width 40 --height 30 --method hard --lam-size 128 ";
  fs::path plain = tempDir() / "bg_plain.png", grey = tempDir() / "bg_grey.png";
  ASSERT_EQ(runPenumbra(base + "--out " + q(plain)).code, 0);
  ASSERT_EQ(runPenumbra(base + "--out " + q(grey) + " --background 0.1,0.1,0.12").code, 0);
  Image p = readPng(plain.string()), g = readPng(grey.string());
  ASSERT_EQ(g.channels(), (std::vector<std::string>{"R", "G", "B", "A"}));
  int background = 0;
  for (int y = 0; y < 30; ++y)
    for (int x = 0; x < 40; ++x) {
      EXPECT_EQ(g.at(x, y, 3), 1.0f);
      if (p.at(x, y, 3) > 0.0f) {  // covered: the same colour
        for (int c = 0; c < 3; ++c) EXPECT_EQ(g.at(x, y, c), p.at(x, y, c)) << x << "," << y;
      } else {  // background: sRGB of 0.1, 0.1, 0.12 (89, 89, 97 of 255)
        ++background;
        EXPECT_EQ(p.at(x, y, 0), 0.0f);
        EXPECT_EQ(g.at(x, y, 0), 89.0f / 255.0f);
        EXPECT_EQ(g.at(x, y, 2), 97.0f / 255.0f);
      }
    }
  EXPECT_GT(background, 100);  // the sky above the floor
  EXPECT_EQ(runPenumbra(base + "--out " + q(grey) + " --background 0.1,0.1").code, 2);
}
