#include "hf/synth/Bvh.h"

#include <algorithm>
#include <array>
#include <limits>

#include "hf/core/Error.h"

namespace hf::synth {
namespace {

float halfArea(const Eigen::AlignedBox3f& box) {
  if (box.isEmpty()) return 0.0f;
  const Eigen::Vector3f d = box.sizes();
  return d.x() * d.y() + d.y() * d.z() + d.z() * d.x();
}

void setBounds(BvhNode& node, const Eigen::AlignedBox3f& box) {
  for (int k = 0; k < 3; ++k) {
    node.lo[k] = box.min()[k];
    node.hi[k] = box.max()[k];
  }
}

Eigen::AlignedBox3f boundsOf(const BvhNode& node) {
  return Eigen::AlignedBox3f(Eigen::Vector3f(node.lo[0], node.lo[1], node.lo[2]),
                             Eigen::Vector3f(node.hi[0], node.hi[1], node.hi[2]));
}

struct Split {
  int axis = -1;
  int bin = 0;  // primitives in bins below this one go left
  float cost = std::numeric_limits<float>::max();
};

}  // namespace

Bvh Bvh::build(std::span<const Eigen::AlignedBox3f> primitiveBounds, const BvhOptions& options) {
  HF_REQUIRE(options.maxLeafSize >= 1 && options.bins >= 2 && options.bins <= 64,
             "Bvh: maxLeafSize must be >= 1 and bins in [2, 64]");
  Bvh bvh;
  const std::size_t n = primitiveBounds.size();
  if (n == 0) return bvh;
  HF_REQUIRE(n < std::size_t(std::numeric_limits<std::uint32_t>::max()), "Bvh: too many primitives");

  std::vector<Eigen::Vector3f> centroids(n);
  for (std::size_t i = 0; i < n; ++i) centroids[i] = primitiveBounds[i].center();
  bvh.order_.resize(n);
  for (std::size_t i = 0; i < n; ++i) bvh.order_[i] = std::uint32_t(i);
  bvh.nodes_.reserve(2 * n);
  bvh.nodes_.push_back(BvhNode{{0, 0, 0}, 0, {0, 0, 0}, std::uint32_t(n)});

  struct Task {
    std::uint32_t node;
    int depth;
  };
  std::vector<Task> stack{{0, 1}};
  const int bins = options.bins;
  std::vector<Eigen::AlignedBox3f> binBounds(static_cast<std::size_t>(bins));
  std::vector<std::uint32_t> binCounts(static_cast<std::size_t>(bins));
  std::vector<float> rightCost(static_cast<std::size_t>(bins));

  while (!stack.empty()) {
    const Task task = stack.back();
    stack.pop_back();
    BvhNode& node = bvh.nodes_[task.node];
    bvh.depth_ = std::max(bvh.depth_, task.depth);
    const std::uint32_t first = node.leftFirst, count = node.count;
    Eigen::AlignedBox3f box, centroidBox;
    for (std::uint32_t i = first; i < first + count; ++i) {
      box.extend(primitiveBounds[bvh.order_[i]]);
      centroidBox.extend(centroids[bvh.order_[i]]);
    }
    setBounds(node, box);
    if (count <= std::uint32_t(options.maxLeafSize) || task.depth >= kMaxBvhDepth) continue;

    Split best;
    for (int axis = 0; axis < 3; ++axis) {
      const float lo = centroidBox.min()[axis], extent = centroidBox.max()[axis] - lo;
      if (!(extent > 0.0f)) continue;
      const float scale = float(bins) / extent;
      std::fill(binCounts.begin(), binCounts.end(), 0u);
      for (auto& b : binBounds) b.setEmpty();
      for (std::uint32_t i = first; i < first + count; ++i) {
        const std::uint32_t p = bvh.order_[i];
        const int bin = std::min(bins - 1, int((centroids[p][axis] - lo) * scale));
        ++binCounts[std::size_t(bin)];
        binBounds[std::size_t(bin)].extend(primitiveBounds[p]);
      }
      // Sweep from the right, then from the left: the cost of splitting after bin b.
      Eigen::AlignedBox3f right;
      std::uint32_t rightCount = 0;
      for (int b = bins - 1; b > 0; --b) {
        right.extend(binBounds[std::size_t(b)]);
        rightCount += binCounts[std::size_t(b)];
        rightCost[std::size_t(b)] = float(rightCount) * halfArea(right);
      }
      Eigen::AlignedBox3f left;
      std::uint32_t leftCount = 0;
      for (int b = 0; b < bins - 1; ++b) {
        left.extend(binBounds[std::size_t(b)]);
        leftCount += binCounts[std::size_t(b)];
        if (leftCount == 0 || leftCount == count) continue;
        const float cost = float(leftCount) * halfArea(left) + rightCost[std::size_t(b + 1)];
        if (cost < best.cost) best = Split{axis, b + 1, cost};
      }
    }

    const float leafCost = float(count) * halfArea(box);
    const float splitCost = options.traversalCost * halfArea(box) + (best.axis >= 0 ? best.cost : leafCost);
    // Small nodes become leaves when splitting does not pay; big ones are always split.
    const bool mustSplit = count > 4u * std::uint32_t(options.maxLeafSize);
    if (best.axis < 0 && !mustSplit) continue;
    if (best.axis >= 0 && splitCost >= leafCost && !mustSplit) continue;

    std::uint32_t middle;
    if (best.axis >= 0) {
      auto* begin = bvh.order_.data() + first;
      const float lo = centroidBox.min()[best.axis];
      const float scale = float(bins) / (centroidBox.max()[best.axis] - lo);
      // The same binning expression as above, so every primitive lands on its bin's side.
      auto* split = std::stable_partition(begin, begin + count, [&](std::uint32_t p) {
        return std::min(bins - 1, int((centroids[p][best.axis] - lo) * scale)) < best.bin;
      });
      middle = std::uint32_t(split - bvh.order_.data());
    } else {
      middle = first + count / 2;  // coincident centroids: any halving will do
    }
    if (middle == first || middle == first + count) middle = first + count / 2;

    const std::uint32_t leftIndex = std::uint32_t(bvh.nodes_.size());
    bvh.nodes_.push_back(BvhNode{{0, 0, 0}, first, {0, 0, 0}, middle - first});
    bvh.nodes_.push_back(BvhNode{{0, 0, 0}, middle, {0, 0, 0}, first + count - middle});
    BvhNode& parent = bvh.nodes_[task.node];  // push_back may have moved it
    parent.leftFirst = leftIndex;
    parent.count = 0;
    stack.push_back({leftIndex + 1, task.depth + 1});
    stack.push_back({leftIndex, task.depth + 1});
  }
  bvh.nodes_.shrink_to_fit();
  return bvh;
}

double Bvh::sahCost(const BvhOptions& options) const {
  if (nodes_.empty()) return 0.0;
  const double rootArea = std::max(1e-30, double(halfArea(boundsOf(nodes_[0]))));
  double cost = 0.0;
  for (const BvhNode& node : nodes_) {
    const double area = double(halfArea(boundsOf(node))) / rootArea;
    cost += node.isLeaf() ? area * double(node.count) : area * double(options.traversalCost);
  }
  return cost;
}

}  // namespace hf::synth
