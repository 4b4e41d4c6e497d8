// Test scenes, receivers and comparisons.
#include "test_scenes.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <sstream>

#include "core/image_io.h"
#include "raytrace/embree_scene.h"
#include "raytrace/primary_hits.h"
#include "scene/shapes.h"

namespace penumbra::raytrace::testing {

scene::Light rectLight(const glm::vec3& pos, const glm::vec2& size, const glm::vec3& dir, const glm::vec3& up) {
  scene::Light l;
  l.type = scene::LightType::kRect;
  l.position = pos;
  l.direction = dir;
  l.up = up;
  l.size = size;
  l.orthonormalize();
  return l;
}

Receivers gridReceivers(float x0, float x1, float z0, float z1, float height, int w, int h) {
  Receivers r;
  r.width = w;
  r.height = h;
  for (int j = 0; j < h; ++j)
    for (int i = 0; i < w; ++i) {
      r.position.emplace_back(x0 + (x1 - x0) * (i + 0.5f) / w, height, z0 + (z1 - z0) * (j + 0.5f) / h);
      r.normal.emplace_back(0.0f, 1.0f, 0.0f);
      r.covered.push_back(1);
    }
  return r;
}

namespace {

glm::mat4 translate(float x, float y, float z) { return glm::translate(glm::mat4(1.0f), glm::vec3(x, y, z)); }

Receivers fromCamera(const scene::Scene& s, const glm::vec3& eye, const glm::vec3& target, int res) {
  EmbreeScene embree(s);
  scene::Camera cam;
  cam.position = eye;
  cam.target = target;
  cam.fovY = radians(50.0f);
  return primaryHits(embree, cam, res, res);
}

}  // namespace

// A 1 m cube resting on a square ground of side `ground`, lit by a 0.6 m rect light 3 m up and
// to one side, the camera framing the cube and its penumbra; everything translated by
// `offset` (world coordinates, written into the scene file as a user would).
std::string cubeOnGroundJson(double ground, const glm::dvec3& offset, double scale) {
  auto at = [&](double x, double y, double z) {
    std::ostringstream s;
    s.precision(17);
    s << "[" << offset.x + scale * x << ", " << offset.y + scale * y << ", " << offset.z + scale * z << "]";
    return s.str();
  };
  std::ostringstream j;
  j.precision(17);
  j << R"({"models": [{"shape": "plane", "size": [)" << ground << ", " << ground << R"(], "translation": )"
    << at(0, 0, 0) << R"(},
     {"shape": "box", "size": [)" << scale << ", " << scale << ", " << scale << R"(], "translation": )"
    << at(0, 0.5, 0) << R"(}],
     "lights": [{"type": "rect", "position": )" << at(0.9, 3.0, 0.4)
    << R"(, "direction": [0, -1, 0], "up": [0, 0, -1], "size": [)" << 0.6 * scale << ", " << 0.6 * scale << R"(]}],
     "camera": {"position": )" << at(-2.2, 3.2, 3.4) << R"(, "target": )" << at(-0.4, 0.2, -0.3)
    << R"(, "fov_y_deg": 50}})";
  return j.str();
}

std::vector<glm::vec3> squareOccluderQuad() {
  return {{-0.5f, 1.0f, 0.5f}, {0.5f, 1.0f, 0.5f}, {0.5f, 1.0f, -0.5f}, {-0.5f, 1.0f, -0.5f}};
}

TestScene squareOccluderScene(int res) {
  TestScene t;
  t.name = "square";
  t.scene.meshes.push_back(scene::makePlane(8, 8));
  t.scene.meshes.push_back(scene::makePlane(1, 1, translate(0, 1, 0)));
  t.light = rectLight({0, 3, 0}, {1, 1});
  t.scene.lights.push_back(t.light);
  t.receivers = gridReceivers(-2, 2, -2, 2, 0, res, res);
  return t;
}

TestScene wireScene(int res) {
  TestScene t;
  t.name = "wire";
  t.scene.meshes.push_back(scene::makePlane(8, 8));
  t.scene.meshes.push_back(scene::makeBox({0.01f, 0.01f, 3.0f}, translate(0, 1, 0)));
  t.light = rectLight({0, 3, 0}, {1, 1});
  t.scene.lights.push_back(t.light);
  t.receivers = gridReceivers(-0.8f, 0.8f, -0.8f, 0.8f, 0, res, res);
  return t;
}

TestScene leafScene(int res) {
  TestScene t;
  t.name = "leaf";
  t.scene.meshes.push_back(scene::makePlane(8, 8));
  glm::mat4 m = translate(0.1f, 1.3f, 0.0f) * glm::rotate(glm::mat4(1.0f), 0.5f, glm::vec3(1, 0, 0.3f)) *
                glm::rotate(glm::mat4(1.0f), 0.7f, glm::vec3(0, 1, 0));
  t.scene.meshes.push_back(scene::makePlane(0.3f, 0.15f, m));
  scene::Mesh tri;
  tri.name = "triangle";
  tri.positions = {{-0.3f, 1.2f, 0.2f}, {-0.15f, 1.25f, 0.25f}, {-0.25f, 1.3f, 0.05f}};
  tri.indices = {0, 1, 2};
  t.scene.meshes.push_back(tri);
  t.light = rectLight({0, 3, 0}, {1, 1});
  t.scene.lights.push_back(t.light);
  t.receivers = gridReceivers(-0.8f, 0.8f, -0.8f, 0.8f, 0, res, res);
  return t;
}

TestScene boxOnPlaneScene(int res) {
  TestScene t;
  t.name = "box_on_plane";
  t.scene.meshes.push_back(scene::makePlane(8, 8));
  t.scene.meshes.push_back(scene::makeBox({1, 1, 1}, translate(0, 0.5f, 0)));
  t.light = rectLight({0.8f, 3, 0.3f}, {1, 1});
  t.scene.lights.push_back(t.light);
  t.receivers = fromCamera(t.scene, {2.5f, 3.0f, 3.5f}, {0, 0.3f, 0}, res);
  return t;
}

TestScene widePenumbraScene(int res) {
  TestScene t;
  t.name = "wide_penumbra";
  t.scene.meshes.push_back(scene::makePlane(10, 10));
  t.scene.meshes.push_back(scene::makeBox({0.6f, 0.6f, 0.6f}, translate(-0.8f, 0.3f, -0.4f)));
  t.scene.meshes.push_back(scene::makeBox({0.2f, 1.5f, 0.2f}, translate(0.7f, 0.75f, -0.6f)));
  t.scene.meshes.push_back(scene::makeBox({0.5f, 0.1f, 0.8f}, translate(0.2f, 1.2f, 0.5f)));
  t.light = rectLight({0, 2.5f, 0}, {2, 2});
  t.scene.lights.push_back(t.light);
  t.receivers = fromCamera(t.scene, {0.0f, 4.0f, 4.0f}, {0, 0.2f, 0}, res);
  return t;
}

TestScene diskLightScene(int res) {
  TestScene t = widePenumbraScene(res);
  t.name = "disk_light";
  t.light.type = scene::LightType::kDisk;
  t.light.radius = 1.0f;
  t.scene.lights = {t.light};
  return t;
}

void expectValid(const VisibilityResult& r, const Receivers& recv, int maxRays) {
  ASSERT_EQ(r.attenuation.width(), recv.width);
  ASSERT_EQ(r.attenuation.height(), recv.height);
  for (int y = 0; y < recv.height; ++y)
    for (int x = 0; x < recv.width; ++x) {
      float cov = recv.covered[recv.index(x, y)] ? 1.0f : 0.0f;
      for (const Image* img : {&r.attenuation, &r.irradianceRatio}) {
        float v = img->at(x, y, 0);
        ASSERT_TRUE(std::isfinite(v) && v >= 0.0f && v <= 1.0f) << x << ", " << y << ": " << v;
        ASSERT_EQ(img->at(x, y, 1), cov);
        if (cov == 0.0f) {
          ASSERT_EQ(v, 0.0f);
        }
      }
      float n = r.raysPerPixel.at(x, y, 0);
      ASSERT_TRUE(n >= 0.0f && n <= maxRays);
    }
}

ImageError compareY(const Image& a, const Image& b) {
  ImageError e;
  std::vector<double> diffs;
  double sum = 0.0, sumSigned = 0.0;
  for (int y = 0; y < a.height(); ++y)
    for (int x = 0; x < a.width(); ++x) {
      if (a.at(x, y, 1) <= 0.0f || b.at(x, y, 1) <= 0.0f) continue;
      double d = static_cast<double>(a.at(x, y, 0)) - b.at(x, y, 0);
      diffs.push_back(std::abs(d));
      sum += std::abs(d);
      sumSigned += d;
    }
  e.pixels = static_cast<int>(diffs.size());
  if (diffs.empty()) return e;
  e.mean = sum / diffs.size();
  e.meanSigned = sumSigned / diffs.size();
  std::sort(diffs.begin(), diffs.end());
  e.p99 = diffs[std::min(diffs.size() - 1, static_cast<size_t>(0.99 * diffs.size()))];
  e.max = diffs.back();
  return e;
}

std::string writeDiagnostic(const std::string& name, const Image& a, const Image& b) {
  Image out(a.width(), a.height(), {"a", "b", "diff"});
  struct Px { float d; int x, y; };
  std::vector<Px> worst;
  for (int y = 0; y < a.height(); ++y)
    for (int x = 0; x < a.width(); ++x) {
      out.at(x, y, 0) = a.at(x, y, 0);
      out.at(x, y, 1) = b.at(x, y, 0);
      out.at(x, y, 2) = a.at(x, y, 0) - b.at(x, y, 0);
      worst.push_back({std::abs(out.at(x, y, 2)), x, y});
    }
  std::string path = ::testing::TempDir() + "/" + name + "_diff.exr";
  writeExr(path, out);
  std::sort(worst.begin(), worst.end(), [](const Px& p, const Px& q) { return p.d > q.d; });
  std::ostringstream s;
  s << path << "\nworst pixels (x, y: a b):";
  for (size_t i = 0; i < std::min<size_t>(8, worst.size()); ++i)
    s << "\n  " << worst[i].x << ", " << worst[i].y << ": " << a.at(worst[i].x, worst[i].y, 0) << " "
      << b.at(worst[i].x, worst[i].y, 0);
  return s.str();
}

}  // namespace penumbra::raytrace::testing
