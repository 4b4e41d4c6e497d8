// The previewer's frame timings: the recent intervals the performance panel draws, summaries
// by what each frame did, and the last frames' records for benchmarks (the stats file).
#pragma once
#include <cstddef>
#include <deque>
#include <vector>

#include <nlohmann/json.hpp>

namespace penumbra::ui {

// What a frame did: voted LAM views of an incomplete precompute ('r'), drew the 3-D view with
// a complete one ('m', moving), or neither ('i', idle: only the panels).
enum class FrameKind : char { kRebuild = 'r', kMoving = 'm', kIdle = 'i' };

// One frame: its interval and parts, milliseconds, and the 3-D view's width in pixels (0 when
// the view was not drawn).
struct FrameRecord {
  float ms = 0.0f, precomputeMs = 0.0f, renderMs = 0.0f, swapMs = 0.0f;
  FrameKind kind = FrameKind::kIdle;
  int renderWidth = 0;
};

// The live frame time at the current settings: the median interval of the latest frames that
// drew the 3-D view with a complete precompute (FrameKind::kMoving), ms; frames: how many (0:
// none yet, medianMs 0); renderWidth: the last one's 3-D view width, pixels.
struct LiveFrameTime {
  double medianMs = 0.0;
  int frames = 0;
  int renderWidth = 0;
};

class FrameLog {
 public:
  static constexpr size_t kHistory = 240;        // intervals the panel's graph shows
  static constexpr size_t kRecentFrames = 2000;  // records the stats file lists

  void add(const FrameRecord& frame);
  int frames() const { return frames_; }
  // The last kHistory intervals, oldest first.
  std::vector<float> history() const { return {history_.begin(), history_.end()}; }
  // {"last_frame", "ms", "precompute_ms", "render_ms", "swap_ms", "render_width", "kind"}:
  // the last kRecentFrames records, oldest first, one array per field (kind: a string).
  nlohmann::json recentJson() const;
  // {"all", "rebuild", "moving", "idle"}: each {"count", "median", "mean", "fps_median"} of
  // every interval of that kind since the start (median: core/percentile's; fps_median:
  // 1000 / median, 0 when the median is 0; only "count" when there is none).
  nlohmann::json summaryJson() const;
  // The live frame time over the latest `maxFrames` drawing frames numbered >= firstFrame (a
  // frame's number: frames() before it was added), among the last kRecentFrames.
  LiveFrameTime liveSince(int firstFrame, size_t maxFrames = kLiveFrames) const;
  static constexpr size_t kLiveFrames = 15;

 private:
  int frames_ = 0;
  std::deque<float> history_;
  std::deque<FrameRecord> recent_;
  std::vector<double> all_, rebuild_, moving_, idle_;
};

}  // namespace penumbra::ui
