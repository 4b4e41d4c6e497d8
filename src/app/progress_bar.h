// A terminal progress bar with an estimate of the time left, and Ctrl-C as cancellation.
#pragma once
#include <string>

#include "core/timer.h"

namespace penumbra::app {

class ProgressBar {
 public:
  // Draws on stderr; installs a SIGINT handler for its lifetime (Ctrl-C cancels). A bar
  // created while another lives draws nothing and shares the outer one's handler.
  explicit ProgressBar(std::string label);
  ~ProgressBar();
  ProgressBar(const ProgressBar&) = delete;
  ProgressBar& operator=(const ProgressBar&) = delete;
  // Redraws at `fraction` in [0, 1]; returns false once Ctrl-C was pressed.
  bool update(float fraction);
  void finish();
  static bool interrupted();

 private:
  std::string label_;
  Stopwatch clock_;
  bool drawn_ = false;
  bool nested_ = false;  // another bar is already showing: report Ctrl-C only
};

}  // namespace penumbra::app
