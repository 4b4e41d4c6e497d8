// The previewer's progressive rebuild: restarts coalesced while something is dragged, LAM
// views voted from a per-frame time credit, and the 3-D view's adaptive resolution.
#pragma once

namespace penumbra::ui {

// When a precompute may restart, and how many LAM views a frame votes. A restart (new plan,
// LAM allocation, peel) costs one long frame, so while a slider or the light is dragged
// restarts are coalesced to one per kRestartMs. Views are voted from a time credit of the
// frame's budget: a frame votes as many views as the credit pays for at the measured cost per
// view, or none (an idle frame). Times are milliseconds; `nowMs` is any monotonic clock.
class RebuildScheduler {
 public:
  static constexpr double kRestartMs = 300.0;
  // The credit never exceeds this many frames' budget (or views' cost), so a long pause does
  // not buy a long frame afterwards.
  static constexpr double kMaxCreditFrames = 4.0;
  static constexpr int kMaxViewsPerFrame = 256;

  // Whether a pending change may restart a precompute now.
  bool mayRestart(double nowMs) const { return nowMs - lastRestartMs_ >= kRestartMs; }
  // A change restarted a precompute at `nowMs`: the next waits kRestartMs.
  void restarted(double nowMs) { lastRestartMs_ = nowMs; }

  // The LAM views this frame votes, given its budget: 1 on a restart frame (its LAM is never
  // shown empty; it earns no credit) and before a view's cost is measured, else as many as
  // the credit pays for (0: not paid for yet), at most kMaxViewsPerFrame.
  int viewsFor(double budgetMs, bool restart);
  // After voting: `views` voted in `wallMs` (wall time, what the frame waits for). Spends the
  // credit and updates the cost per view (smoothed: the mean of the old and the new). A
  // restart frame's cost is not a view's, and is ignored.
  void voted(int views, double wallMs, bool restart);
  // The precompute is complete: no credit is kept for the next one.
  void complete() { creditMs_ = 0.0; }

  double creditMs() const { return creditMs_; }
  double msPerView() const { return msPerView_; }  // 0: not measured yet

 private:
  double lastRestartMs_ = -kRestartMs;
  double creditMs_ = 0.0;
  double msPerView_ = 0.0;
};

// The 3-D view's resolution while moving or rebuilding, as a fraction of the window, adjusted
// towards a target frame rate: down by the square root of the overshoot (pixels scale with the
// square of the fraction, frame time roughly with pixels; at most halved per frame), up by 5%
// a frame when well under. The fraction used moves in 1/16 steps so that the render targets
// are not reallocated every frame.
class AdaptiveResolution {
 public:
  static constexpr float kMinScale = 0.25f;
  // One frame that took `frameMs` (the rebuild's own time excluded) against `targetFps`.
  void update(float frameMs, float targetFps);
  float scale() const { return scale_; }  // in [kMinScale, 1], a multiple of 1/16

 private:
  float raw_ = 1.0f, scale_ = 1.0f;
};

}  // namespace penumbra::ui
