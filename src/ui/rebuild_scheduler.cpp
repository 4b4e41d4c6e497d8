// The previewer's progressive rebuild schedule and adaptive resolution (rebuild_scheduler.h).
#include "ui/rebuild_scheduler.h"

#include <algorithm>
#include <cmath>

namespace penumbra::ui {

int RebuildScheduler::viewsFor(double budgetMs, bool restart) {
  if (restart) {
    creditMs_ = 0.0;
    return 1;
  }
  creditMs_ = std::min(creditMs_ + budgetMs, kMaxCreditFrames * std::max(budgetMs, msPerView_));
  if (msPerView_ <= 0.0) return 1;          // the first view measures the cost
  if (creditMs_ < msPerView_) return 0;      // not paid for yet: this frame votes nothing
  return std::clamp(static_cast<int>(creditMs_ / msPerView_), 1, kMaxViewsPerFrame);
}

void RebuildScheduler::voted(int views, double wallMs, bool restart) {
  if (restart) return;
  creditMs_ -= wallMs;
  if (views <= 0) return;
  const double perView = wallMs / views;
  msPerView_ = msPerView_ > 0.0 ? 0.5 * (msPerView_ + perView) : perView;
}

void AdaptiveResolution::update(float frameMs, float targetFps) {
  const float target = 1000.0f / targetFps;
  float s = raw_;
  if (frameMs > 1.1f * target) s *= std::max(0.5f, std::sqrt(target / frameMs));
  else if (frameMs < 0.8f * target) s *= 1.05f;
  raw_ = std::clamp(s, kMinScale, 1.0f);
  scale_ = std::max(std::round(raw_ * 16.0f) / 16.0f, kMinScale);
}

}  // namespace penumbra::ui
