// Hard-case helpers: any-method rendering, statistics, diagnostics.
#include "hard_cases_common.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "raytrace/embree_scene.h"
#include "raytrace/primary_hits.h"
#include "render/cpu_pass.h"
#include "render/renderer.h"

namespace penumbra::test::hc {

shadow::ShadowSettings settingsFor(shadow::Method m) {
  shadow::ShadowSettings s;
  s.method = m;
  return s;
}

shadow::ShadowSettings accurateSettings(shadow::Method m, int lightCells) {
  shadow::ShadowSettings s = settingsFor(m);
  s.lightSamples = 256;
  s.lightCells = lightCells;
  return s;
}

const std::vector<shadow::Method>& allMethods() {
  static const std::vector<shadow::Method> m = {shadow::Method::kLam, shadow::Method::kAccum,
                                                shadow::Method::kRaytrace, shadow::Method::kCbrt,
                                                shadow::Method::kHard, shadow::Method::kPcss};
  return m;
}

const char* name(shadow::Method m) { return shadow::methodName(m); }

raytrace::Receivers cpuReceivers(const scene::Scene& scene, const Frame& f, const raytrace::EmbreeScene& embree) {
  raytrace::Receivers receivers = raytrace::receiversFromImages(f.positions, f.normals);  // geometric normals
  raytrace::refineReceivers(embree, scene.camera, receivers);
  return receivers;
}

Frame renderAny(const scene::Scene& scene, const shadow::ShadowSettings& s, int width, int height, int light) {
  ensureContext();
  render::Renderer r(scene);
  r.setSettings(s);
  r.setShadowOutputLight(light);
  Frame f;
  if (!shadow::isCpuMethod(s.method)) {
    r.renderFrame(scene.camera, width, height);
    f.att = r.readShadow();
  } else {
    raytrace::EmbreeScene embree(scene);
    render::CpuPassResult traced = render::runCpuPasses(r, embree, scene.camera, width, height);
    r.renderFrame(scene.camera, width, height);
    f.att = r.readShadow();  // the traced factor as the renderer shades it (unshadowed if not traced)
    if (traced.lights[light].traced()) f.att = traced.lights[light].result.attenuation;
  }
  f.positions = r.readPositions();
  f.normals = r.readNormals();
  f.color = r.readColor();
  return f;
}

scene::Camera cameraAbove(const glm::vec3& centre, float height, float halfWidth) {
  scene::Camera c;
  c.position = centre + glm::vec3(0.0f, height, 0.0f);
  c.target = centre;
  c.up = glm::vec3(0.0f, 0.0f, -1.0f);
  c.fovY = 2.0f * std::atan(halfWidth / height);
  return c;
}

int countInvalid(const Image& att, std::string* why) {
  int bad = 0;
  for (int y = 0; y < att.height(); ++y)
    for (int x = 0; x < att.width(); ++x) {
      float v = att.at(x, y, 0), a = att.at(x, y, 1);
      bool ok = std::isfinite(v) && v >= 0.0f && v <= 1.0f && (a == 0.0f || a == 1.0f);
      if (!ok) {
        if (bad == 0 && why) {
          char buf[128];
          std::snprintf(buf, sizeof buf, "pixel (%d, %d): Y = %g, A = %g", x, y, v, a);
          *why = buf;
        }
        ++bad;
      }
    }
  return bad;
}

Diff diffImages(const Image& a, const Image& b, const std::function<bool(int, int)>& use, float threshold) {
  Diff d;
  for (int y = 0; y < a.height(); ++y)
    for (int x = 0; x < a.width(); ++x) {
      if (a.at(x, y, 1) == 0.0f || b.at(x, y, 1) == 0.0f) continue;
      if (use && !use(x, y)) continue;
      double e = std::abs(double(a.at(x, y, 0)) - double(b.at(x, y, 0)));
      if (!std::isfinite(e)) e = 1.0;
      d.mean += e;
      d.max = std::max(d.max, e);
      d.over += e > threshold;
      ++d.pixels;
    }
  d.mean /= std::max(d.pixels, 1);
  return d;
}

std::string diagnose(const std::string& name, const Image& a, const Image& b) {
  Image diff(a.width(), a.height(), {"Y", "A"});
  for (int y = 0; y < a.height(); ++y)
    for (int x = 0; x < a.width(); ++x) {
      diff.at(x, y, 0) = std::abs(a.at(x, y, 0) - b.at(x, y, 0));
      diff.at(x, y, 1) = a.at(x, y, 1);
    }
  std::string out = writeDiagnostic("hard_cases_" + name + "_a", a) + " " +
                    writeDiagnostic("hard_cases_" + name + "_b", b) + " " +
                    writeDiagnostic("hard_cases_" + name + "_diff", diff);
  std::printf("[hard_cases] diagnostics: %s\n", out.c_str());
  std::fflush(stdout);
  return out;
}

std::string diagnose(const std::string& name, const Image& a) {
  std::string out = writeDiagnostic("hard_cases_" + name, a);
  std::printf("[hard_cases] diagnostics: %s\n", out.c_str());
  std::fflush(stdout);
  return out;
}

Image imageOf(const Image& positions, const std::function<float(int, int)>& f) {
  Image out(positions.width(), positions.height(), {"Y", "A"});
  for (int y = 0; y < positions.height(); ++y)
    for (int x = 0; x < positions.width(); ++x)
      if (covered(positions, x, y)) {
        out.at(x, y, 0) = f(x, y);
        out.at(x, y, 1) = 1.0f;
      }
  return out;
}

void report(const std::string& key, const std::string& line) {
  std::printf("[hard_cases] %s: %s\n", key.c_str(), line.c_str());
  std::fflush(stdout);
  ::testing::Test::RecordProperty(key, line);
}

bool onPlaneInterior(const Image& pos, int x, int y, float planeY, float tol) {
  if (x < 1 || y < 1 || x + 1 >= pos.width() || y + 1 >= pos.height()) return false;
  for (int dy = -1; dy <= 1; ++dy)
    for (int dx = -1; dx <= 1; ++dx)
      if (!covered(pos, x + dx, y + dy) || std::abs(pos.at(x + dx, y + dy, 1) - planeY) > tol) return false;
  return true;
}

bool awayFromSilhouette(const Image& pos, int x, int y, float tol) {
  if (x < 1 || y < 1 || x + 1 >= pos.width() || y + 1 >= pos.height()) return false;
  if (!covered(pos, x, y)) return false;
  return onPlaneInterior(pos, x, y, pos.at(x, y, 1), tol);
}

}  // namespace penumbra::test::hc
