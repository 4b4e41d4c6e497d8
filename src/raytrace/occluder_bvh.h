// OccluderBvh: the scene's triangles in a bounding-volume hierarchy for region queries: which
// triangles may meet a shaft (Embree answers rays; this answers "can anything block here?").
#pragma once
#include <cstdint>
#include <vector>

#include "raytrace/shaft.h"

namespace penumbra::raytrace {

class OccluderBvh {
 public:
  struct Triangle {
    glm::vec3 v[3];  // world space, metres
  };
  // The triangles in a binary tree of boxes split at the median centroid of the longest axis,
  // at most kLeafSize triangles per leaf (about 0.3 us per triangle on the CI machine).
  // (EmbreeScene::occluders() builds one from its meshes.)
  explicit OccluderBvh(std::vector<Triangle> triangles);

  size_t triangleCount() const { return tris_.size(); }

  // The triangles that may meet the shaft (Shaft::mayMeetTriangle), in tree order, into `out`
  // (cleared first); the search stops once more than `limit` are found. Returns how many were
  // found: at most limit + 1, 0 only when no triangle can block a segment inside the shaft.
  size_t candidates(const Shaft& shaft, size_t limit, std::vector<uint32_t>& out) const;
  // candidates() == 0, without the list.
  bool empty(const Shaft& shaft) const;

  const Triangle& triangle(uint32_t i) const { return tris_[i]; }

  static constexpr int kLeafSize = 4;

 private:
  struct Node {
    glm::dvec3 lo, hi;
    uint32_t first = 0, count = 0;  // leaf: tris_[first, first + count); inner: count = 0
    uint32_t right = 0;             // inner: the right child (the left one follows the node)
  };
  template <typename Visit>
  void search(const Shaft& shaft, const Visit& visit) const;
  struct BuildItem {
    glm::vec3 centroid;
    uint32_t triangle;
  };
  // The subtree over items [first, first + count), its nodes depth first from index 0 (halves
  // of large subtrees in parallel, then buildInto).
  static std::vector<Node> build(const std::vector<Triangle>& tris, std::vector<BuildItem>& items, uint32_t first,
                                 uint32_t count);
  static void buildInto(const std::vector<Triangle>& tris, std::vector<BuildItem>& items, uint32_t first,
                        uint32_t count, std::vector<Node>& out);

  std::vector<Triangle> tris_;
  std::vector<Node> nodes_;
};

}  // namespace penumbra::raytrace
