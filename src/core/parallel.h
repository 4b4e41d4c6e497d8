// Parallel loops over TBB (the thread pool Embree already uses).
#pragma once
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

namespace penumbra {

// Calls body(i) for i in [begin, end) on TBB's workers; body must be thread-safe.
template <typename Body>
void parallelFor(int begin, int end, const Body& body, int grain = 1) {
  tbb::parallel_for(tbb::blocked_range<int>(begin, end, grain), [&](const tbb::blocked_range<int>& r) {
    for (int i = r.begin(); i != r.end(); ++i) body(i);
  });
}

}  // namespace penumbra
