// Parallel loops over TBB (the thread pool Embree already uses).
#pragma once
#include <tbb/blocked_range.h>
#include <tbb/global_control.h>
#include <tbb/parallel_for.h>

#include <memory>

namespace penumbra {

// Calls body(i) for i in [begin, end) on TBB's workers; body must be thread-safe.
template <typename Body>
void parallelFor(int begin, int end, const Body& body, int grain = 1) {
  tbb::parallel_for(tbb::blocked_range<int>(begin, end, grain), [&](const tbb::blocked_range<int>& r) {
    for (int i = r.begin(); i != r.end(); ++i) body(i);
  });
}

// The environment variable PENUMBRA_THREADS=N (N >= 1) limits TBB, and so the CPU tracers and
// Embree, to N threads for as long as the returned object lives; null when it is not set.
// Throws InputError naming the variable when it is not a positive integer.
std::unique_ptr<tbb::global_control> threadLimitFromEnvironment();

}  // namespace penumbra
