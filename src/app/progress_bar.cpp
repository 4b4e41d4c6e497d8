// ProgressBar.
#include "app/progress_bar.h"

#include <cstdio>

#include "core/interrupt.h"

namespace penumbra::app {

namespace {
int gDepth = 0;  // bars alive; only the outermost draws
}  // namespace

ProgressBar::ProgressBar(std::string label) : label_(std::move(label)) { nested_ = gDepth++ > 0; }

ProgressBar::~ProgressBar() {
  finish();
  --gDepth;
}

bool ProgressBar::interrupted() { return interruptSignal() != 0; }

bool ProgressBar::update(float fraction) {
  if (interrupted()) return false;
  if (nested_) return true;  // the outer bar shows the overall progress
  const int width = 30;
  int filled = static_cast<int>(fraction * width + 0.5f);
  double elapsed = clock_.elapsedMs() / 1000.0;
  double left = fraction > 0.01f ? elapsed * (1.0 - fraction) / fraction : 0.0;
  std::string bar(static_cast<size_t>(filled), '#');
  bar.resize(width, '.');
  std::fprintf(stderr, "\r%s [%s] %3.0f%%  %.1fs elapsed, ~%.1fs left ", label_.c_str(), bar.c_str(),
               100.0 * fraction, elapsed, left);
  std::fflush(stderr);
  drawn_ = true;
  return true;
}

void ProgressBar::finish() {
  if (drawn_) std::fprintf(stderr, "\n");
  drawn_ = false;
}

}  // namespace penumbra::app
