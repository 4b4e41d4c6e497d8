// The progressive rebuild's schedule and the adaptive resolution (ui/rebuild_scheduler.h),
// against hand-worked sequences.
#include "ui/rebuild_scheduler.h"

#include <gtest/gtest.h>

namespace penumbra::ui {
namespace {

TEST(RebuildScheduler, RestartsAreCoalescedToOnePerInterval) {
  RebuildScheduler s;
  EXPECT_TRUE(s.mayRestart(0.0));  // nothing restarted yet
  s.restarted(1000.0);
  EXPECT_FALSE(s.mayRestart(1000.0));
  EXPECT_FALSE(s.mayRestart(1000.0 + RebuildScheduler::kRestartMs - 1.0));
  EXPECT_TRUE(s.mayRestart(1000.0 + RebuildScheduler::kRestartMs));
}

TEST(RebuildScheduler, ARestartVotesOneViewAndItsCostIsNotAViews) {
  RebuildScheduler s;
  EXPECT_EQ(s.viewsFor(5.0, true), 1);
  s.voted(1, 400.0, true);  // a long restart frame (allocation, peel)
  EXPECT_EQ(s.msPerView(), 0.0);
  EXPECT_EQ(s.creditMs(), 0.0);
}

TEST(RebuildScheduler, ViewsArePaidFromTheFramesBudgetAtTheMeasuredCost) {
  RebuildScheduler s;
  // Not measured yet: one view, which measures the cost (10 ms).
  EXPECT_EQ(s.viewsFor(4.0, false), 1);
  s.voted(1, 10.0, false);
  EXPECT_DOUBLE_EQ(s.msPerView(), 10.0);
  EXPECT_DOUBLE_EQ(s.creditMs(), 4.0 - 10.0);  // in debt by 6 ms
  // 4 ms a frame: -2, 2, 6 are not enough; 10 pays for one view.
  EXPECT_EQ(s.viewsFor(4.0, false), 0);
  EXPECT_EQ(s.viewsFor(4.0, false), 0);
  EXPECT_EQ(s.viewsFor(4.0, false), 0);
  EXPECT_DOUBLE_EQ(s.creditMs(), 6.0);
  EXPECT_EQ(s.viewsFor(4.0, false), 1);
  // It cost 6 ms this time: the cost is smoothed to the mean, 8.
  s.voted(1, 6.0, false);
  EXPECT_DOUBLE_EQ(s.msPerView(), 8.0);
  EXPECT_DOUBLE_EQ(s.creditMs(), 4.0);
  // A large budget: floor(credit / cost) views, the credit capped at 4 budgets.
  EXPECT_EQ(s.viewsFor(40.0, false), 5);  // credit 44 / 8
  s.voted(5, 40.0, false);
  EXPECT_DOUBLE_EQ(s.creditMs(), 4.0);
  s.complete();
  EXPECT_EQ(s.creditMs(), 0.0);
}

TEST(RebuildScheduler, TheCreditIsCappedAndTheViewsPerFrameBounded) {
  RebuildScheduler s;
  s.viewsFor(1.0, false);
  s.voted(1, 0.01, false);  // 0.01 ms a view
  for (int i = 0; i < 100; ++i) s.viewsFor(1.0, false);  // a long pause earns at most 4 budgets
  EXPECT_LE(s.creditMs(), RebuildScheduler::kMaxCreditFrames * 1.0 + 1e-12);
  EXPECT_EQ(s.viewsFor(1.0, false), RebuildScheduler::kMaxViewsPerFrame);
  // A frame in which no view got done (the LAM completed) keeps the measured cost.
  const double cost = s.msPerView();
  s.voted(0, 3.0, false);
  EXPECT_EQ(s.msPerView(), cost);
}

TEST(AdaptiveResolution, ConvergesTowardsTheTargetInSixteenthSteps) {
  AdaptiveResolution a;
  EXPECT_EQ(a.scale(), 1.0f);
  // 4x over the 30 fps target: the fraction halves at most per frame (sqrt(1/4) = 0.5).
  a.update(4.0f * 1000.0f / 30.0f, 30.0f);
  EXPECT_FLOAT_EQ(a.scale(), 0.5f);
  // Never below the minimum however slow.
  for (int i = 0; i < 10; ++i) a.update(1e6f, 30.0f);
  EXPECT_FLOAT_EQ(a.scale(), AdaptiveResolution::kMinScale);
  // Within 0.8..1.1 of the target: unchanged.
  a.update(1000.0f / 30.0f, 30.0f);
  EXPECT_FLOAT_EQ(a.scale(), AdaptiveResolution::kMinScale);
  // Fast frames: up by 5% a frame (0.25 * 1.05^k), in 1/16 steps, to at most 1.
  a.update(1.0f, 30.0f);
  EXPECT_FLOAT_EQ(a.scale(), 0.25f);  // 0.2625 rounds to 4/16
  for (int i = 0; i < 100; ++i) a.update(1.0f, 30.0f);
  EXPECT_FLOAT_EQ(a.scale(), 1.0f);
  for (int i = 0; i < 200; ++i) {
    a.update(static_cast<float>(i % 7) * 20.0f, 30.0f);
    const float steps = a.scale() * 16.0f;
    EXPECT_FLOAT_EQ(steps, static_cast<float>(static_cast<int>(steps + 0.5f)));
  }
}

}  // namespace
}  // namespace penumbra::ui
