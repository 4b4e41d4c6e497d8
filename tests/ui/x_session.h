// Window-test helpers: a private Xvfb server (xvfb-run -a) for one test, the previewer started
// in it with its stats file, and xdotool / ImageMagick driving and photographing it. Nothing
// here reads the host's DISPLAY: the test process points DISPLAY and XAUTHORITY at its server.
#pragma once
#include <sys/types.h>

#include <functional>
#include <string>

#include <nlohmann/json.hpp>

#include "core/image.h"

namespace penumbra::test {

// True when xvfb-run, xdotool and import are installed.
bool windowToolsAvailable();
// The window tests' tools that are not installed (xvfb-run, Xvfb, xauth, xdotool, import),
// space-separated; empty when all are. A window test skips with GTEST_SKIP() naming them.
std::string missingWindowTools();

class XSession {
 public:
  // Starts the server (screen 1280x800x24) and waits until it accepts clients.
  XSession();
  ~XSession();  // stops the server; removes dir() unless the test failed
  XSession(const XSession&) = delete;
  XSession& operator=(const XSession&) = delete;
  bool ok() const { return ok_; }
  const std::string& dir() const { return dir_; }  // a fresh folder for the test's files

 private:
  pid_t pid_ = -1;  // xvfb-run
  std::string dir_;
  bool ok_ = false;
};

class Viewer {
 public:
  // Starts build/penumbra view `scene` `args` in the session, with --stats-file and a private
  // XDG_CONFIG_HOME (`configDir`, default <dir>/config), and waits for its window.
  Viewer(const XSession& x, const std::string& scene, const std::string& args, const std::string& configDir = "");
  ~Viewer();  // kills the process if it still runs
  Viewer(const Viewer&) = delete;
  Viewer& operator=(const Viewer&) = delete;
  bool hasWindow() const { return !window_.empty(); }

  // The latest stats file (null until the first write).
  nlohmann::json stats() const;
  // Polls stats() until pred holds or `seconds` pass; returns whether it held.
  bool waitFor(const std::function<bool(const nlohmann::json&)>& pred, double seconds) const;
  // Waits until the stats file was rewritten after everything sent so far was handled (a
  // write after 0.2 s more), so stats() reflects it.
  bool sync(double seconds = 15.0) const;
  // Waits until `frames` more frames were drawn than now.
  bool waitFrames(int frames, double seconds) const;
  // xdotool with the window's id substituted for %W, e.g. "mousemove --window %W 10 20".
  int xdo(const std::string& args) const;
  // The window's pixels (R, G, B in [0, 1], display-referred), via ImageMagick's import.
  Image screenshot(const std::string& name) const;
  // Presses Esc and waits for the exit; returns the exit code (-1: had to be killed).
  int quit(double seconds = 15.0);

 private:
  const XSession& x_;
  std::string stats_;
  pid_t pid_ = -1;
  std::string window_;
};

// Mean of channel c over the rectangle [x0, x1) x [y0, y1).
double meanOver(const Image& img, int x0, int y0, int x1, int y1, int c = 0);
// Fraction of the rectangle's pixels whose R, G, B are all within tol (0..255 units) of rgb.
double fractionNear(const Image& img, int x0, int y0, int x1, int y1, const int rgb[3], int tol);
// Mean absolute difference of two same-sized images over every channel.
double meanDifference(const Image& a, const Image& b);

}  // namespace penumbra::test
