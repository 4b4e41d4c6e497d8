// StillJob without a window: receivers from Embree camera rays, traced on the worker thread;
// a finished still has the receivers' size and ATT in [0, 1], a cancelled one stops promptly.
#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "ui/still_job.h"
#include "raytrace/primary_hits.h"
#include "scene/load.h"

using namespace penumbra;
using Clock = std::chrono::steady_clock;

namespace {

scene::Scene boxes() { return scene::loadScene(std::string(PENUMBRA_SOURCE_DIR) + "/scenes/boxes.json"); }

ui::StillRequest request(const scene::Scene& s, shadow::Method m, int cells, int w, int h) {
  ui::StillRequest r;
  r.method = m;
  r.settings.lightCells = cells;
  r.settings.depthImageSize = 256;
  r.light = s.lights.at(0);
  r.camera = s.camera;
  r.receivers = raytrace::primaryHits(raytrace::EmbreeScene(s), s.camera, w, h);
  return r;
}

// Polls until the job reports an outcome; kNone after `seconds`.
ui::StillJob::Outcome waitOutcome(ui::StillJob& job, ui::StillResult& res, std::string& msg, double seconds) {
  auto end = Clock::now() + std::chrono::duration<double>(seconds);
  while (Clock::now() < end) {
    ui::StillJob::Outcome o = job.poll(res, msg);
    if (o != ui::StillJob::Outcome::kNone) return o;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return ui::StillJob::Outcome::kNone;
}

}  // namespace

TEST(StillJob, TracesOnTheWorkerAndReportsOnce) {
  scene::Scene s = boxes();
  ui::StillJob job(s);
  job.start(request(s, shadow::Method::kCbrt, 8, 64, 48));
  ui::StillResult res;
  std::string msg;
  ASSERT_EQ(waitOutcome(job, res, msg, 30.0), ui::StillJob::Outcome::kDone) << msg;
  ASSERT_EQ(res.attenuation.width(), 64);
  ASSERT_EQ(res.attenuation.height(), 48);
  float lo = 1.0f, hi = 0.0f;
  for (int y = 0; y < 48; ++y)
    for (int x = 0; x < 64; ++x) {
      lo = std::min(lo, res.attenuation.at(x, y, 0));
      hi = std::max(hi, res.attenuation.at(x, y, 0));
    }
  EXPECT_GE(lo, 0.0f);
  EXPECT_LE(hi, 1.0f);
  EXPECT_LT(lo, 0.1f) << "the box shadows the ground";
  EXPECT_GT(hi, 0.9f);
  EXPECT_TRUE(res.request.receivers.position.empty()) << "receivers are dropped with the request";
  EXPECT_EQ(res.request.camera.position, s.camera.position);
  EXPECT_EQ(job.poll(res, msg), ui::StillJob::Outcome::kNone) << "reported twice";
  EXPECT_FALSE(job.running());
}

TEST(StillJob, CancelStopsPromptlyAndRestartWorks) {
  scene::Scene s = boxes();
  ui::StillJob job(s);
  job.start(request(s, shadow::Method::kRaytrace, 64, 320, 240));  // 4096 rays per pixel: minutes
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  ASSERT_TRUE(job.running());
  auto t0 = Clock::now();
  job.cancel();
  ui::StillResult res;
  std::string msg;
  EXPECT_EQ(waitOutcome(job, res, msg, 10.0), ui::StillJob::Outcome::kCancelled);
  EXPECT_LT(std::chrono::duration<double>(Clock::now() - t0).count(), 3.0);
  EXPECT_NE(msg.find("cancelled"), std::string::npos);
  job.start(request(s, shadow::Method::kRaytrace, 2, 32, 24));
  EXPECT_EQ(waitOutcome(job, res, msg, 30.0), ui::StillJob::Outcome::kDone) << msg;
}

TEST(StillJob, DestroyingARunningJobJoinsIt) {
  scene::Scene s = boxes();
  auto t0 = Clock::now();
  {
    ui::StillJob job(s);
    job.start(request(s, shadow::Method::kRaytrace, 64, 320, 240));
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
  }
  EXPECT_LT(std::chrono::duration<double>(Clock::now() - t0).count(), 5.0);
}
