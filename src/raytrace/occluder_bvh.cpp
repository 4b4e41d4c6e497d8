// OccluderBvh: a median-split build and a depth-first shaft search with an explicit stack.
#include "raytrace/occluder_bvh.h"

#include <algorithm>
#include <limits>
#include <utility>

#include <tbb/parallel_invoke.h>

namespace penumbra::raytrace {

OccluderBvh::OccluderBvh(std::vector<Triangle> tris) {
  if (tris.empty()) return;
  std::vector<BuildItem> items;
  items.reserve(tris.size());
  for (uint32_t t = 0; t < tris.size(); ++t) items.push_back({(tris[t].v[0] + tris[t].v[1] + tris[t].v[2]) / 3.0f, t});
  nodes_ = build(tris, items, 0, static_cast<uint32_t>(tris.size()));
  tris_.reserve(tris.size());
  for (const BuildItem& item : items) tris_.push_back(tris[item.triangle]);
}

namespace {

// The longest axis of the centroids' bounds over items [first, first + count), or -1 when they
// all coincide.
template <typename Item>
int splitAxis(const std::vector<Item>& items, uint32_t first, uint32_t count) {
  glm::vec3 lo(std::numeric_limits<float>::infinity()), hi(-std::numeric_limits<float>::infinity());
  for (uint32_t k = first; k < first + count; ++k) {
    lo = glm::min(lo, items[k].centroid);
    hi = glm::max(hi, items[k].centroid);
  }
  const glm::vec3 e = hi - lo;
  if (!(std::max({e.x, e.y, e.z}) > 0.0f)) return -1;
  return e.x >= e.y && e.x >= e.z ? 0 : (e.y >= e.z ? 1 : 2);
}

// Subtrees above this many triangles build their two halves in parallel.
constexpr uint32_t kParallelTriangles = 16384;

}  // namespace

std::vector<OccluderBvh::Node> OccluderBvh::build(const std::vector<Triangle>& tris, std::vector<BuildItem>& items,
                                                  uint32_t first, uint32_t count) {
  std::vector<Node> out;
  const int axis = count > static_cast<uint32_t>(kLeafSize) ? splitAxis(items, first, count) : -1;
  if (axis < 0 || count <= kParallelTriangles) {
    out.reserve(2 * count / kLeafSize + 1);
    buildInto(tris, items, first, count, out);
    return out;
  }
  // Halves at the median centroid along the axis, each half's subtree built on its own, then
  // laid out depth first after this node (the children's indices moved by their offsets).
  const uint32_t half = count / 2;
  std::nth_element(items.begin() + first, items.begin() + first + half, items.begin() + first + count,
                   [axis](const BuildItem& p, const BuildItem& q) { return p.centroid[axis] < q.centroid[axis]; });
  std::vector<Node> left, right;
  tbb::parallel_invoke([&] { left = build(tris, items, first, half); },
                       [&] { right = build(tris, items, first + half, count - half); });
  out.reserve(1 + left.size() + right.size());
  out.push_back({});
  for (auto [part, offset] : {std::pair{&left, 1u}, std::pair{&right, static_cast<uint32_t>(1 + left.size())}})
    for (Node n : *part) {
      if (n.count == 0) n.right += offset;
      out.push_back(n);
    }
  Node& node = out[0];
  node.right = static_cast<uint32_t>(1 + left.size());
  node.lo = glm::min(out[1].lo, out[node.right].lo);
  node.hi = glm::max(out[1].hi, out[node.right].hi);
  return out;
}

void OccluderBvh::buildInto(const std::vector<Triangle>& tris, std::vector<BuildItem>& items, uint32_t first,
                            uint32_t count, std::vector<Node>& out) {
  const uint32_t self = static_cast<uint32_t>(out.size());
  out.push_back({});
  const int axis = count > static_cast<uint32_t>(kLeafSize) ? splitAxis(items, first, count) : -1;
  if (axis < 0) {
    Node& leaf = out[self];
    leaf.first = first;
    leaf.count = count;
    leaf.lo = glm::dvec3(std::numeric_limits<double>::infinity());
    leaf.hi = glm::dvec3(-std::numeric_limits<double>::infinity());
    for (uint32_t k = first; k < first + count; ++k)
      for (const glm::vec3& v : tris[items[k].triangle].v) {
        leaf.lo = glm::min(leaf.lo, glm::dvec3(v));
        leaf.hi = glm::max(leaf.hi, glm::dvec3(v));
      }
    return;
  }
  // Halves at the median centroid along the longest axis of the centroids' bounds (the items,
  // centroid and triangle together, partitioned in place); the boxes come bottom-up, each the
  // union of its children's.
  const uint32_t half = count / 2;
  std::nth_element(items.begin() + first, items.begin() + first + half, items.begin() + first + count,
                   [axis](const BuildItem& p, const BuildItem& q) { return p.centroid[axis] < q.centroid[axis]; });
  buildInto(tris, items, first, half, out);
  const uint32_t right = static_cast<uint32_t>(out.size());
  buildInto(tris, items, first + half, count - half, out);
  Node& node = out[self];
  node.right = right;
  node.lo = glm::min(out[self + 1].lo, out[right].lo);
  node.hi = glm::max(out[self + 1].hi, out[right].hi);
}

template <typename Visit>
void OccluderBvh::search(const Shaft& shaft, const Visit& visit) const {
  if (nodes_.empty()) return;
  uint32_t stack[128];
  int top = 0;
  stack[top++] = 0;
  while (top > 0) {
    const Node& node = nodes_[stack[--top]];
    if (!shaft.mayMeetBox(node.lo, node.hi)) continue;
    if (node.count > 0) {
      for (uint32_t t = node.first; t < node.first + node.count; ++t)
        if (shaft.mayMeetTriangle(tris_[t].v[0], tris_[t].v[1], tris_[t].v[2]) && !visit(t)) return;
      continue;
    }
    // Median splits halve the count: depth <= log2(triangles) + 1, far inside the stack.
    stack[top++] = node.right;
    stack[top++] = static_cast<uint32_t>(&node - nodes_.data()) + 1;
  }
}

size_t OccluderBvh::candidates(const Shaft& shaft, size_t limit, std::vector<uint32_t>& out) const {
  out.clear();
  search(shaft, [&](uint32_t t) {
    out.push_back(t);
    return out.size() <= limit;
  });
  return out.size();
}

bool OccluderBvh::empty(const Shaft& shaft) const {
  bool any = false;
  search(shaft, [&](uint32_t) {
    any = true;
    return false;
  });
  return !any;
}

}  // namespace penumbra::raytrace
