// ImageTracer: hierarchical marching of a segment through each depth image and their union.
#include "raytrace/image_tracer.h"

#include <algorithm>
#include <array>

#include "core/error.h"

namespace penumbra::raytrace {

namespace {

struct Interval {
  float t0, t1;
};

// Sorted, disjoint parameter intervals with a fixed capacity: on overflow the two closest
// merge, which only grows the hidden set (the conservative direction: towards "blocked").
class IntervalList {
 public:
  bool empty() const { return size_ == 0; }
  int size() const { return size_; }
  const Interval& operator[](int i) const { return items_[i]; }
  void clear() { size_ = 0; }
  // Adds [t0, t1], merging with whatever it touches (within kTouch).
  void add(float t0, float t1) {
    int i = 0;
    while (i < size_ && items_[i].t1 + kTouch < t0) ++i;  // first interval not wholly before
    int j = i;
    while (j < size_ && items_[j].t0 <= t1 + kTouch) {    // merge every one it overlaps
      t0 = std::min(t0, items_[j].t0);
      t1 = std::max(t1, items_[j].t1);
      ++j;
    }
    if (j > i) {  // replace items [i, j) by the union
      items_[i] = {t0, t1};
      std::copy(items_.begin() + j, items_.begin() + size_, items_.begin() + i + 1);
      size_ -= j - i - 1;
      return;
    }
    if (size_ == kCapacity) {  // full: widen the nearest neighbour instead of inserting
      int k = i == size_ ? size_ - 1 : i;
      if (i > 0 && i < size_ && t0 - items_[i - 1].t1 < items_[i].t0 - t1) k = i - 1;
      items_[k] = {std::min(t0, items_[k].t0), std::max(t1, items_[k].t1)};
      return;
    }
    std::copy_backward(items_.begin() + i, items_.begin() + size_, items_.begin() + size_ + 1);
    items_[i] = {t0, t1};
    ++size_;
  }

 private:
  static constexpr int kCapacity = 48;
  static constexpr float kTouch = 1e-6f;
  std::array<Interval, kCapacity> items_;
  int size_ = 0;
};

// Clips [t0, t1] to a + b t >= 0.
inline bool clipLinear(float a, float b, float& t0, float& t1) {
  if (b == 0.0f) return a >= 0.0f;
  float t = -a / b;
  if (b > 0.0f) t0 = std::max(t0, t);
  else t1 = std::min(t1, t);
  return t0 <= t1;
}

enum class March { kDone, kBlocked };

// Marches [ta, tb] of the view-space segment q0 -> q1 through one image; appends the hidden
// stretches to `hidden` (in t) or returns kBlocked at a sure crossing.
March march(const DepthImage& img, const glm::vec3& q0, const glm::vec3& q1, float ta, float tb, float bias,
            IntervalList& hidden) {
  // 1. Frustum clip (each constraint is linear in t since view space is affine in t).
  const glm::vec3 d = q1 - q0;
  const glm::vec2 lo = img.tanLo, hi = img.tanHi;
  if (!clipLinear(q0.z - img.zNear, d.z, ta, tb)) return March::kDone;
  if (!clipLinear(q0.x - lo.x * q0.z, d.x - lo.x * d.z, ta, tb)) return March::kDone;
  if (!clipLinear(hi.x * q0.z - q0.x, hi.x * d.z - d.x, ta, tb)) return March::kDone;
  if (!clipLinear(q0.y - lo.y * q0.z, d.y - lo.y * d.z, ta, tb)) return March::kDone;
  if (!clipLinear(hi.y * q0.z - q0.y, hi.y * d.z - d.y, ta, tb)) return March::kDone;

  // 2. Image-space segment A -> B, s in [0, 1], along which 1/z is affine.
  const float r = static_cast<float>(img.resolution);
  const glm::vec2 scale = r / (hi - lo);
  const glm::vec3 pa = q0 + ta * d, pb = q0 + tb * d;
  const glm::vec2 a = (glm::vec2(pa) / pa.z - lo) * scale, b = (glm::vec2(pb) / pb.z - lo) * scale;
  const glm::vec2 ab = b - a;
  const float wa = 1.0f / pa.z, wb = 1.0f / pb.z, dw = wb - wa;
  const float k = 1.0f + bias;
  auto toT = [&](float s) {  // perspective-correct: screen-linear s to world-linear t
    float den = (1.0f - s) * wa + s * wb;
    return ta + (tb - ta) * (den > 0.0f ? s * wb / den : s);
  };
  auto hide = [&](float s0, float s1) { hidden.add(toT(s0), toT(s1)); };

  // The part of [s0, s1] inside the node's box [x0, x1] x [y0, y1] (image coordinates).
  const glm::bvec2 flat(std::abs(ab.x) < 1e-12f, std::abs(ab.y) < 1e-12f);
  const glm::vec2 inv(flat.x ? 0.0f : 1.0f / ab.x, flat.y ? 0.0f : 1.0f / ab.y);
  auto clipBox = [&](float x0, float x1, float y0, float y1, float& s0, float& s1) {
    for (int axis = 0; axis < 2; ++axis) {
      const float lo0 = axis == 0 ? x0 : y0, hi0 = axis == 0 ? x1 : y1;
      if (flat[axis]) {
        if (a[axis] < lo0 || a[axis] > hi0) return false;
        continue;
      }
      float e0 = (lo0 - a[axis]) * inv[axis], e1 = (hi0 - a[axis]) * inv[axis];
      if (e0 > e1) std::swap(e0, e1);
      s0 = std::max(s0, e0);
      s1 = std::min(s1, e1);
      if (s0 > s1) return false;
    }
    return true;
  };

  struct Node {
    int level, i, j;
    float s0, s1;
  };
  std::array<Node, 96> stack;
  int top = 0;
  {
    // Start at the coarsest level where the segment's box spans at most 2 x 2 nodes.
    float s0 = 0.0f, s1 = 1.0f;
    if (!clipBox(0.0f, r, 0.0f, r, s0, s1)) return March::kDone;
    glm::vec2 p0 = a + s0 * ab, p1 = a + s1 * ab;
    glm::vec2 lo2 = glm::clamp(glm::min(p0, p1), glm::vec2(0.0f), glm::vec2(r - 1e-3f));
    glm::vec2 hi2 = glm::clamp(glm::max(p0, p1), glm::vec2(0.0f), glm::vec2(r - 1e-3f));
    float extent = std::max(hi2.x - lo2.x, hi2.y - lo2.y);
    int level = 0;
    while (level + 1 < img.levelCount() && static_cast<float>(1 << level) < extent) ++level;
    const int size = 1 << level;
    const int i0 = static_cast<int>(lo2.x) >> level, i1 = static_cast<int>(hi2.x) >> level;
    const int j0 = static_cast<int>(lo2.y) >> level, j1 = static_cast<int>(hi2.y) >> level;
    for (int j = j1; j >= j0; --j)
      for (int i = i1; i >= i0; --i) {
        float c0 = s0, c1 = s1;
        float x0 = static_cast<float>(i * size), y0 = static_cast<float>(j * size);
        if (!clipBox(x0, std::min(x0 + size, r), y0, std::min(y0 + size, r), c0, c1)) continue;
        stack[top++] = {level, i, j, c0, c1};
      }
    // Nearest to A on top of the stack.
    for (int c = 1; c < top; ++c)
      for (int e = c; e > 0 && stack[e - 1].s0 < stack[e].s0; --e) std::swap(stack[e - 1], stack[e]);
  }
  while (top > 0) {
    Node n = stack[--top];
    const float w0 = wa + n.s0 * dw, w1 = wa + n.s1 * dw;
    const DepthImage::Texel* texel = n.level == 0 ? &img.texel(n.i, n.j) : nullptr;
    const DepthImage::Node* node = n.level > 0 ? &img.node(n.level, n.i, n.j) : nullptr;
    const DepthImage::Range range = texel ? DepthImage::texelRange(*texel) : node->range;
    // 2a. Wholly in front of everything in the node: nothing here can block or hide it.
    if (std::min(w0, w1) >= range.maxW) continue;
    // 2b. Wholly behind everything: hidden, and no crossing can happen inside.
    if (k * std::max(w0, w1) < range.minW) {
      hide(n.s0, n.s1);
      continue;
    }
    if (n.level > 0) {
      // 2c. A planar node: g = k w_ray - w_plane is affine in s; beyond +-deviation the answer
      // is certain for every texel, only the band around the crossing needs the children.
      const DepthImage::NodePlane& pl = node->plane;
      if (pl.deviation >= 0.0f) {
        const float half = 0.5f * static_cast<float>(1 << n.level);
        const float xc = n.i * 2.0f * half + half, yc = n.j * 2.0f * half + half;
        auto g = [&](float s) {
          glm::vec2 p = a + s * ab;
          return k * (wa + s * dw) - (pl.w + pl.gx * (p.x - xc) + pl.gy * (p.y - yc));
        };
        const float g0 = g(n.s0), g1 = g(n.s1), dev = pl.deviation;
        if (std::min(g0, g1) >= dev) continue;
        if (std::max(g0, g1) < -dev) {
          hide(n.s0, n.s1);
          continue;
        }
        // Narrow to the band |g| <= dev (g is monotone in s); hide the certain part behind.
        if (g0 != g1) {
          const float sHi = n.s0 + (n.s1 - n.s0) * ((g0 - dev) / (g0 - g1));   // g = dev
          const float sLo = n.s0 + (n.s1 - n.s0) * ((g0 + dev) / (g0 - g1));   // g = -dev
          float b0 = std::max(n.s0, std::min(sHi, sLo)), b1 = std::min(n.s1, std::max(sHi, sLo));
          if (g0 < -dev && b0 > n.s0) hide(n.s0, b0);
          if (g1 < -dev && b1 < n.s1) hide(b1, n.s1);
          n.s0 = b0;
          n.s1 = b1;
          if (n.s0 > n.s1) continue;
        }
      }
    }
    if (n.level == 0) {
      // 3. The texel's plane along the segment: g = k w_ray - w_surface, affine in s.
      const DepthImage::Texel& t = *texel;
      if (!(t.flags & DepthImage::kSurface)) continue;
      auto g = [&](float s) {
        glm::vec2 p = a + s * ab;
        float ws = t.w + t.gx * (p.x - (n.i + 0.5f)) + t.gy * (p.y - (n.j + 0.5f));
        return k * (wa + s * dw) - ws;
      };
      const float g0 = g(n.s0), g1 = g(n.s1);
      if (g0 >= 0.0f && g1 >= 0.0f) continue;
      if (g0 < 0.0f && g1 < 0.0f) {
        hide(n.s0, n.s1);
        continue;
      }
      const float sc = n.s0 + (n.s1 - n.s0) * (g0 / (g0 - g1));
      if ((t.flags & DepthImage::kInterior) && sc > n.s0 && sc < n.s1) return March::kBlocked;
      if (g0 < 0.0f) hide(n.s0, sc);
      else hide(sc, n.s1);
      continue;
    }
    // 2d. Children, nearest to A first (pushed in reverse).
    const int cl = n.level - 1;
    const float size = static_cast<float>(1 << cl);
    const int csize = img.levelSize(cl);
    std::array<Node, 4> kids;
    int count = 0;
    for (int c = 0; c < 4; ++c) {
      int ci = 2 * n.i + (c & 1), cj = 2 * n.j + (c >> 1);
      if (ci >= csize || cj >= csize) continue;
      float s0 = n.s0, s1 = n.s1;
      float x0 = ci * size, y0 = cj * size;
      if (!clipBox(x0, std::min(x0 + size, r), y0, std::min(y0 + size, r), s0, s1)) continue;
      kids[count++] = {cl, ci, cj, s0, s1};
    }
    for (int c = 1; c < count; ++c)  // insertion sort, descending s0
      for (int e = c; e > 0 && kids[e - 1].s0 < kids[e].s0; --e) std::swap(kids[e - 1], kids[e]);
    PENUMBRA_CHECK(top + count <= static_cast<int>(stack.size()), "image tracer: stack overflow");
    for (int c = 0; c < count; ++c) stack[top++] = kids[c];
  }
  return March::kDone;
}

}  // namespace

ImageTracer::ImageTracer(std::vector<DepthImage> images, ImageTracerSettings settings)
    : images_(std::move(images)), settings_(settings) {
  PENUMBRA_CHECK(!images_.empty(), "image tracer: need at least one depth image");
  // One group per viewpoint: consecutive images of one `group` (buildDepthImages' order).
  for (size_t i = 0; i < images_.size(); ++i)
    if (i == 0 || images_[i].group != images_[i - 1].group) groups_.push_back(static_cast<int>(i));
  groups_.push_back(static_cast<int>(images_.size()));
  PENUMBRA_CHECK(groups_.size() - 1 <= 64, "image tracer: need 1 to 64 viewpoints");
}

bool ImageTracer::occluded(const glm::vec3& origin, const glm::vec3& lightPoint) const {
  const glm::vec3 end = origin + EmbreeScene::kSegmentEnd * (lightPoint - origin);
  // Nearest viewpoint first: it sees the segment almost end-on (few texels) and almost as the
  // light point does, so it usually settles the ray alone.
  std::array<int, 64> order;
  std::array<float, 64> dist;
  const int m = static_cast<int>(groups_.size()) - 1;
  for (int i = 0; i < m; ++i) {
    order[i] = i;
    glm::vec3 d = images_[groups_[i]].viewpoint - lightPoint;
    dist[i] = glm::dot(d, d);
  }
  std::sort(order.begin(), order.begin() + m, [&](int x, int y) { return dist[x] < dist[y] || (dist[x] == dist[y] && x < y); });

  IntervalList unresolved, next;
  unresolved.add(0.0f, 1.0f);
  for (int oi = 0; oi < m; ++oi) {
    // The viewpoint's images split its directions: each marches the stretches in its window
    // (a face's window overlaps its neighbours' by two texels at most: marched twice, the
    // union of what each hides stays hidden).
    next.clear();
    for (int i = groups_[order[oi]]; i < groups_[order[oi] + 1]; ++i) {
      const DepthImage& img = images_[i];
      if (img.empty) continue;  // sees nothing: every stretch in its window is unblocked
      const glm::vec3 q0 = img.toView(origin), q1 = img.toView(end);
      for (int u = 0; u < unresolved.size(); ++u)
        if (march(img, q0, q1, unresolved[u].t0, unresolved[u].t1, settings_.relativeBias, next) == March::kBlocked)
          return true;
    }
    if (next.empty()) return false;
    unresolved = next;
  }
  return true;
}

}  // namespace penumbra::raytrace
