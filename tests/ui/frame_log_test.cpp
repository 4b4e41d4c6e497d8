// The previewer's frame log (ui/frame_log.h): summaries by kind against hand-computed medians
// and means, and the bounded history and recent records.
#include "ui/frame_log.h"

#include <gtest/gtest.h>

namespace penumbra::ui {
namespace {

TEST(FrameLog, SummarisesEachKindOfFrame) {
  FrameLog log;
  // rebuild: 30, 10, 20, 40 (median 25, the mean of the middle two; mean 25)
  // moving: 8 (median 8, 125 fps); idle: none.
  for (float ms : {30.0f, 10.0f, 20.0f, 40.0f}) log.add({ms, 5.0f, 1.0f, 0.5f, FrameKind::kRebuild, 320});
  log.add({8.0f, 0.0f, 6.0f, 1.0f, FrameKind::kMoving, 640});
  const nlohmann::json j = log.summaryJson();
  EXPECT_EQ(j["rebuild"]["count"], 4);
  EXPECT_DOUBLE_EQ(j["rebuild"]["median"].get<double>(), 25.0);
  EXPECT_DOUBLE_EQ(j["rebuild"]["mean"].get<double>(), 25.0);
  EXPECT_DOUBLE_EQ(j["rebuild"]["fps_median"].get<double>(), 40.0);
  EXPECT_DOUBLE_EQ(j["moving"]["median"].get<double>(), 8.0);
  EXPECT_DOUBLE_EQ(j["moving"]["fps_median"].get<double>(), 125.0);
  EXPECT_EQ(j["idle"]["count"], 0);
  EXPECT_FALSE(j["idle"].contains("median"));
  EXPECT_EQ(j["all"]["count"], 5);
  EXPECT_DOUBLE_EQ(j["all"]["median"].get<double>(), 20.0);
  EXPECT_DOUBLE_EQ(j["all"]["mean"].get<double>(), 108.0 / 5.0);
  EXPECT_EQ(log.frames(), 5);
}

TEST(FrameLog, KeepsTheLastFramesInOrder) {
  FrameLog log;
  const int n = static_cast<int>(FrameLog::kRecentFrames) + 7;
  for (int i = 0; i < n; ++i)
    log.add({static_cast<float>(i), 0.0f, 0.0f, 0.0f, i % 2 ? FrameKind::kIdle : FrameKind::kMoving, i % 2 ? 0 : 100});
  const std::vector<float> h = log.history();
  ASSERT_EQ(h.size(), FrameLog::kHistory);
  EXPECT_EQ(h.front(), static_cast<float>(n - static_cast<int>(FrameLog::kHistory)));
  EXPECT_EQ(h.back(), static_cast<float>(n - 1));
  const nlohmann::json r = log.recentJson();
  EXPECT_EQ(r["last_frame"], n);
  ASSERT_EQ(r["ms"].size(), FrameLog::kRecentFrames);
  EXPECT_EQ(r["ms"][0].get<float>(), 7.0f);  // the 7 oldest dropped
  const std::string kinds = r["kind"].get<std::string>();
  ASSERT_EQ(kinds.size(), FrameLog::kRecentFrames);
  EXPECT_EQ(kinds.substr(0, 4), "imim");  // frame 7 was idle
  EXPECT_EQ(r["render_width"][1], 100);
  EXPECT_EQ(log.summaryJson()["all"]["count"], n);  // the summaries cover every frame
}

TEST(FrameLog, LiveTimeIsTheMedianOfDrawingFramesSinceTheSettingsChanged) {
  FrameLog log;
  // Frames 0-2 at the old settings (moving, 50 ms), then the settings change at frame 3: a
  // rebuild frame (300 ms), an idle one (16 ms) and drawing frames of 20, 40, 30 ms.
  for (int i = 0; i < 3; ++i) log.add({50.0f, 0.0f, 0.0f, 0.0f, FrameKind::kMoving, 640});
  const int since = log.frames();
  EXPECT_EQ(log.liveSince(since).frames, 0);  // none yet
  EXPECT_EQ(log.liveSince(since).medianMs, 0.0);
  log.add({300.0f, 250.0f, 0.0f, 0.0f, FrameKind::kRebuild, 320});
  log.add({16.0f, 0.0f, 0.0f, 0.0f, FrameKind::kIdle, 0});
  for (float ms : {20.0f, 40.0f, 30.0f}) log.add({ms, 0.0f, 0.0f, 0.0f, FrameKind::kMoving, 480});
  const LiveFrameTime t = log.liveSince(since);
  EXPECT_EQ(t.frames, 3);
  EXPECT_EQ(t.medianMs, 30.0);  // of 20, 40, 30
  EXPECT_EQ(t.renderWidth, 480);
  // The latest two only: 40 and 30, median 35. From frame 0: the 50s count too (50 50 50 20 40 30).
  EXPECT_EQ(log.liveSince(since, 2).medianMs, 35.0);
  EXPECT_EQ(log.liveSince(0).medianMs, 45.0);
}

}  // namespace
}  // namespace penumbra::ui
