// Hostile and careless input, per class, against the built binary: the exit code, exactly one
// clean line on stderr, no output written or clobbered, no temporary left, a time limit.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/un.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <thread>

#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfOutputFile.h>

#include <cmath>

#include "core/image_io.h"

namespace fs = std::filesystem;

namespace {

struct Outcome {
  int code = -1;  // exit status, or -1 when killed by a signal or the time limit
  std::string out, err;
  double seconds = 0.0;
  bool timedOut = false;
};

// A fresh folder per test, removed at the end.
class Hostile : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() / ("penumbra_hostile_" + std::to_string(::getpid()) + "_" + info->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }

  fs::path path(const std::string& name) const { return dir_ / name; }

  void write(const std::string& name, const std::string& text) const {
    std::ofstream(path(name), std::ios::binary) << text;
  }

  static std::string read(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
  }

  // Runs build/penumbra with `args` in the test folder, without a display. `during(pid, elapsed)`
  // is called every 10 ms while it runs (to send signals); past `limitS` it is killed.
  Outcome penumbra(const std::vector<std::string>& args, double limitS = 60.0,
               const std::function<void(pid_t, double)>& during = {}, const std::vector<std::string>& env = {}) {
    const std::string out = path("stdout").string(), err = path("stderr").string();
    auto start = std::chrono::steady_clock::now();
    pid_t pid = ::fork();
    if (pid == 0) {
      if (::chdir(dir_.c_str()) != 0) ::_exit(126);
      ::unsetenv("DISPLAY");
      for (const std::string& e : env) {
        size_t eq = e.find('=');
        ::setenv(e.substr(0, eq).c_str(), e.substr(eq + 1).c_str(), 1);
      }
      if (!std::freopen(out.c_str(), "w", stdout) || !std::freopen(err.c_str(), "w", stderr)) ::_exit(126);
      std::vector<char*> argv;
      static const std::string exe = PENUMBRA_BINARY_DIR "/penumbra";
      argv.push_back(const_cast<char*>(exe.c_str()));
      for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
      argv.push_back(nullptr);
      ::execv(exe.c_str(), argv.data());
      ::_exit(127);
    }
    Outcome r;
    int status = 0;
    for (;;) {
      pid_t w = ::waitpid(pid, &status, WNOHANG);
      r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      if (w == pid) break;
      if (r.seconds > limitS) {
        ::kill(pid, SIGKILL);
        ::waitpid(pid, &status, 0);
        r.timedOut = true;
        break;
      }
      if (during) during(pid, r.seconds);
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    r.code = !r.timedOut && WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    r.out = read(out);
    r.err = read(err);
    fs::remove(out);
    fs::remove(err);
    return r;
  }

  // Files the test did not make: outputs and temporaries (".NAME.tmpPID.ext") anywhere below.
  std::vector<std::string> filesBesides(const std::vector<std::string>& keep) const {
    std::vector<std::string> extra;
    for (const auto& e : fs::recursive_directory_iterator(dir_)) {
      std::string rel = e.path().lexically_relative(dir_).string();
      if (std::find(keep.begin(), keep.end(), rel) == keep.end()) extra.push_back(rel);
    }
    return extra;
  }

  // A one-triangle glTF: POSITION from NAME.bin (scaled by `scale`), then `more` JSON members.
  std::string triangleGltf(const std::string& name, float scale = 1.0f, const std::string& more = "",
                           const std::string& bufferUri = "", const std::string& nodes = R"([{"mesh": 0}])") {
    float p[9] = {0, 0, 0, scale, 0, 0, 0, 0, scale};
    write(name + ".bin", std::string(reinterpret_cast<const char*>(p), sizeof p));
    std::string uri = bufferUri.empty() ? name + ".bin" : bufferUri;
    write(name + ".gltf",
          R"({"asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0]}], "nodes": )" + nodes + R"(,
    "meshes": [{"primitives": [{"attributes": {"POSITION": 0}}]}],
    "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3"}],
    "bufferViews": [{"buffer": 0, "byteLength": 36}],
    "buffers": [{"uri": ")" + uri + R"(", "byteLength": 36}])" + more + "}");
    return name + ".gltf";
  }

  // A scene file: the boxes scene with `lights` and `extra` members replaced.
  std::string sceneFile(const std::string& name, const std::string& models, const std::string& lights,
                        const std::string& extra = "") {
    write(name, R"({"models": )" + models + R"(, "lights": )" + lights + extra + "}");
    return name;
  }

  fs::path dir_;
};

const std::string kBoxes = std::string(PENUMBRA_SOURCE_DIR) + "/scenes/boxes.json";
const std::string kPlane = R"([{"shape": "plane", "size": [4, 4]}])";
const std::string kRect =
    R"([{"type": "rect", "position": [0, 3, 0], "direction": [0, -1, 0], "up": [0, 0, -1], "size": [1, 1]}])";

// Exactly one line, ending in '\n', with no control byte before it.
::testing::AssertionResult oneCleanLine(const std::string& err) {
  if (err.empty() || err.back() != '\n') return ::testing::AssertionFailure() << "not one line: [" << err << "]";
  for (size_t i = 0; i + 1 < err.size(); ++i) {
    unsigned char c = static_cast<unsigned char>(err[i]);
    if (c < 0x20 || c == 0x7f)
      return ::testing::AssertionFailure() << "control byte " << int(c) << " at " << i << ": [" << err << "]";
  }
  return ::testing::AssertionSuccess();
}

// Bad input: exit 2, one clean line holding `says`, no file besides `keep`, within `limitS`.
#define EXPECT_REFUSED(run, says, keep)                                             \
  do {                                                                              \
    const Outcome& r_ = (run);                                                          \
    EXPECT_FALSE(r_.timedOut) << "hung";                                            \
    EXPECT_EQ(r_.code, 2) << r_.err;                                                \
    EXPECT_TRUE(oneCleanLine(r_.err));                                              \
    EXPECT_NE(r_.err.find(says), std::string::npos) << r_.err;                      \
    EXPECT_EQ(filesBesides(keep), std::vector<std::string>{}) << r_.err;            \
  } while (0)

}  // namespace

// --- NaN and malformed numbers in flags and --set ------------------------------------------

TEST_F(Hostile, NanAndInfinityAreRefusedForEveryFloatFlag) {
  for (const char* v : {"nan", "NaN", "-nan", "inf", "-inf", "1e999"}) {
    EXPECT_REFUSED(penumbra({"render", kBoxes, "--out", "x.png", "--bias", v}, 20), "--bias",
                   std::vector<std::string>{});
    EXPECT_REFUSED(penumbra({"plan", kBoxes, "--bias", v}, 20), "finite", std::vector<std::string>{});
    // Refused before any work: no image, however far the render would have got.
    EXPECT_REFUSED(penumbra({"render", kBoxes, "--out", "x.png", "--background", std::string(v) + ",0,0"}, 20),
                   "--background", std::vector<std::string>{});
    for (const char* flag : {"--max-diff", "--max-fraction", "--ppd"})
      EXPECT_REFUSED(penumbra({"render", kBoxes, "--out", "x.png", "--expect", "g.png", flag, v}, 20), flag,
                     std::vector<std::string>{});
  }
}

TEST_F(Hostile, NanIsRefusedForEverySetValue) {
  for (const char* key : {"bias", "exposure", "error-scale", "render-scale", "target-fps", "rebuild-budget-ms", "camera-speed"}) {
    Outcome r = penumbra({"view", kBoxes, "--no-settings", "--set", std::string(key) + "=nan"}, 20);
    EXPECT_REFUSED(r, key, std::vector<std::string>{});
  }
}

TEST_F(Hostile, NonNumbersSayWhatIsWrong) {
  Outcome r = penumbra({"render", kBoxes, "--out", "x.png", "--width", "abc"}, 20);
  EXPECT_REFUSED(r, "not an integer", std::vector<std::string>{});
  EXPECT_EQ(r.err.find("range"), std::string::npos) << r.err;
  EXPECT_REFUSED(penumbra({"render", kBoxes, "--out", "x.png", "--light-samples", "5000"}, 20), "outside 1..1024",
                 std::vector<std::string>{});
}

// Numbers are plain decimal everywhere (core/parse): strtod's hex and strtoll's '+' and leading
// zeros are refused, an empty --tile is not the whole image, and one light's setting given twice
// on one command line is refused rather than last-wins.
TEST_F(Hostile, NumbersTilesAndPerLightFlagsAreReadOneWayOnly) {
  const std::vector<std::string> none;
  EXPECT_REFUSED(penumbra({"render", kBoxes, "--out", "x.png", "--bias", "0x10"}, 20), "plain decimal", none);
  EXPECT_REFUSED(penumbra({"render", kBoxes, "--out", "x.png", "--width", "+64"}, 20), "plain decimal", none);
  EXPECT_REFUSED(penumbra({"view", kBoxes, "--no-settings", "--set", "exposure=0x1p0"}, 20), "plain decimal", none);
  for (const char* tile : {"", "+1/2", "01/02", "1/02", " 1/2"})
    EXPECT_REFUSED(penumbra({"render", kBoxes, "--method", "raytrace", "--out", "x.exr", "--tile", tile}, 20), "--tile",
                   none);
  EXPECT_REFUSED(penumbra({"render", kBoxes, "--out", "x.png", "--light-mode", "0=hard", "--light-mode", "0=soft"}, 20),
                 "light 0's mode is given twice", none);
  EXPECT_REFUSED(penumbra({"view", kBoxes, "--no-settings", "--light-mode", "0=hard", "--light-mode", "0=hard"}, 20),
                 "given twice", none);
}

// --- Only regular files are read -----------------------------------------------------------

TEST_F(Hostile, FifoSceneFilesAreRefusedNotWaitedOn) {
  std::vector<std::string> keep;
  for (const char* name : {"pipe.json", "pipe.gltf", "pipe.glb"}) {
    ASSERT_EQ(::mkfifo(path(name).c_str(), 0644), 0);
    keep.push_back(name);
    EXPECT_REFUSED(penumbra({"plan", name}, 10), "FIFO", keep);
    EXPECT_REFUSED(penumbra({"render", name, "--out", "x.png"}, 10), "FIFO", keep);
  }
}

TEST_F(Hostile, FoldersDevicesAndSocketsAreRefused) {
  fs::create_directories(path("folder.gltf"));
  EXPECT_REFUSED(penumbra({"plan", "folder.gltf"}, 10), "folder", std::vector<std::string>{"folder.gltf"});
  fs::create_symlink("/dev/zero", path("zero.glb"));
  EXPECT_REFUSED(penumbra({"plan", "zero.glb"}, 10), "device", (std::vector<std::string>{"folder.gltf", "zero.glb"}));
  int s = ::socket(AF_UNIX, SOCK_STREAM, 0);
  ASSERT_GE(s, 0);
  sockaddr_un addr{};
  addr.sun_family = AF_UNIX;
  std::string sock = path("sock.json").string();
  ASSERT_LT(sock.size(), sizeof addr.sun_path);
  std::strcpy(addr.sun_path, sock.c_str());
  ASSERT_EQ(::bind(s, reinterpret_cast<sockaddr*>(&addr), sizeof addr), 0);
  EXPECT_REFUSED(penumbra({"plan", "sock.json"}, 10), "socket",
                 (std::vector<std::string>{"folder.gltf", "zero.glb", "sock.json"}));
  ::close(s);
}

TEST_F(Hostile, SymlinkLoopsAreReportedAsLoops) {
  fs::create_symlink("b.json", path("a.json"));
  fs::create_symlink("a.json", path("b.json"));
  Outcome r = penumbra({"plan", "a.json"}, 10);
  EXPECT_REFUSED(r, "symbolic links", (std::vector<std::string>{"a.json", "b.json"}));
  EXPECT_EQ(r.err.find("no such file"), std::string::npos) << r.err;
}

TEST_F(Hostile, BufferAndImageUrisMustBeRegularFiles) {
  ASSERT_EQ(::mkfifo(path("pipe.bin").c_str(), 0644), 0);
  std::string a = triangleGltf("fifobuf", 1.0f, "", "pipe.bin");
  std::vector<std::string> keep = {"pipe.bin", "fifobuf.bin", "fifobuf.gltf"};
  EXPECT_REFUSED(penumbra({"plan", a}, 10), "FIFO", keep);
  std::string b = triangleGltf("dotbuf", 1.0f, "", ".");
  keep.insert(keep.end(), {"dotbuf.bin", "dotbuf.gltf"});
  EXPECT_REFUSED(penumbra({"plan", b}, 10), "folder", keep);
  EXPECT_REFUSED(penumbra({"render", b, "--out", "x.png"}, 10), "folder", keep);
  std::string c = triangleGltf("fifoimg", 1.0f, R"(, "images": [{"uri": "pipe.bin"}])");
  keep.insert(keep.end(), {"fifoimg.bin", "fifoimg.gltf"});
  EXPECT_REFUSED(penumbra({"plan", c}, 10), "FIFO", keep);
}

TEST_F(Hostile, AFifoSettingsFileDoesNotBlockTheViewer) {
  ASSERT_EQ(::mkfifo(path("settings.json").c_str(), 0644), 0);
  // The FIFO is skipped with a warning; the bad --set then ends the run with exit 2.
  Outcome r = penumbra({"view", kBoxes, "--settings", "settings.json", "--set", "bias=nan"}, 10);
  EXPECT_FALSE(r.timedOut);
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("FIFO"), std::string::npos) << r.err;
}

// --- JSON nesting depth --------------------------------------------------------------------

std::string nested(int depth) { return std::string(depth, '[') + std::string(depth, ']'); }

TEST_F(Hostile, DeeplyNestedGltfExtrasAreRefusedBeforeParsing) {
  for (int depth : {300, 30000}) {
    std::string g = triangleGltf("deep", 1.0f, R"(, "extras": )" + nested(depth));
    std::vector<std::string> keep = {"deep.bin", "deep.gltf"};
    EXPECT_REFUSED(penumbra({"plan", g}, 20), "nested deeper than 256", keep);
    EXPECT_REFUSED(penumbra({"render", g, "--out", "x.png"}, 20), "nested deeper than 256", keep);
  }
  // Nesting within the limit is fine: the same file at depth 200 plans.
  std::string ok = triangleGltf("shallow", 1.0f, R"(, "extras": )" + nested(200));
  Outcome r = penumbra({"plan", ok}, 20);
  EXPECT_EQ(r.code, 0) << r.err;
}

TEST_F(Hostile, DeeplyNestedGlbAndSceneFilesAreRefused) {
  std::string json = R"({"asset": {"version": "2.0"}, "extras": )" + nested(30000) + "}";
  while (json.size() % 4) json += ' ';
  auto u32 = [](uint32_t v) { return std::string(reinterpret_cast<const char*>(&v), 4); };
  write("deep.glb", "glTF" + u32(2) + u32(static_cast<uint32_t>(20 + json.size())) +
                        u32(static_cast<uint32_t>(json.size())) + u32(0x4E4F534Au) + json);
  EXPECT_REFUSED(penumbra({"plan", "deep.glb"}, 20), "nested deeper than 256", std::vector<std::string>{"deep.glb"});
  write("deep.json", R"({"models": )" + nested(30000) + "}");
  EXPECT_REFUSED(penumbra({"render", "deep.json", "--out", "x.png"}, 20), "nested deeper than 256",
                 (std::vector<std::string>{"deep.glb", "deep.json"}));
}

// --- Output paths --------------------------------------------------------------------------

TEST_F(Hostile, StatsNeverClobbersTheSceneOrTheImage) {
  fs::copy_file(kBoxes, path("scene.json"));
  const std::string scene = read(path("scene.json"));
  EXPECT_REFUSED(penumbra({"render", "scene.json", "--out", "x.png", "--stats", "scene.json"}, 20), "input",
                 std::vector<std::string>{"scene.json"});
  EXPECT_EQ(read(path("scene.json")), scene);
  // The same file under another name (a symlink) is the same file.
  fs::create_symlink("scene.json", path("alias.json"));
  std::vector<std::string> keep = {"scene.json", "alias.json"};
  EXPECT_REFUSED(penumbra({"render", "scene.json", "--out", "x.png", "--stats", "alias.json"}, 20), "input", keep);
  EXPECT_EQ(read(path("scene.json")), scene);
  EXPECT_REFUSED(penumbra({"render", "scene.json", "--out", "x.png", "--stats", "./x.png"}, 20), "same file", keep);
}

TEST_F(Hostile, BadStatsPathFailsBeforeTheImageIsWritten) {
  fs::create_directories(path("folder"));
  std::vector<std::string> keep = {"folder"};
  EXPECT_REFUSED(penumbra({"render", kBoxes, "--out", "x.png", "--stats", "missing/s.json"}, 20), "does not exist",
                 keep);
  EXPECT_REFUSED(penumbra({"render", kBoxes, "--out", "x.png", "--stats", "folder"}, 20), "is a folder", keep);
  EXPECT_REFUSED(penumbra({"render", kBoxes, "--out", "folder", "--stats", "s.json"}, 20), "--out", keep);
  fs::permissions(path("folder"), fs::perms::owner_read | fs::perms::owner_exec);
  if (::access(path("folder").c_str(), W_OK) != 0)  // root can write anyway: nothing to test then
    EXPECT_REFUSED(penumbra({"render", kBoxes, "--out", "folder/x.png"}, 20), "not writable", keep);
  fs::permissions(path("folder"), fs::perms::owner_all);
}

TEST_F(Hostile, ThePreviewBesideAnExrIsAnOutputToo) {
  fs::copy_file(kBoxes, path("x.preview.png"));  // not a PNG, but it must survive
  const std::string before = read(path("x.preview.png"));
  EXPECT_REFUSED(penumbra({"render", kBoxes, "--method", "raytrace", "--out", "x.exr", "--stats", "x.preview.png"}, 20),
                 "same file", std::vector<std::string>{"x.preview.png"});
  EXPECT_EQ(read(path("x.preview.png")), before);
}

TEST_F(Hostile, AnOutputThatIsAFileTheSceneReadsIsRefused) {
  penumbra::Image tex(2, 2, {"R", "G", "B"}, 0.5f);
  penumbra::writePng(path("tex.png").string(), tex, penumbra::PngEncoding::kSrgbColor);
  const std::string before = read(path("tex.png"));
  std::string g = triangleGltf("textured", 1.0f, R"(, "images": [{"uri": "tex.png"}])");
  EXPECT_REFUSED(penumbra({"render", g, "--width", "16", "--height", "16", "--out", "tex.png"}, 20), "input",
                 (std::vector<std::string>{"tex.png", "textured.bin", "textured.gltf"}));
  EXPECT_EQ(read(path("tex.png")), before);
  EXPECT_REFUSED(penumbra({"render", g, "--out", "x.png", "--stats", "textured.bin"}, 20), "input",
                 (std::vector<std::string>{"tex.png", "textured.bin", "textured.gltf"}));
}

// --- Values out of range -------------------------------------------------------------------

TEST_F(Hostile, HugeLightsAreExitTwoForEveryMethod) {
  std::string far = sceneFile("far.json", kPlane,
      R"([{"type": "rect", "position": [0, 1e20, 0], "direction": [0, -1, 0], "up": [0, 0, -1], "size": [1, 1]}])");
  std::string wide = sceneFile("wide.json", kPlane,
      R"([{"type": "rect", "position": [0, 3, 0], "direction": [0, -1, 0], "up": [0, 0, -1], "size": [1e19, 1]}])");
  std::string hot = sceneFile("hot.json", kPlane,
      R"([{"type": "point", "position": [0, 3, 0], "color": [1e20, 1, 1], "intensity": 1e20}])");
  std::vector<std::string> keep = {"far.json", "wide.json", "hot.json"};
  for (const std::string& s : {far, wide}) {
    EXPECT_REFUSED(penumbra({"plan", s}, 20), "limit", keep);
    for (const char* m : {"raytrace", "cbrt", "lam"})
      EXPECT_REFUSED(penumbra({"render", s, "--method", m, "--width", "32", "--height", "24", "--out", "x.exr"}, 20),
                     "1e+12", keep);
  }
  EXPECT_REFUSED(penumbra({"render", hot, "--width", "32", "--height", "24", "--out", "x.png"}, 20),
                 "color * intensity", keep);
}

TEST_F(Hostile, HugePositionsAreExitTwoWithAClearLine) {
  std::string g = triangleGltf("huge", 1e20f);
  std::vector<std::string> keep = {"huge.bin", "huge.gltf"};
  EXPECT_REFUSED(penumbra({"plan", g}, 20), "limit on coordinates", keep);
  EXPECT_REFUSED(penumbra({"render", g, "--out", "x.png"}, 20), "limit on coordinates", keep);
  std::string box = sceneFile("box.json", R"([{"shape": "box", "size": [1, 1, 1], "translation": [3e38, 3e38, 0]}])",
                              kRect);
  keep.push_back("box.json");
  EXPECT_REFUSED(penumbra({"render", box, "--out", "x.png"}, 20), "limit on coordinates", keep);
  std::string cam = sceneFile("cam.json", kPlane, kRect,
                              R"(, "camera": {"position": [1e20, 1e20, 1e20], "target": [-7e19, 0, 0]})");
  keep.push_back("cam.json");
  Outcome r = penumbra({"plan", cam}, 20);
  EXPECT_REFUSED(r, "camera.position", keep);
  EXPECT_EQ(r.err.find("equals target"), std::string::npos) << r.err;
}

TEST_F(Hostile, HugeNumbersInGltfFieldsAreExitTwo) {
  const std::string lights = R"(, "extensions": {"KHR_lights_punctual": {"lights": [{"type": "point", )";
  const std::string camera = R"(, "cameras": [{"type": "perspective", "perspective": {"yfov": 0.7, "znear": 0.1}}])";
  const std::string lit = R"([{"mesh": 0, "extensions": {"KHR_lights_punctual": {"light": 0}}}])";
  struct Case {
    std::string more, nodes, says;
  };
  const std::vector<Case> cases = {
      {"", R"([{"mesh": 0, "translation": [1e20, 0, 0]}])", "limit on coordinates"},
      {"", R"([{"mesh": 0, "scale": [1e300, 1, 1]}])", "not finite"},
      {"", R"([{"mesh": 0, "rotation": [1e300, 0, 0, 1]}])", "rotation"},
      {"", R"([{"mesh": 0, "matrix": [1e300, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]}])", "not finite"},
      {"", R"([{"mesh": 0, "translation": [1e308, 0, 0], "children": [1]}, {"mesh": 0, "translation": [1e308, 0, 0]}])",
       "not finite"},
      {lights + R"("intensity": 1e300}]}})", lit, "intensity"},
      {lights + R"("intensity": 1e10, "color": [1e30, 1, 1]}]}})", lit, "color * intensity"},
      {camera, R"([{"mesh": 0, "children": [1]}, {"camera": 0, "translation": [0, 0, 1e20]}])", "camera.position"},
  };
  for (size_t k = 0; k < cases.size(); ++k) {
    std::string g = triangleGltf("n" + std::to_string(k), 1.0f, cases[k].more, "", cases[k].nodes);
    EXPECT_EQ(penumbra({"plan", g}, 20).code, 2) << k;
    Outcome r = penumbra({"render", g, "--width", "16", "--height", "16", "--out", "x.png"}, 20);
    EXPECT_EQ(r.code, 2) << k << ": " << r.err;
    EXPECT_TRUE(oneCleanLine(r.err)) << k;
    EXPECT_NE(r.err.find(cases[k].says), std::string::npos) << k << ": " << r.err;
    EXPECT_FALSE(fs::exists(path("x.png"))) << k;
  }
}

TEST_F(Hostile, HugeImagesSayTheSizeLimit) {
  // A PNG header claiming 100000 x 100000 RGB pixels (the decoder would need 30 GB).
  auto be32 = [](uint32_t v) {
    return std::string{char(v >> 24), char(v >> 16), char(v >> 8), char(v)};
  };
  write("huge.png", std::string("\x89PNG\r\n\x1a\n", 8) + be32(13) + "IHDR" + be32(100000) + be32(100000) +
                        std::string("\x08\x02\x00\x00\x00", 5) + be32(0));
  std::string g = triangleGltf("img", 1.0f, R"(, "images": [{"uri": "huge.png"}])");
  EXPECT_REFUSED(penumbra({"plan", g}, 20), "images[0]: 100000 x 100000 pixels, past the 16384 x 16384 limit",
                 (std::vector<std::string>{"huge.png", "img.bin", "img.gltf"}));
}

TEST_F(Hostile, ImageFilesClaimingHugeSizesAreRefusedBeforeDecoding) {
  // 74 bytes with valid CRCs whose header claims 100000 x 100000 RGB pixels (30 GB decoded).
  const char* hex =
      "89504e470d0a1a0a0000000d49484452000186a0000186a0080200000027309c9f0000001149444154789c63601805a360140c77"
      "000003e80001b3a6d3460000000049454e44ae426082";
  std::string bytes;
  for (size_t i = 0; hex[i] && hex[i + 1]; i += 2) bytes += static_cast<char>(std::stoi(std::string(hex + i, 2), nullptr, 16));
  write("bomb.png", bytes);
  EXPECT_REFUSED(penumbra({"compare", "bomb.png", "bomb.png"}, 20), "bomb.png: PNG of 100000 x 100000 pixels",
                 std::vector<std::string>{"bomb.png"});
  // An EXR whose display window claims 64 x 10^8 pixels around a one-row data window.
  {
    Imf::Header h(Imath::Box2i({0, 0}, {63, 99'999'999}), Imath::Box2i({0, 0}, {63, 0}));
    h.channels().insert("Y", Imf::Channel(Imf::FLOAT));
    std::vector<float> row(64, 0.5f);
    Imf::FrameBuffer fb;
    fb.insert("Y", Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(row.data()), sizeof(float), 0));
    Imf::OutputFile f(path("tall.exr").c_str(), h);
    f.setFrameBuffer(fb);
    f.writePixels(1);
  }
  EXPECT_REFUSED(penumbra({"merge", "tall.exr", "--out", "m.exr"}, 20), "64 x 100000000 pixels",
                 (std::vector<std::string>{"bomb.png", "tall.exr"}));
}

// --- The comparison's files ------------------------------------------------------------------

TEST_F(Hostile, TheComparisonsFilesNeverClobberAnInputOrAnotherOutput) {
  const std::vector<std::string> small = {"render", kBoxes, "--width", "32", "--height", "24", "--method", "hard"};
  auto render = [&](std::vector<std::string> more) {
    std::vector<std::string> a = small;
    a.insert(a.end(), more.begin(), more.end());
    return penumbra(a, 30);
  };
  ASSERT_EQ(render({"--out", "g.png"}).code, 0);
  const std::string golden = read(path("g.png"));
  const std::vector<std::string> keep = {"g.png"};
  EXPECT_REFUSED(penumbra({"compare", "g.png", "g.png", "--diff", "g.png"}, 20), "--diff is an input file", keep);
  EXPECT_REFUSED(render({"--out", "o.png", "--expect", "g.png", "--diff", "g.png"}), "--diff is an input file", keep);
  EXPECT_REFUSED(render({"--out", "o.png", "--expect", "g.png", "--diff", "o.png"}), "--diff is the same file as --out",
                 keep);
  EXPECT_REFUSED(render({"--out", "o.png", "--expect", "g.png", "--stats", "g.png"}), "--stats is an input file", keep);
  EXPECT_REFUSED(render({"--out", "o.png", "--expect", "g.png", "--report", "r.html", "--stats", "r.html"}),
                 "same file", keep);
  EXPECT_REFUSED(render({"--out", "g.png", "--expect", "g.png", "--update-expected"}), "same file as --out", keep);
  EXPECT_EQ(read(path("g.png")), golden);
}

TEST_F(Hostile, ARenderItsGoldenCannotBeComparedWithWritesNothing) {
  const std::vector<std::string> small = {"render", kBoxes, "--height", "24", "--method", "hard"};
  auto render = [&](const std::string& width, std::vector<std::string> more) {
    std::vector<std::string> a = small;
    a.insert(a.end(), {"--width", width});
    a.insert(a.end(), more.begin(), more.end());
    return penumbra(a, 30);
  };
  ASSERT_EQ(render("32", {"--out", "g.png"}).code, 0);
  fs::copy_file(kBoxes, path("notpng.png"));  // JSON under a PNG's name
  write("o.png", "the previous image");
  write("s.json", "the previous stats");
  write("o.preview.png", "the previous preview");
  const std::vector<std::string> keep = {"g.png", "notpng.png", "o.png", "s.json", "o.preview.png"};
  auto unchanged = [&] {
    EXPECT_EQ(read(path("o.png")), "the previous image");
    EXPECT_EQ(read(path("s.json")), "the previous stats");
    EXPECT_EQ(read(path("o.preview.png")), "the previous preview");
  };
  // Another size, a golden that is no PNG, channels it lacks: found after rendering, and still
  // no file written (the comparison runs before the set of files is renamed into place).
  EXPECT_REFUSED(render("40", {"--out", "o.png", "--stats", "s.json", "--expect", "g.png", "--diff", "d.png"}),
                 "40x24 pixels, but g.png has 32x24", keep);
  unchanged();
  EXPECT_REFUSED(render("32", {"--out", "o.png", "--stats", "s.json", "--expect", "notpng.png"}), "notpng.png", keep);
  unchanged();
  EXPECT_REFUSED(render("32", {"--out", "o.png", "--expect", "g.png", "--channel", "Z"}), "no channel 'Z'", keep);
  unchanged();
  // The same for an EXR still and the preview beside it.
  ASSERT_EQ(penumbra({"render", kBoxes, "--width", "32", "--height", "24", "--method", "raytrace", "--light-cells", "2",
                      "--out", "g.exr"}, 30).code, 0);
  fs::remove(path("g.preview.png"));
  const std::vector<std::string> keep2 = {"g.png", "notpng.png", "o.png", "s.json", "o.preview.png", "g.exr"};
  EXPECT_REFUSED(penumbra({"render", kBoxes, "--width", "32", "--height", "24", "--method", "raytrace", "--light-cells",
                           "2", "--out", "o.exr", "--expect", "g.exr", "--channel", "Z"}, 30),
                 "no channel 'Z'", keep2);
  unchanged();
}

// --- Tiles of one still --------------------------------------------------------------------

TEST_F(Hostile, MergeRefusesTilesOfAnotherStill) {
  fs::copy_file(kBoxes, path("scene.json"));
  auto tile = [&](const std::string& scene, const std::string& spec, const std::string& out, const char* cells = "4") {
    return penumbra({"render", scene, "--width", "32", "--height", "48", "--method", "raytrace", "--light-cells", cells,
                     "--tile", spec, "--out", out}, 30).code;
  };
  ASSERT_EQ(tile("scene.json", "1/2", "a.exr"), 0);
  ASSERT_EQ(tile("scene.json", "2/2", "b.exr"), 0);
  ASSERT_EQ(tile("scene.json", "2/2", "cells.exr", "8"), 0);
  ASSERT_EQ(tile("scene.json", "2/3", "third.exr"), 0);
  ASSERT_EQ(penumbra({"merge", "a.exr", "b.exr", "--out", "m.exr"}, 20).code, 0);
  fs::remove(path("m.exr"));
  // The same path with other contents (the scene edited between tiles).
  write("scene.json", read(path("scene.json")) + " ");  // one byte more: other bytes, the same scene
  ASSERT_EQ(tile("scene.json", "2/2", "edited.exr"), 0);
  // A tile with a NaN, and an EXR that is no tile, both written with the real tile's windows.
  penumbra::ExrBand band;
  penumbra::Image img = penumbra::readExr(path("b.exr").string(), &band);
  img.at(3, 2, 0) = std::nanf("");
  penumbra::writeExrBand(path("nan.exr").string(), img, band.height, band.firstRow, band.tags);
  penumbra::writeExrBand(path("untagged.exr").string(), penumbra::readExr(path("b.exr").string()), band.height,
                         band.firstRow);
  ASSERT_EQ(::mkfifo(path("pipe.exr").c_str(), 0644), 0);
  const std::vector<std::string> keep = {"scene.json", "a.exr", "b.exr", "cells.exr", "third.exr", "edited.exr",
                                         "nan.exr", "untagged.exr", "pipe.exr"};
  EXPECT_REFUSED(penumbra({"merge", "a.exr", "cells.exr", "--out", "m.exr"}, 20), "other settings than a.exr (light-cells=8)",
                 keep);
  EXPECT_REFUSED(penumbra({"merge", "a.exr", "edited.exr", "--out", "m.exr"}, 20), "other scene files than a.exr", keep);
  EXPECT_REFUSED(penumbra({"merge", "a.exr", "third.exr", "--out", "m.exr"}, 20), "tile 2/3, but a.exr is one of 2 tiles",
                 keep);
  EXPECT_REFUSED(penumbra({"merge", "a.exr", "a.exr", "--out", "m.exr"}, 20), "tile 1/2 is also a.exr", keep);
  EXPECT_REFUSED(penumbra({"merge", "a.exr", "nan.exr", "--out", "m.exr"}, 20), "nan.exr: holds a non-finite value", keep);
  EXPECT_REFUSED(penumbra({"merge", "a.exr", "untagged.exr", "--out", "m.exr"}, 20), "not a tile written by render --tile",
                 keep);
  EXPECT_REFUSED(penumbra({"merge", "a.exr", "pipe.exr", "--out", "m.exr"}, 20), "pipe.exr: is a FIFO", keep);
  EXPECT_REFUSED(penumbra({"compare", "a.exr", "pipe.exr"}, 20), "pipe.exr: is a FIFO", keep);
}

// 10^5 and 10^6 instances of one triangle: the shadow region was quadratic in them (minutes
// at 10^5); now seconds (10^6: about 14 s and 1 GB on the 2-core VM, the cap on instances).
TEST_F(Hostile, ManyInstancesPlanInSeconds) {
#if defined(__SANITIZE_ADDRESS__)
  // The unoptimized sanitizer build takes minutes over 10^6; 10^5 runs the same code path.
  const std::vector<int> counts = {100'000};
#else
  const std::vector<int> counts = {100'000, 1'000'000};
#endif
  for (int count : counts) {
    std::string nodes = "[", roots = "[";
    for (int i = 0; i < count; ++i) {
      nodes += (i ? ", " : "") + std::string(R"({"mesh": 0, "translation": [)") + std::to_string(i % 317) + ", 0, " +
               std::to_string(i / 317) + "]}";
      roots += (i ? ", " : "") + std::to_string(i);
    }
    std::string g = triangleGltf("many", 0.9f, "", "", nodes + "]");
    std::string text = read(path(g));
    text.replace(text.find(R"("nodes": [0])"), 12, R"("nodes": )" + roots + "]");
    write(g, text);
    Outcome r = penumbra({"plan", g}, 120);
    EXPECT_FALSE(r.timedOut) << r.seconds << " s";
    EXPECT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.out.find(std::to_string(count) + " meshes"), std::string::npos) << r.out.substr(0, 200);
    std::printf("[hostile] %d instances planned in %.1f s\n", count, r.seconds);
    std::fflush(stdout);
  }
}

// 2 * 10^6 unused nodes (10^7 took 9.4 GB and 51 s through tinygltf): refused by the size
// scan before any parser builds the file; 10^6 + 1 accessors too.
TEST_F(Hostile, GltfSizeCapsAreCheckedBeforeParsing) {
  std::string nodes = "[{\"mesh\": 0}";
  nodes.reserve(2'000'000 * 4);
  for (int i = 1; i < 2'000'000; ++i) nodes += ", {}";
  std::string g = triangleGltf("nodes", 1.0f, "", "", nodes + "]");
  // 2 * 10^6 entries: refused.
  Outcome r = penumbra({"plan", g}, 20);
  EXPECT_REFUSED(r, "nodes: more than 1000000 entries", (std::vector<std::string>{"nodes.bin", "nodes.gltf"}));
  std::printf("[hostile] 2e6 nodes refused in %.2f s\n", r.seconds);
  std::fflush(stdout);  // before the next run forks
  // Under the cap the same file plans (the scan counts entries, it does not refuse big files).
  std::string few = "[{\"mesh\": 0}";
  for (int i = 1; i < 1000; ++i) few += ", {}";
  EXPECT_EQ(penumbra({"plan", triangleGltf("few", 1.0f, "", "", few + "]")}, 20).code, 0);

  // accessors and meshes are counted the same way.
  std::string acc = "[";
  for (int i = 0; i < 1'000'001; ++i) acc += (i ? ", " : "") + std::string("{}");
  std::string t = triangleGltf("acc");
  std::string text = read(path(t));
  text.replace(text.find(R"("accessors": [)"), 14, R"("accessors": )" + acc + ", ");
  write(t, text);
  EXPECT_REFUSED(penumbra({"render", t, "--out", "x.png"}, 20), "accessors: more than 1000000 entries",
                 (std::vector<std::string>{"acc.bin", "acc.gltf", "few.bin", "few.gltf", "nodes.bin", "nodes.gltf"}));
}

// --- Error text ----------------------------------------------------------------------------

TEST_F(Hostile, ControlCharactersAndInvalidUtf8AreEscaped) {
  Outcome r = penumbra({"plan", "bad\x1b[31m\nname\xff.json"}, 10);
  EXPECT_REFUSED(r, "\\x1b[31m\\nname\\xff.json", std::vector<std::string>{});
  sceneFile("keys.json", kPlane, kRect, ", \"\\u001b[2J\\u0007\": 1");
  EXPECT_REFUSED(penumbra({"plan", "keys.json"}, 10), "\\x1b[2J\\x07", std::vector<std::string>{"keys.json"});
}

TEST_F(Hostile, NulBytesAreShownNotCutShort) {
  // A NUL inside a JSON string is quoted as \0, with the rest of the line after it.
  sceneFile("nul.json", kPlane,
            R"([{"type": "rect\u0000x", "position": [0, 3, 0], "direction": [0, -1, 0], "up": [0, 0, -1], "size": [1, 1]}])");
  EXPECT_REFUSED(penumbra({"plan", "nul.json"}, 10), "unknown light type \"rect\\0x\" (expected",
                 std::vector<std::string>{"nul.json"});
  // A raw NUL byte after the JSON text: refused, where the parser would stop at it.
  write("tail.json", read(kBoxes) + std::string("\0{garbage", 10));
  EXPECT_REFUSED(penumbra({"plan", "tail.json"}, 10), "tail.json: a NUL byte at line",
                 (std::vector<std::string>{"nul.json", "tail.json"}));
}

TEST_F(Hostile, KeysGivenTwiceAreRefusedNamingWhere) {
  // nlohmann keeps the last of two equal keys: the first "lights" (or size) would vanish unsaid.
  sceneFile("twice.json", kPlane, "[]", ", \"lights\": " + kRect);
  EXPECT_REFUSED(penumbra({"plan", "twice.json"}, 10), "twice.json: lights: given twice in one object",
                 std::vector<std::string>{"twice.json"});
  sceneFile("size.json", R"([{"shape": "plane", "size": [4, 4], "size": [5, 5]}])", kRect);
  EXPECT_REFUSED(penumbra({"plan", "size.json"}, 10), "models[0].size: given twice",
                 (std::vector<std::string>{"twice.json", "size.json"}));
  std::string g = triangleGltf("dup", 1.0f, R"(, "asset": {"version": "2.0"})");
  EXPECT_REFUSED(penumbra({"plan", g}, 10), "dup.gltf: asset: given twice",
                 (std::vector<std::string>{"twice.json", "size.json", "dup.gltf", "dup.bin"}));
}

TEST_F(Hostile, AGltfNodeMatrixMustBeAffineAsInASceneFile) {
  std::string g = triangleGltf("proj", 1.0f, "", "", R"([{"mesh": 0, "matrix": [1,0,0,0, 0,1,0,0, 0,0,1,0, 0,0,0,0]}])");
  EXPECT_REFUSED(penumbra({"plan", g}, 10), "nodes[0].matrix: must be affine",
                 (std::vector<std::string>{"proj.gltf", "proj.bin"}));
}

TEST_F(Hostile, LongValuesAreCut) {
  std::string uri = "data:application/octet-stream;base64," + std::string(3'000'000, '!');
  std::string g = triangleGltf("longuri", 1.0f, "", uri);
  Outcome r = penumbra({"plan", g}, 20);
  EXPECT_REFUSED(r, "longuri.gltf", (std::vector<std::string>{"longuri.bin", "longuri.gltf"}));
  EXPECT_LT(r.err.size(), 1000u);
  EXPECT_NE(r.err.find("..."), std::string::npos) << r.err.substr(0, 2000);
}

TEST_F(Hostile, ViewWithoutADisplayPrintsOneLineForABadScene) {
  EXPECT_REFUSED(penumbra({"view", "missing.json", "--no-settings"}, 10), "missing.json", std::vector<std::string>{});
  EXPECT_REFUSED(penumbra({"view", kBoxes, "--no-settings"}, 10, {}, {"TMPDIR=" + path("gone").string()}), "gone",
                 std::vector<std::string>{});
}

// --- Signals -------------------------------------------------------------------------------

// A CPU trace long enough to be interrupted: signalled once its progress bar is drawn.
TEST_F(Hostile, SignalsDuringATraceExitWithTheirCodeAndWriteNothing) {
  for (const auto& sc : {std::pair{SIGINT, 130}, std::pair{SIGTERM, 143}, std::pair{SIGHUP, 129}}) {
    const int sig = sc.first, code = sc.second;
    bool sent = false;
    Outcome r = penumbra({"render", kBoxes, "--method", "raytrace", "--light-cells", "64", "--width", "1024", "--height",
                      "768", "--out", "x.exr", "--stats", "s.json"},
                     120, [&](pid_t pid, double) {
                       if (!sent && read(path("stderr")).find("raytrace [") != std::string::npos) {
                         ::kill(pid, sig);
                         sent = true;
                       }
                     });
    ASSERT_TRUE(sent) << "the trace ended before its progress was drawn: " << r.err;
    EXPECT_FALSE(r.timedOut);
    EXPECT_EQ(r.code, code) << r.err;
    EXPECT_NE(r.err.find("interrupted"), std::string::npos) << r.err;
    EXPECT_EQ(filesBesides({}), std::vector<std::string>{});
  }
}

// Outside a trace (loading, GPU work, writing) a signal ends the run at once, leaving nothing.
TEST_F(Hostile, SignalsOutsideATraceExitAtOnceAndLeaveNoTemporary) {
  Outcome r = penumbra({"render", kBoxes, "--method", "accum", "--light-samples", "1024", "--lam-size", "2048", "--width",
                    "2048", "--height", "2048", "--out", "x.exr"},
                   120, [&](pid_t pid, double t) {
                     if (t > 1.5) ::kill(pid, SIGTERM);
                   });
  EXPECT_FALSE(r.timedOut);
  EXPECT_EQ(r.code, 143) << r.err;
  EXPECT_TRUE(oneCleanLine(r.err));
  EXPECT_EQ(filesBesides({}), std::vector<std::string>{});
}

TEST_F(Hostile, InterruptedBenchExits130AndClaimsNothing) {
  bool sent = false;
  Outcome r = penumbra({"bench", "--quick", kBoxes, "--out", "out"}, 120, [&](pid_t pid, double) {
    if (!sent && read(path("stderr")).find("bench [") != std::string::npos) {
      ::kill(pid, SIGINT);
      sent = true;
    }
  });
  ASSERT_TRUE(sent) << r.err;
  EXPECT_EQ(r.code, 130) << r.err;
  EXPECT_NE(r.err.find("nothing written"), std::string::npos) << r.err;
  EXPECT_EQ(filesBesides({}), std::vector<std::string>{});  // no results, no stray diff/*.png
}
