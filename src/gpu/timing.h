// GPU timing: timer queries on real GPUs; glFinish + a CPU clock on llvmpipe, whose
// GL_TIME_ELAPSED does not measure its work.
#pragma once
#include <functional>

namespace penumbra::gpu {

// Runs `work` (GL commands) and returns the milliseconds the GPU spent on it. Blocks until
// the work has finished either way.
double timeGpuMs(const std::function<void()>& work);
// Which clock timeGpuMs uses in the current context: "timer-query" or "glFinish+cpu".
const char* gpuClockName();

}  // namespace penumbra::gpu
