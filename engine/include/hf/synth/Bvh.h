#pragma once
// A bounding volume hierarchy over primitives (triangles), built by binned surface
// area heuristic (Wald 2007): at every node the primitive centroids are sorted into
// 16 bins per axis and the split with the lowest SAH cost is taken. Nodes are 32 bytes,
// stored depth-first in one array; the children of an inner node are adjacent. The
// build is sequential and fully deterministic.

#include <Eigen/Geometry>
#include <cstdint>
#include <span>
#include <vector>

namespace hf::synth {

struct BvhNode {
  float lo[3];              ///< bounds minimum, metres
  std::uint32_t leftFirst;  ///< inner: index of the left child (right = left + 1); leaf: first entry of order
  float hi[3];              ///< bounds maximum, metres
  std::uint32_t count;      ///< primitives in a leaf; 0 for an inner node

  bool isLeaf() const { return count != 0; }
};
static_assert(sizeof(BvhNode) == 32, "BvhNode must be 32 bytes");

/// Deeper nodes become leaves, so traversal stacks of 64 entries always suffice.
inline constexpr int kMaxBvhDepth = 60;

struct BvhOptions {
  int maxLeafSize = 4;  ///< leaves hold at most this many primitives unless they cannot be split
  int bins = 16;        ///< SAH bins per axis
  float traversalCost = 1.0f;     ///< cost of visiting a node, relative to one primitive test
};

class Bvh {
 public:
  Bvh() = default;
  /// Builds over primitives given by their bounds (metres). An empty span gives an empty BVH.
  static Bvh build(std::span<const Eigen::AlignedBox3f> primitiveBounds, const BvhOptions& options = {});

  const std::vector<BvhNode>& nodes() const { return nodes_; }
  /// Primitive indices in leaf order: leaf n holds order()[leftFirst, leftFirst + count).
  const std::vector<std::uint32_t>& order() const { return order_; }
  bool empty() const { return nodes_.empty(); }
  /// Longest root-to-leaf path (1 for a single leaf).
  int depth() const { return depth_; }
  /// The SAH cost of the tree relative to the root area (for tests and benchmarks).
  double sahCost(const BvhOptions& options = {}) const;

 private:
  std::vector<BvhNode> nodes_;
  std::vector<std::uint32_t> order_;
  int depth_ = 0;
};

}  // namespace hf::synth
