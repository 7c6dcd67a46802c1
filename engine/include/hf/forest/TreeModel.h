#pragma once
// The trained tree as flat arrays (host: Tree, GPU: DeviceTree, kernels: TreeView).
//
// Nodes are stored breadth first; node 0 is the root (depth 1). A split node has
// children `left` and `left + 1`; a leaf has left = -1. Every node that carries
// statistics (all nodes with trainAllDepths, otherwise the leaves) has a statistics
// index s >= 0 into:
//
//   classCounts      [statisticsCount, classCount]  training samples per class (class 0 = background)
//   voteBegin        [statisticsCount + 1]          voteBin/voteCount of s are [voteBegin[s], voteBegin[s+1])
//   voteBin          [voteEntries]                  linear bin ix + n·(iy + n·iz) of the voting cube
//   voteCount        [voteEntries]                  object samples whose offset fell in that bin (> 0)
//   orientationBegin [statisticsCount + 1]          as voteBegin, for the orientation histogram
//   orientationBin   [orientationEntries]           linear bin ix + m·(iy + m·iz) of (qx, qy, qz)
//   orientationCount [orientationEntries]           object samples in that bin (> 0)
//
// The voting cube (thesis §5.1) has n×n×n bins (default 8) over an axis-aligned cube of
// edge `size` metres (default 1) centred on the pixel's 3D point, in the camera frame;
// a sample votes with its offset = object centre − pixel point (metres). Offsets
// outside the cube are not stored. The orientation histogram has m×m×m bins (default
// 11) over qx, qy, qz ∈ [-1, 1] of the object's rotation T_camera_object as a unit
// quaternion with qw >= 0 (qw = sqrt(1 − qx² − qy² − qz²)). Bins within each node's
// range are in ascending order.

#include <cstdint>
#include <string>
#include <vector>

#include "hf/core/Device.h"
#include "hf/core/DeviceBuffer.h"
#include "hf/core/HostDevice.h"
#include "hf/forest/Feature.h"
#include "hf/forest/TrainingParameters.h"

namespace hf::forest {

/// One node; 36 bytes.
struct TreeNode {
  Feature feature;            ///< the split feature (split nodes only)
  float threshold = 0.0f;     ///< θ <= threshold → left
  std::int32_t left = -1;     ///< left child index; right = left + 1; -1 = leaf
  std::int32_t depth = 1;     ///< root = 1
  std::int32_t statistics = -1;  ///< index into the statistics arrays; -1 = none

  HF_HD_INLINE bool isLeaf() const { return left < 0; }
  friend bool operator==(const TreeNode&, const TreeNode&) = default;
};

/// Voting-cube bin of an offset (metres) or -1 when outside the cube.
HF_HD_INLINE int voteBinOf(const VoteCubeGeometry& cube, float ox, float oy, float oz) {
  const float n = float(cube.bins);
  const float fx = exact::mul(exact::add(exact::div(ox, cube.size), 0.5f), n);
  const float fy = exact::mul(exact::add(exact::div(oy, cube.size), 0.5f), n);
  const float fz = exact::mul(exact::add(exact::div(oz, cube.size), 0.5f), n);
  if (!(fx >= 0.0f && fy >= 0.0f && fz >= 0.0f && fx < n && fy < n && fz < n)) return -1;
  return int(fx) + cube.bins * (int(fy) + cube.bins * int(fz));
}
/// Centre (metres, relative to the pixel's point) of voting-cube bin `bin`.
HF_HD_INLINE void voteBinCentre(const VoteCubeGeometry& cube, int bin, float& ox, float& oy, float& oz) {
  const int n = cube.bins;
  const int ix = bin % n, iy = (bin / n) % n, iz = bin / (n * n);
  const float step = cube.size / float(n);
  ox = (float(ix) + 0.5f) * step - 0.5f * cube.size;
  oy = (float(iy) + 0.5f) * step - 0.5f * cube.size;
  oz = (float(iz) + 0.5f) * step - 0.5f * cube.size;
}
/// Orientation bin of a unit quaternion with qw >= 0 (components clamped to [-1, 1]).
HF_HD_INLINE int orientationBinOf(const OrientationGeometry& geometry, float qx, float qy, float qz) {
  const int m = geometry.bins;
  auto index = [m](float q) {
    const int i = int(exact::mul(exact::mul(exact::add(q, 1.0f), 0.5f), float(m)));
    return i < 0 ? 0 : (i >= m ? m - 1 : i);
  };
  return index(qx) + m * (index(qy) + m * index(qz));
}
/// Centre (qx, qy, qz) of an orientation bin; qw = sqrt(max(0, 1 − |q|²)) (renormalise).
HF_HD_INLINE void orientationBinCentre(const OrientationGeometry& geometry, int bin, float& qx, float& qy, float& qz) {
  const int m = geometry.bins;
  const int ix = bin % m, iy = (bin / m) % m, iz = bin / (m * m);
  qx = (float(ix) + 0.5f) * 2.0f / float(m) - 1.0f;
  qy = (float(iy) + 0.5f) * 2.0f / float(m) - 1.0f;
  qz = (float(iz) + 0.5f) * 2.0f / float(m) - 1.0f;
}

/// Raw pointers of a tree for kernels (host or device memory, per the owner).
struct TreeView {
  const TreeNode* nodes = nullptr;             ///< [nodeCount]
  const std::uint32_t* classCounts = nullptr;  ///< [statisticsCount, classCount]
  const std::uint32_t* voteBegin = nullptr;    ///< [statisticsCount + 1]
  const std::uint32_t* voteBin = nullptr;      ///< [voteEntries]
  const std::uint32_t* voteCount = nullptr;    ///< [voteEntries]
  const std::uint32_t* orientationBegin = nullptr;  ///< [statisticsCount + 1]
  const std::uint32_t* orientationBin = nullptr;    ///< [orientationEntries]
  const std::uint32_t* orientationCount = nullptr;  ///< [orientationEntries]
  int nodeCount = 0;
  int statisticsCount = 0;
  int classCount = 0;
  VoteCubeGeometry voteCube;
  OrientationGeometry orientation;
};

/// The node reached by pixel (x, y) of depth `depth` (metres > 0): descends from the root
/// while the node splits and its depth is below `maxDepth` (root = 1; pass a large value
/// for the leaves). With trainAllDepths every node reached has statistics.
HF_HD_INLINE int traverse(const TreeView& tree, const FeatureImagesView& images, int x, int y, float depth,
                          int maxDepth) {
  int node = 0;
  while (true) {
    const TreeNode& n = tree.nodes[node];
    if (n.isLeaf() || n.depth >= maxDepth) return node;
    node = goesLeft(featureResponse(images, n.feature, x, y, depth), n.threshold) ? n.left : n.left + 1;
  }
}

/// One trained tree on the host (value type).
struct Tree {
  TrainingParameters parameters;  ///< what it was trained with (also voting-cube and orientation geometry)
  int index = 0;                  ///< its number n in tree-<n>.json.gz
  int classCount = 0;             ///< classes 0 .. classCount-1 (0 = background)
  std::vector<TreeNode> nodes;
  std::vector<std::uint32_t> classCounts;
  std::vector<std::uint32_t> voteBegin{0}, voteBin, voteCount;
  std::vector<std::uint32_t> orientationBegin{0}, orientationBin, orientationCount;

  int nodeCount() const { return int(nodes.size()); }
  int statisticsCount() const { return int(voteBegin.size()) - 1; }
  /// Deepest node depth (root = 1).
  int depth() const;
  /// Host pointers for CPU code.
  TreeView view() const;
  /// Throws hf::Error (starting with `context`) unless the arrays are consistent:
  /// children in range and after their parent, statistics indices, bins in range.
  void validate(const std::string& context) const;

  friend bool operator==(const Tree&, const Tree&) = default;
};

/// A tree in GPU memory (move-only).
class DeviceTree {
 public:
  DeviceTree() = default;
  /// Copies a tree to a CUDA device.
  static DeviceTree upload(const Tree& tree, const Device& device);
  /// Device pointers for kernels.
  TreeView view() const;

 private:
  TreeView meta_;
  DeviceBuffer<TreeNode> nodes_;
  DeviceBuffer<std::uint32_t> classCounts_, voteBegin_, voteBin_, voteCount_;
  DeviceBuffer<std::uint32_t> orientationBegin_, orientationBin_, orientationCount_;
};

}  // namespace hf::forest
