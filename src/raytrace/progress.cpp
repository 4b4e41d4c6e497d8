// parallelForWithProgress: the loop runs on a helper thread while the caller reports.
#include "raytrace/progress.h"

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <thread>

#include "core/parallel.h"

namespace penumbra::raytrace {

void parallelForWithProgress(int n, const std::function<void(int)>& body, const ProgressSpan& progress) {
  if (n <= 0) return;
  if (progress.callback == nullptr || !*progress.callback) {
    parallelFor(0, n, body);
    return;
  }
  std::atomic<int> done{0};
  std::atomic<bool> cancel{false};
  std::mutex mutex;
  std::condition_variable finishedCv;
  bool finished = false;
  std::exception_ptr error;          // from body, written by the helper thread only
  std::exception_ptr callbackError;  // from the callback, written by the caller only

  // The helper thread joins TBB's arena as an extra master; the caller only sleeps and reports,
  // so the callback always runs on the caller's thread (what a UI needs).
  std::thread worker([&] {
    try {
      parallelFor(0, n, [&](int i) {
        if (cancel.load(std::memory_order_relaxed)) return;
        body(i);
        done.fetch_add(1, std::memory_order_relaxed);
      });
    } catch (...) {
      error = std::current_exception();
      cancel = true;
    }
    std::lock_guard<std::mutex> lock(mutex);
    finished = true;
    finishedCv.notify_one();
  });

  {
    std::unique_lock<std::mutex> lock(mutex);
    while (!finished) {
      if (finishedCv.wait_for(lock, std::chrono::milliseconds(100), [&] { return finished; })) break;
      if (cancel) continue;
      float fraction = static_cast<float>(done.load()) / static_cast<float>(n);
      lock.unlock();
      bool keepGoing = true;
      try {
        keepGoing = (*progress.callback)(progress.begin + (progress.end - progress.begin) * fraction);
      } catch (...) {
        callbackError = std::current_exception();
        keepGoing = false;
      }
      if (!keepGoing) cancel = true;
      lock.lock();
    }
  }
  worker.join();
  if (error) std::rethrow_exception(error);
  if (callbackError) std::rethrow_exception(callbackError);
  if (cancel) throw Cancelled();
}

}  // namespace penumbra::raytrace
