// A terminal progress bar with an estimate of the time left, and Ctrl-C as cancellation.
#pragma once
#include <string>

#include "core/interrupt.h"
#include "core/timer.h"

namespace penumbra::app {

class ProgressBar {
 public:
  // Draws on stderr; while it lives, SIGINT/SIGTERM/SIGHUP cancel (core/interrupt.h) instead
  // of ending the run at once. A bar created while another lives draws nothing.
  explicit ProgressBar(std::string label);
  ~ProgressBar();
  ProgressBar(const ProgressBar&) = delete;
  ProgressBar& operator=(const ProgressBar&) = delete;
  // Redraws at `fraction` in [0, 1]; returns false once a signal asked the run to stop.
  bool update(float fraction);
  void finish();
  static bool interrupted();

 private:
  std::string label_;
  Stopwatch clock_;
  bool drawn_ = false;
  bool nested_ = false;  // another bar is already showing: report Ctrl-C only
  CancellableScope cancellable_;
};

}  // namespace penumbra::app
