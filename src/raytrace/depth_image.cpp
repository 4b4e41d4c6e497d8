// DepthImage rendering, continuity flags and pyramid; viewpoints and frusta for a light.
#include "raytrace/depth_image.h"

#include <algorithm>
#include <cmath>
#include <mutex>

#include "core/error.h"
#include "core/parallel.h"
#include "core/percentile.h"
#include "core/polygon.h"
#include "core/sampling.h"
#include "raytrace/light_cells.h"
#include "raytrace/shadow_tracer.h"
#include "shadow/shadow_region.h"

namespace penumbra::raytrace {

void DepthImage::render(const EmbreeScene& scene, float continuityTolerance, const ProgressSpan& progress) {
  const int r = resolution;
  texels_.assign(static_cast<size_t>(r) * r, Texel{});
  const float sx = (tanHi.x - tanLo.x) / r, sy = (tanHi.y - tanLo.y) / r;
  parallelForWithProgress(r, [&](int j) {
    const float ty = tanLo.y + (j + 0.5f) * sy;
    for (int i = 0; i < r; ++i) {
      const float tx = tanLo.x + (i + 0.5f) * sx;
      // Unnormalized so that the ray parameter is the view depth z (dot(dir, forward) = 1).
      glm::vec3 dir = forward + tx * right + ty * up;
      EmbreeScene::Hit hit;
      if (!scene.intersect(viewpoint, dir, zNear, zFar, hit)) continue;
      // Plane n . q = dd in view space through q = z (tx, ty, 1): w(x', y') = n . (x', y', 1) / dd.
      glm::dvec3 n(glm::dot(hit.geometricNormal, right), glm::dot(hit.geometricNormal, up),
                   glm::dot(hit.geometricNormal, forward));
      double z = hit.t;
      double dd = z * (n.x * tx + n.y * ty + n.z);
      Texel& t = texel(i, j);
      t.w = static_cast<float>(1.0 / z);
      t.flags = kSurface;
      // Seen edge-on the gradient is unbounded: cap it at a 100% change of w per texel.
      double gx = n.x * sx / dd, gy = n.y * sy / dd;
      double cap = t.w;
      t.gx = std::isfinite(gx) ? static_cast<float>(std::clamp(gx, -cap, cap)) : 0.0f;
      t.gy = std::isfinite(gy) ? static_cast<float>(std::clamp(gy, -cap, cap)) : 0.0f;
    }
  }, progress);
  buildFlags(continuityTolerance);
  buildPyramid();
}

void DepthImage::buildFlags(float tolerance) {
  const int r = resolution;
  // Planes of a and b (b one texel along +X or +Y) agree at their shared edge's midpoint.
  auto continuous = [&](const Texel& a, const Texel& b, bool alongX) {
    if (!(a.flags & kSurface) || !(b.flags & kSurface)) return false;
    float wa = a.w + 0.5f * (alongX ? a.gx : a.gy);
    float wb = b.w - 0.5f * (alongX ? b.gx : b.gy);
    return std::abs(wa - wb) <= tolerance * std::max(std::abs(wa), std::abs(wb));
  };
  parallelFor(0, r, [&](int j) {
    for (int i = 0; i < r; ++i) {
      Texel& t = texel(i, j);
      if (!(t.flags & kSurface) || i == 0 || j == 0 || i == r - 1 || j == r - 1) continue;
      if (continuous(texel(i - 1, j), t, true) && continuous(t, texel(i + 1, j), true) &&
          continuous(texel(i, j - 1), t, false) && continuous(t, texel(i, j + 1), false))
        t.flags |= kInterior;
    }
  });
}

void DepthImage::buildPyramid() {
  // Planes merge while they deviate less than this fraction of the node's inverse depth: a
  // performance knob only, the tracer accounts for the deviation exactly.
  constexpr float kPlanarTolerance = 1e-3f;
  levelSize_.assign(1, resolution);
  levelOffset_.assign(1, 0);
  size_t total = 0;
  while (levelSize_.back() > 1) {
    int size = (levelSize_.back() + 1) / 2;
    levelOffset_.push_back(total);
    levelSize_.push_back(size);
    total += static_cast<size_t>(size) * size;
  }
  nodes_.assign(total, Node{});
  for (int level = 1; level < levelCount(); ++level) {
    const int below = levelSize_[level - 1];
    const int size = levelSize_[level];
    const float childSize = static_cast<float>(1 << (level - 1));
    parallelFor(0, size, [&](int j) {
      for (int i = 0; i < size; ++i) {
        Range n{kInfinity, -kInfinity};
        NodePlane p;
        bool planar = true;
        const float xc = (i + 0.5f) * 2.0f * childSize, yc = (j + 0.5f) * 2.0f * childSize;
        float dev = 0.0f;
        for (int c = 0; c < 4; ++c) {
          int ci = 2 * i + (c & 1), cj = 2 * j + (c >> 1);
          if (ci >= below || cj >= below) continue;
          Range child = level == 1 ? texelRange(texel(ci, cj)) : node(level - 1, ci, cj).range;
          n.minW = std::min(n.minW, child.minW);
          n.maxW = std::max(n.maxW, child.maxW);
          if (!planar) continue;
          NodePlane cp = level == 1 ? texelPlane(texel(ci, cj)) : node(level - 1, ci, cj).plane;
          if (cp.deviation < 0.0f) { planar = false; continue; }
          const float cx = (ci + 0.5f) * childSize, cy = (cj + 0.5f) * childSize;
          if (c == 0) p = {cp.w + cp.gx * (xc - cx) + cp.gy * (yc - cy), cp.gx, cp.gy, 0.0f};
          // The difference of two affine functions peaks at a corner of the child's square.
          float worst = 0.0f;
          for (int k = 0; k < 4; ++k) {
            float x = cx + ((k & 1) ? 0.5f : -0.5f) * childSize, y = cy + ((k & 2) ? 0.5f : -0.5f) * childSize;
            float mine = p.w + p.gx * (x - xc) + p.gy * (y - yc);
            float theirs = cp.w + cp.gx * (x - cx) + cp.gy * (y - cy);
            worst = std::max(worst, std::abs(mine - theirs));
          }
          dev = std::max(dev, worst + cp.deviation);
        }
        p.deviation = planar && dev <= kPlanarTolerance * std::abs(p.w) ? dev : -1.0f;
        nodes_[levelOffset_[level] + static_cast<size_t>(j) * size + i] = {n, p};
      }
    });
  }
}

std::vector<glm::vec2> depthViewpoints(int count, int cells, uint32_t seed) {
  if (count < 1) throw InputError("depth images: need at least one");
  if (count == 1) return {glm::vec2(0.5f)};
  float a = 0.5f / static_cast<float>(std::max(cells, 1));
  std::vector<glm::vec2> out = {{a, a}, {1 - a, 1 - a}, {1 - a, a}, {a, 1 - a}};
  out.resize(std::min(count, 4));
  if (count > 4)
    for (const glm::vec2& u : multiJitteredSamples(count - 4, seed, false)) out.push_back(a + (1 - 2 * a) * u);
  return out;
}

namespace {

// Tangent-space bounds (x/z, y/z) in one view.
struct Rect {
  glm::vec2 lo{kInfinity}, hi{-kInfinity};
  void extend(const glm::vec2& p) { lo = glm::min(lo, p); hi = glm::max(hi, p); }
  void extend(const Rect& r) { lo = glm::min(lo, r.lo); hi = glm::max(hi, r.hi); }
  bool empty() const { return !(lo.x <= hi.x && lo.y <= hi.y); }
};

// Bounds of the scene's triangles clipped to `box`, projected into each view: the part of each
// triangle in the view's frustum (z >= zNear along its axis, and inside its owned tangent
// rectangle `owned[v]`; an unbounded one clips nothing sideways).
std::vector<Rect> geometryBounds(const scene::Scene& scene, const Bounds3& box, float zNear,
                                 const std::vector<DepthImage>& views, const std::vector<Rect>& owned) {
  // The frustum's half-spaces dot(n, p) >= d per view, world space.
  struct Plane {
    glm::vec3 n;
    float d;
  };
  std::vector<std::vector<Plane>> frusta(views.size());
  for (size_t v = 0; v < views.size(); ++v) {
    const DepthImage& d = views[v];
    auto add = [&](const glm::vec3& n) { frusta[v].push_back({n, glm::dot(n, d.viewpoint)}); };
    frusta[v].push_back({d.forward, zNear + glm::dot(d.forward, d.viewpoint)});
    const Rect& o = owned[v];
    if (std::isfinite(o.lo.x)) add(d.right - o.lo.x * d.forward);   // x >= lo.x z
    if (std::isfinite(o.hi.x)) add(o.hi.x * d.forward - d.right);   // x <= hi.x z
    if (std::isfinite(o.lo.y)) add(d.up - o.lo.y * d.forward);
    if (std::isfinite(o.hi.y)) add(o.hi.y * d.forward - d.up);
  }
  std::vector<Rect> total(views.size());
  std::mutex mutex;
  for (const scene::Mesh& mesh : scene.meshes) {
    const int tris = static_cast<int>(mesh.triangleCount());
    const int chunk = 4096;
    parallelFor(0, (tris + chunk - 1) / chunk, [&](int c) {
      std::vector<Rect> local(views.size());
      for (int t = c * chunk; t < std::min(tris, (c + 1) * chunk); ++t) {
        Polygon3 poly = {mesh.positions[mesh.indices[3 * t]], mesh.positions[mesh.indices[3 * t + 1]],
                         mesh.positions[mesh.indices[3 * t + 2]]};
        for (int axis = 0; axis < 3 && poly.size() >= 3; ++axis) {
          glm::vec3 n(0.0f);
          n[axis] = 1.0f;
          poly = clipToHalfSpace(poly, n, box.lo[axis]);
          if (poly.size() >= 3) poly = clipToHalfSpace(poly, -n, -box.hi[axis]);
        }
        if (poly.size() < 3) continue;
        for (size_t v = 0; v < views.size(); ++v) {
          Polygon3 part = poly;
          for (const Plane& h : frusta[v]) {
            bool allIn = true, allOut = true;  // skip the clip when the plane misses the polygon
            for (const glm::vec3& q : part) {
              const bool in = glm::dot(h.n, q) >= h.d;
              allIn = allIn && in;
              allOut = allOut && !in;
            }
            if (allOut) part.clear();
            else if (!allIn) part = clipToHalfSpace(part, h.n, h.d);
            if (part.size() < 3) break;
          }
          if (part.size() < 3) continue;
          for (const glm::vec3& q : part) {
            glm::vec3 p = views[v].toView(q);
            if (p.z > 0.0f) local[v].extend(glm::vec2(p.x, p.y) / p.z);
          }
        }
      }
      std::lock_guard<std::mutex> lock(mutex);  // min/max merges: order-independent
      for (size_t v = 0; v < views.size(); ++v) total[v].extend(local[v]);
    });
  }
  return total;
}

}  // namespace

std::vector<DepthImage> buildDepthImages(const EmbreeScene& embree, const scene::Scene& scene,
                                         const scene::Light& light, const Receivers& receivers,
                                         const DepthImageSettings& settings, const ProgressSpan& progress) {
  receivers.validate();
  if (settings.resolution < 2 || settings.resolution > 16384)
    throw InputError("depth-image resolution must be in [2, 16384]");
  if (!(settings.nearFraction > 0.0f && settings.nearFraction < 1.0f))
    throw InputError("depth-image near fraction must be in (0, 1)");
  const std::vector<glm::vec2> params = depthViewpoints(settings.count, settings.cells, settings.seed);
  // 0. The faces every viewpoint looks through: the render plan's rule on the light's region.
  std::vector<shadow::LightFace> faces = {shadow::singleFace(light)};
  if (!settings.singleView && shadow::needsHemicube(light, shadow::lightRegion(scene, light).bounds))
    faces = shadow::hemicubeFaces(light);
  const bool hemicube = faces.size() > 1;
  std::vector<DepthImage> views;
  for (size_t v = 0; v < params.size(); ++v) {
    // The parameters span the light's bounding square: the rect itself, or the square around a
    // disk (so that the viewpoints' hull holds the whole disk; on the disk's diagonals only,
    // rays to its rim at 0 and 90 degrees come from far outside it and stay hidden more).
    glm::vec2 u = params[v];
    const glm::vec3 eye =
        light.type == scene::LightType::kDisk
            ? light.position + light.radius * ((2 * u.x - 1) * light.right() + (2 * u.y - 1) * light.upOrtho())
            : light.pointAt(u);
    for (const shadow::LightFace& f : faces) {
      DepthImage d;
      d.viewpoint = eye;
      d.group = static_cast<int>(v);
      d.face = hemicube ? f.kind : shadow::FaceKind::kSingle;
      d.forward = hemicube ? f.axis : light.direction;
      d.up = hemicube ? f.up : light.upOrtho();
      d.right = !hemicube || f.kind == shadow::FaceKind::kFront ? light.right() : glm::normalize(glm::cross(f.up, f.axis));
      d.resolution = settings.resolution;
      views.push_back(d);
    }
  }

  // 1. Ray origins exactly as the tracers offset them, and their depth range.
  std::vector<glm::vec3> origins;
  float zMax = 0.0f;
  glm::vec3 slack(0.0f);  // the largest offset of an origin from its receiver, per axis
  for (size_t k = 0; k < receivers.pixelCount(); ++k) {
    if (!receivers.covered[k] || !inFrontOfLight(light, receivers.position[k])) continue;
    glm::vec3 o = shadowRayOrigin(receivers, k, settings.offsetScale);
    origins.push_back(o);
    slack = glm::max(slack, glm::abs(o - receivers.position[k]));
    zMax = std::max(zMax, glm::dot(o - light.position, light.direction));
  }
  if (origins.empty() || !(zMax > 0.0f)) return views;  // all empty: nothing is lit anyway
  // Margins from what the test needs (the origins' own offsets and float rounding of the
  // depths), never a fraction of the scene.
  const float zNear = settings.nearFraction * zMax;
  const float margin = 2.0f * glm::length(slack);

  // 2. H's bounding box: receivers and the light (its lateral extent, as a box), padded.
  Bounds3 box;
  for (const glm::vec3& o : origins) box.extend(o);
  const float lr = light.type == scene::LightType::kRect ? 0.5f * light.size.x : light.extentRadius();
  const float lu = light.type == scene::LightType::kRect ? 0.5f * light.size.y : light.extentRadius();
  for (int c = 0; c < 4; ++c)
    box.extend(light.position + ((c & 1) ? lr : -lr) * light.right() + ((c & 2) ? lu : -lu) * light.upOrtho());
  // Padded by two texels of the images' resolution over the box (geometry that touches H only
  // within a texel is still rasterized where the tracer can see it; more geometry is always
  // safe, it only costs window) and by the origins' offsets.
  const glm::vec3 pad = glm::vec3(2.0f * glm::length(box.extent()) / static_cast<float>(settings.resolution) + margin);
  box.lo -= pad;
  box.hi += pad;
  std::vector<Rect> owned;
  for (const DepthImage& d : views) {
    const shadow::TangentWindow w = shadow::faceTangentWindow(d.face);
    owned.push_back({w.lo, w.hi});
  }
  std::vector<Rect> geometry = geometryBounds(scene, box, zNear, views, owned);

  // 3. Per view, its window (tangent rectangle) and depth range.
  std::vector<Rect> windows(views.size());
  std::vector<double> depths(views.size(), 0.0);  // the receivers' median depth it sees (hemicube)
  std::vector<double> allDepths;
  for (size_t v = 0; v < views.size(); ++v) {
    DepthImage& d = views[v];
    Rect recv;
    float zFar = 0.0f;
    std::vector<double> mine;
    if (!hemicube) {
      // Receivers' projections, H's projection (segments from each origin o to the light, cut
      // at zNear: tangent (L - v)/zNear + (o - L)/z_o, extreme at the light's lateral extremes
      // since 1/zNear > 1/z_o), and the clipped geometry.
      Rect hull;
      glm::vec2 vl(glm::dot(d.viewpoint - light.position, light.right()),
                   glm::dot(d.viewpoint - light.position, light.upOrtho()));
      for (const glm::vec3& o : origins) {
        glm::vec3 q = d.toView(o);
        if (q.z <= zNear) continue;
        glm::vec2 ol = glm::vec2(q.x, q.y) + vl;  // o's lateral position in the light's frame
        recv.extend(glm::vec2(q.x, q.y) / q.z);
        hull.extend(glm::vec2(q.x, q.y) / q.z);
        float k = 1.0f / zNear - 1.0f / q.z;
        hull.extend(glm::vec2(lr, lu) * k + ol / q.z - vl / zNear);
        hull.extend(-glm::vec2(lr, lu) * k + ol / q.z - vl / zNear);
      }
      Rect seen = recv;
      seen.extend(geometry[v]);
      seen.lo = glm::max(seen.lo, hull.lo);
      seen.hi = glm::min(seen.hi, hull.hi);
      if (seen.empty() || recv.empty()) continue;
      windows[v] = seen;
      zFar = zMax;
    } else {
      // The receivers and geometry in the face's cone; every segment's far end (an origin, or
      // the light) bounds its depth.
      const Rect& o = owned[v];
      for (const glm::vec3& p : origins) {
        glm::vec3 q = d.toView(p);
        zFar = std::max(zFar, q.z);
        if (q.z <= zNear) continue;
        glm::vec2 t = glm::vec2(q.x, q.y) / q.z;
        if (t.x < o.lo.x || t.x > o.hi.x || t.y < o.lo.y || t.y > o.hi.y) continue;
        recv.extend(t);
        mine.push_back(q.z);
      }
      zFar = std::max(zFar, 2.0f * std::max(lr, lu));
      Rect seen = recv;
      seen.extend(geometry[v]);
      seen.lo = glm::max(seen.lo, o.lo);
      seen.hi = glm::min(seen.hi, o.hi);
      if (seen.empty()) continue;
      windows[v] = seen;
      depths[v] = median(mine);
      allDepths.insert(allDepths.end(), mine.begin(), mine.end());
    }
    d.zNear = zNear;
    d.zFar = zFar * (1.0f + 1e-3f) + margin;
    d.empty = false;
  }
  // The texel budget of each viewpoint among its faces: one footprint on the receivers.
  if (hemicube) {
    const double everyone = median(allDepths);
    for (size_t first = 0; first < views.size(); first += faces.size()) {
      std::vector<double> weight(faces.size(), 0.0);
      double sumSq = 0.0;
      for (size_t f = 0; f < faces.size(); ++f) {
        const size_t v = first + f;
        if (views[v].empty) continue;
        const glm::vec2 ext = windows[v].hi - windows[v].lo;
        weight[f] = static_cast<double>(std::max(ext.x, ext.y)) * (depths[v] > 0.0 ? depths[v] : everyone);
        sumSq += weight[f] * weight[f];
      }
      for (size_t f = 0; f < faces.size(); ++f) {
        const size_t v = first + f;
        if (views[v].empty || !(sumSq > 0.0)) continue;
        const double r = settings.resolution * weight[f] / std::sqrt(sumSq);
        views[v].resolution = std::max(16, static_cast<int>(std::lround(r)));
      }
    }
  }
  for (size_t v = 0; v < views.size(); ++v) {
    DepthImage& d = views[v];
    if (d.empty) continue;
    // Pad by two texels (plus a floor for a degenerate extent) so edges are sampled inside.
    const Rect& seen = windows[v];
    glm::vec2 ext = glm::max(seen.hi - seen.lo, glm::vec2(1e-6f * (1.0f + glm::length(seen.hi))));
    glm::vec2 pad = ext * (2.0f / static_cast<float>(std::max(d.resolution - 4, 1)));
    d.tanLo = seen.lo - pad;
    d.tanHi = seen.lo + ext + pad;
  }

  // 4. Render.
  const float span = (progress.end - progress.begin) / static_cast<float>(views.size());
  for (size_t v = 0; v < views.size(); ++v) {
    if (views[v].empty) continue;
    ProgressSpan part{progress.callback, progress.begin + span * v, progress.begin + span * (v + 1)};
    views[v].render(embree, settings.continuityTolerance, part);
  }
  return views;
}

}  // namespace penumbra::raytrace
