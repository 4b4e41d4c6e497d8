// RunStats to JSON.
#include "app/stats_json.h"


#include "core/atomic_file.h"
#include "core/error.h"

namespace penumbra::app {

nlohmann::json toJson(const RunStats& s) {
  nlohmann::json j;
  j["method"] = s.method;
  j["width"] = s.width;
  j["height"] = s.height;
  j["scene"] = {{"path", s.scenePath}, {"triangles", s.triangles}, {"lights", s.lights}};
  j["timings_ms"] = {{"load", s.loadMs},
                     {"precompute", s.precomputeMs},
                     {"precompute_views", s.precomputeViewsMs},
                     {"precompute_merge", s.precomputeMergeMs},
                     {"frame_median", s.frameMedianMs},
                     {"frames", s.frameMs},
                     {"total", s.totalMs}};
  j["passes"] = s.passes;
  j["device"] = s.device;
  j["clock"] = s.clock;
  for (auto& [k, v] : s.extra.items()) j[k] = v;
  return j;
}

void writeStats(const std::string& path, const RunStats& s) {
  writeTextAtomically(path, toJson(s).dump(2) + "\n");
}

}  // namespace penumbra::app
