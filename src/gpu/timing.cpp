// timeGpuMs.
#include "gpu/timing.h"

#include "core/timer.h"
#include "gpu/debug.h"
#include "gpu/gl.h"

namespace penumbra::gpu {

const char* gpuClockName() { return isSoftwareRenderer() ? "glFinish+cpu" : "timer-query"; }

double timeGpuMs(const std::function<void()>& work) {
  if (isSoftwareRenderer()) {
    glFinish();
    Stopwatch sw;
    work();
    glFinish();
    return sw.elapsedMs();
  }
  GLuint q = 0;
  glCreateQueries(GL_TIME_ELAPSED, 1, &q);
  glBeginQuery(GL_TIME_ELAPSED, q);
  work();
  glEndQuery(GL_TIME_ELAPSED);
  GLuint64 ns = 0;
  glGetQueryObjectui64v(q, GL_QUERY_RESULT, &ns);
  glDeleteQueries(1, &q);
  return ns * 1e-6;
}

}  // namespace penumbra::gpu
