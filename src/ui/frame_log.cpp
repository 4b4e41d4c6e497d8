// The previewer's frame timings (frame_log.h).
#include "ui/frame_log.h"

#include "core/percentile.h"

namespace penumbra::ui {

namespace {

nlohmann::json summary(const std::vector<double>& ms) {
  nlohmann::json j = {{"count", ms.size()}};
  if (ms.empty()) return j;
  double sum = 0.0;
  for (double v : ms) sum += v;
  const double m = median(ms);
  j["median"] = m;
  j["mean"] = sum / static_cast<double>(ms.size());
  j["fps_median"] = m > 0.0 ? 1000.0 / m : 0.0;
  return j;
}

}  // namespace

void FrameLog::add(const FrameRecord& f) {
  ++frames_;
  history_.push_back(f.ms);
  if (history_.size() > kHistory) history_.pop_front();
  recent_.push_back(f);
  if (recent_.size() > kRecentFrames) recent_.pop_front();
  all_.push_back(f.ms);
  (f.kind == FrameKind::kRebuild ? rebuild_ : f.kind == FrameKind::kMoving ? moving_ : idle_).push_back(f.ms);
}

nlohmann::json FrameLog::recentJson() const {
  std::vector<float> ms, pre, ren, swp;
  std::vector<int> widths;
  std::string kinds;
  for (const FrameRecord& f : recent_) {
    ms.push_back(f.ms);
    pre.push_back(f.precomputeMs);
    ren.push_back(f.renderMs);
    swp.push_back(f.swapMs);
    widths.push_back(f.renderWidth);
    kinds += static_cast<char>(f.kind);
  }
  return {{"last_frame", frames_}, {"ms", ms}, {"precompute_ms", pre}, {"render_ms", ren},
          {"swap_ms", swp}, {"render_width", widths}, {"kind", kinds}};
}

LiveFrameTime FrameLog::liveSince(int firstFrame, size_t maxFrames) const {
  LiveFrameTime t;
  std::vector<double> ms;
  int number = frames_;  // one past the newest record's number
  for (auto it = recent_.rbegin(); it != recent_.rend() && ms.size() < maxFrames; ++it) {
    if (--number < firstFrame) break;
    if (it->kind != FrameKind::kMoving) continue;
    if (ms.empty()) t.renderWidth = it->renderWidth;
    ms.push_back(it->ms);
  }
  t.frames = static_cast<int>(ms.size());
  if (!ms.empty()) t.medianMs = median(ms);
  return t;
}

nlohmann::json FrameLog::summaryJson() const {
  return {{"all", summary(all_)}, {"rebuild", summary(rebuild_)}, {"moving", summary(moving_)},
          {"idle", summary(idle_)}};
}

}  // namespace penumbra::ui
