// The --stats JSON file: what ran, how long it took, and the LAM's size.
#pragma once
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace penumbra::app {

struct RunStats {
  std::string method;
  std::string scenePath;
  int width = 0, height = 0;
  size_t triangles = 0;
  size_t lights = 0;
  double loadMs = 0, precomputeMs = 0, precomputeViewsMs = 0, precomputeMergeMs = 0;
  double frameMedianMs = 0, totalMs = 0;
  std::vector<double> frameMs;
  std::vector<std::string> passes;
  std::string device;
  std::string clock;
  nlohmann::json extra = nlohmann::json::object();  // method-specific: lam, rays, ...
};

nlohmann::json toJson(const RunStats& s);
// Writes the JSON atomically (temporary name, then rename).
void writeStats(const std::string& path, const RunStats& s);

}  // namespace penumbra::app
