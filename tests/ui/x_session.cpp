// XSession and Viewer: fork/exec of xvfb-run and penumbra, xdotool and import through system().
#include "x_session.h"

#include <gtest/gtest.h>
#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "core/image_io.h"
#include "core/text_file.h"

namespace penumbra::test {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

namespace {

std::string slurp(const fs::path& p) { return readTextFile(p.string()).value_or(""); }

void sleepMs(int ms) { std::this_thread::sleep_for(std::chrono::milliseconds(ms)); }

// Waits up to `seconds` for the child to exit; its exit code, or -1 if it did not exit.
int waitExit(pid_t pid, double seconds) {
  auto end = Clock::now() + std::chrono::duration<double>(seconds);
  while (Clock::now() < end) {
    int status = 0;
    pid_t r = ::waitpid(pid, &status, WNOHANG);
    if (r == pid) return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    if (r < 0) return -1;
    sleepMs(50);
  }
  return -1;
}

// Runs a shell command and returns its stdout.
std::string capture(const std::string& cmd) {
  std::string out;
  if (FILE* f = ::popen(cmd.c_str(), "r")) {
    char buf[256];
    while (std::fgets(buf, sizeof buf, f)) out += buf;
    ::pclose(f);
  }
  return out;
}

std::string shellQuoted(const std::string& s) { return "'" + s + "'"; }

int gCounter = 0;

}  // namespace

std::string missingWindowTools() {
  std::string missing;
  for (const char* tool : {"xvfb-run", "Xvfb", "xauth", "xdotool", "import"})
    if (std::system(("command -v " + std::string(tool) + " >/dev/null 2>&1").c_str()) != 0)
      missing += (missing.empty() ? "" : " ") + std::string(tool);
  return missing;
}

bool windowToolsAvailable() { return missingWindowTools().empty(); }

XSession::XSession() {
  dir_ = (fs::temp_directory_path() / ("penumbra_ui_test_" + std::to_string(::getpid()) + "_" +
                                       std::to_string(gCounter++)))
             .string();
  fs::remove_all(dir_);
  fs::create_directories(dir_);
  const std::string env = dir_ + "/x.env", stop = dir_ + "/x.stop";
  const std::string keeper = "printf '%s\\n%s\\n' \"$DISPLAY\" \"$XAUTHORITY\" > " + shellQuoted(env) +
                             "; while [ ! -e " + shellQuoted(stop) + " ]; do sleep 0.1; done";
  pid_ = ::fork();
  if (pid_ == 0) {
    int null = ::open("/dev/null", O_WRONLY);
    if (null >= 0) {
      ::dup2(null, 1);
      ::dup2(null, 2);
    }
    // -a searches for a free display from -n: starting from one that depends on the pid keeps
    // tests run in parallel (ctest -j) from racing for the same number.
    const std::string first = std::to_string(100 + ::getpid() % 800);
    ::execlp("xvfb-run", "xvfb-run", "-a", "-n", first.c_str(), "-s", "-screen 0 1280x800x24", "sh", "-c",
             keeper.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  if (pid_ < 0) return;
  auto end = Clock::now() + std::chrono::seconds(30);
  while (Clock::now() < end) {
    std::istringstream lines(slurp(env));
    std::string display, auth;
    if (std::getline(lines, display) && std::getline(lines, auth) && !display.empty()) {
      ::setenv("DISPLAY", display.c_str(), 1);
      ::setenv("XAUTHORITY", auth.c_str(), 1);
      ok_ = true;
      return;
    }
    sleepMs(100);
  }
}

XSession::~XSession() {
  if (pid_ <= 0) return;
  std::ofstream(dir_ + "/x.stop") << "stop\n";
  if (waitExit(pid_, 10.0) < 0) {
    ::kill(pid_, SIGTERM);
    waitExit(pid_, 5.0);
  }
  ::unsetenv("DISPLAY");
  if (!::testing::Test::HasFailure()) fs::remove_all(dir_);  // kept for a look when a test failed
}

Viewer::Viewer(const XSession& x, const std::string& scene, const std::string& args, const std::string& configDir)
    : x_(x) {
  const int n = gCounter++;
  stats_ = x.dir() + "/stats-" + std::to_string(n) + ".json";
  const std::string config = configDir.empty() ? x.dir() + "/config" : configDir;
  const std::string log = x.dir() + "/viewer-" + std::to_string(n) + ".log";
  const std::string cmd = "exec " + shellQuoted(PENUMBRA_BINARY_DIR "/penumbra") + " view " + shellQuoted(scene) + " " + args +
                          " --stats-file " + shellQuoted(stats_);
  pid_ = ::fork();
  if (pid_ == 0) {
    ::setenv("XDG_CONFIG_HOME", config.c_str(), 1);
    ::setenv("TMPDIR", x.dir().c_str(), 1);  // bench folders land in the test's folder
    if (::chdir(x.dir().c_str()) != 0) ::_exit(126);
    int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd >= 0) {
      ::dup2(fd, 1);
      ::dup2(fd, 2);
    }
    ::execl("/bin/sh", "sh", "-c", cmd.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  if (pid_ < 0) return;
  std::string id = capture("timeout 30 xdotool search --sync --name '^penumbra' 2>/dev/null | head -1");
  while (!id.empty() && (id.back() == '\n' || id.back() == ' ')) id.pop_back();
  window_ = id;
  if (window_.empty()) return;
  // No window manager: keyboard focus follows the pointer, so keep the pointer in the window.
  xdo("mousemove --window %W 780 580");
  xdo("windowfocus --sync %W");
  waitFor([](const nlohmann::json& j) { return j.contains("frames") && j["frames"].get<int>() >= 1; }, 30.0);
}

Viewer::~Viewer() {
  if (pid_ > 0) {
    ::kill(pid_, SIGKILL);
    waitExit(pid_, 5.0);
  }
}

nlohmann::json Viewer::stats() const {
  nlohmann::json j = nlohmann::json::parse(slurp(stats_), nullptr, false);
  return j.is_discarded() ? nlohmann::json() : j;
}

bool Viewer::waitFor(const std::function<bool(const nlohmann::json&)>& pred, double seconds) const {
  auto end = Clock::now() + std::chrono::duration<double>(seconds);
  do {
    nlohmann::json j = stats();
    if (!j.is_null() && pred(j)) return true;
    sleepMs(100);
  } while (Clock::now() < end);
  return false;
}

bool Viewer::waitFrames(int frames, double seconds) const {
  nlohmann::json j = stats();
  const int now = j.is_null() ? 0 : j.value("frames", 0);
  return waitFor([&](const nlohmann::json& s) { return s.value("frames", 0) >= now + frames; }, seconds);
}

bool Viewer::sync(double seconds) const {
  sleepMs(200);  // X events reach the window, and a frame polls them
  nlohmann::json j = stats();
  const int now = j.is_null() ? 0 : j.value("frames", 0);
  return waitFor([&](const nlohmann::json& s) { return s.value("frames", 0) > now; }, seconds);
}

int Viewer::xdo(const std::string& args) const {
  std::string a = args;
  for (size_t p; (p = a.find("%W")) != std::string::npos;) a.replace(p, 2, window_);
  return std::system(("xdotool " + a + " >/dev/null 2>&1").c_str());
}

Image Viewer::screenshot(const std::string& name) const {
  const std::string path = x_.dir() + "/" + name + ".png";
  std::system(("import -window " + window_ + " " + shellQuoted(path) + " >/dev/null 2>&1").c_str());
  if (!fs::exists(path)) return Image();
  return readPng(path);
}

int Viewer::quit(double seconds) {
  if (pid_ <= 0) return -1;
  xdo("mousemove --window %W 780 580");
  xdo("key Escape");
  int code = waitExit(pid_, seconds);
  if (code < 0) {
    ::kill(pid_, SIGKILL);
    waitExit(pid_, 5.0);
  }
  pid_ = -1;
  return code;
}

double meanOver(const Image& img, int x0, int y0, int x1, int y1, int c) {
  double sum = 0.0;
  int n = 0;
  for (int y = std::max(y0, 0); y < std::min(y1, img.height()); ++y)
    for (int x = std::max(x0, 0); x < std::min(x1, img.width()); ++x, ++n) sum += img.at(x, y, c);
  return n ? sum / n : 0.0;
}

double fractionNear(const Image& img, int x0, int y0, int x1, int y1, const int rgb[3], int tol) {
  int n = 0, hit = 0;
  for (int y = std::max(y0, 0); y < std::min(y1, img.height()); ++y)
    for (int x = std::max(x0, 0); x < std::min(x1, img.width()); ++x, ++n) {
      bool near = true;
      for (int c = 0; c < 3; ++c) near &= std::abs(img.at(x, y, c) * 255.0f - static_cast<float>(rgb[c])) <= tol;
      hit += near;
    }
  return n ? double(hit) / n : 0.0;
}

double meanDifference(const Image& a, const Image& b) {
  if (a.width() != b.width() || a.height() != b.height() || a.channelCount() != b.channelCount()) return 1.0;
  double sum = 0.0;
  for (size_t i = 0; i < a.data().size(); ++i) sum += std::abs(a.data()[i] - b.data()[i]);
  return a.data().empty() ? 0.0 : sum / a.data().size();
}

}  // namespace penumbra::test
