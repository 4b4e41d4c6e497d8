// A parallel loop that reports progress from the calling thread and can be cancelled.
#pragma once
#include <functional>

#include "raytrace/visibility.h"

namespace penumbra::raytrace {

// The part [begin, end] of a run's overall progress that one phase reports into.
struct ProgressSpan {
  const ProgressCallback* callback = nullptr;
  float begin = 0.0f;
  float end = 1.0f;
};

// Runs body(i) for i in [0, n) on TBB's workers. With a callback, the calling thread waits and
// reports begin + (end - begin) * done / n about every 100 ms; when the callback returns false
// the remaining items are skipped and Cancelled is thrown. Exceptions from body propagate.
void parallelForWithProgress(int n, const std::function<void(int)>& body, const ProgressSpan& progress);

}  // namespace penumbra::raytrace
