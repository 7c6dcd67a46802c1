#pragma once
// Hand-made trees and frames for detection tests: trees whose leaves vote with known
// offsets, classes and orientations, and depth images with flat patches.

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "hf/core/Image.h"
#include "hf/core/Intrinsics.h"
#include "hf/core/PixelTypes.h"
#include "hf/core/Random.h"
#include "hf/forest/TreeModel.h"

namespace hf::detect::test {

struct LeafSpec {
  std::vector<std::uint32_t> classCounts;  ///< per class, class 0 = background
  Eigen::Vector3f offset = Eigen::Vector3f::Zero();  ///< the one voting bin's offset (metres)
  std::uint32_t voteCount = 100;
  float qx = 0.0f, qy = 0.0f, qz = 0.0f;  ///< the one orientation bin's quaternion (qw >= 0)
};

/// Appends statistics for a leaf spec; returns the statistics index.
inline int addStatistics(forest::Tree& tree, const LeafSpec& leaf) {
  const int s = tree.statisticsCount();
  for (int c = 0; c < tree.classCount; ++c)
    tree.classCounts.push_back(c < int(leaf.classCounts.size()) ? leaf.classCounts[std::size_t(c)] : 0);
  const int bin = forest::voteBinOf(tree.parameters.voteCube, leaf.offset.x(), leaf.offset.y(), leaf.offset.z());
  if (bin >= 0 && leaf.voteCount > 0) {
    tree.voteBin.push_back(std::uint32_t(bin));
    tree.voteCount.push_back(leaf.voteCount);
  }
  tree.voteBegin.push_back(std::uint32_t(tree.voteBin.size()));
  tree.orientationBin.push_back(std::uint32_t(forest::orientationBinOf(tree.parameters.orientation, leaf.qx, leaf.qy, leaf.qz)));
  tree.orientationCount.push_back(10);
  tree.orientationBegin.push_back(std::uint32_t(tree.orientationBin.size()));
  return s;
}

/// A tree that is a single leaf (depth 1).
inline forest::Tree leafTree(const LeafSpec& leaf, int classCount = 2, int index = 0) {
  forest::Tree tree;
  tree.index = index;
  tree.classCount = classCount;
  tree.parameters.maxDepth = 1;
  forest::TreeNode root;
  root.depth = 1;
  root.statistics = addStatistics(tree, leaf);
  tree.nodes.push_back(root);
  return tree;
}

/// Root (statistics `root`, trained with all depths) whose depth feature compares the
/// pixel with itself (θ = 0): every pixel goes to `left` when 0 <= threshold, else `right`.
inline forest::Tree splitTree(const LeafSpec& root, const LeafSpec& left, const LeafSpec& right, float threshold,
                              int classCount = 4) {
  forest::Tree tree;
  tree.classCount = classCount;
  tree.parameters.maxDepth = 2;
  tree.parameters.trainAllDepths = true;
  forest::TreeNode r;
  r.depth = 1;
  r.left = 1;
  r.threshold = threshold;
  r.feature.type = forest::FeatureType::Depth;
  r.statistics = addStatistics(tree, root);
  tree.nodes.push_back(r);
  forest::TreeNode a, b;
  a.depth = b.depth = 2;
  a.statistics = addStatistics(tree, left);
  b.statistics = addStatistics(tree, right);
  tree.nodes.push_back(a);
  tree.nodes.push_back(b);
  return tree;
}

struct Patch {
  int x0, y0, x1, y1;  ///< pixels [x0, x1) x [y0, y1)
  float depth;         ///< metres
};

/// A 640x480 frame whose depth is 0 except on the patches.
inline void patchFrame(const std::vector<Patch>& patches, Image<Rgb8>& color, Image<float>& depth,
                       const Intrinsics& camera = Intrinsics::kinectV1()) {
  color = Image<Rgb8>(camera.width, camera.height, Rgb8{120, 120, 120});
  depth = Image<float>(camera.width, camera.height, 0.0f);
  for (const Patch& p : patches)
    for (int y = p.y0; y < p.y1; ++y)
      for (int x = p.x0; x < p.x1; ++x) depth(x, y) = p.depth;
}

/// Mean 3D point of a patch's pixels (every `stride`-th).
inline Eigen::Vector3f patchMean(const Patch& p, const Intrinsics& camera = Intrinsics::kinectV1(), int stride = 1) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  long n = 0;
  for (int y = 0; y < camera.height; y += stride)
    for (int x = 0; x < camera.width; x += stride) {
      if (x < p.x0 || x >= p.x1 || y < p.y0 || y >= p.y1) continue;
      float X, Y;
      camera.backProject(float(x), float(y), p.depth, X, Y);
      sum += Eigen::Vector3d(X, Y, p.depth);
      ++n;
    }
  return (sum / double(n)).cast<float>();
}

/// The centre of the voting bin holding `offset`.
inline Eigen::Vector3f binCentreOf(const forest::VoteCubeGeometry& cube, const Eigen::Vector3f& offset) {
  float x, y, z;
  forest::voteBinCentre(cube, forest::voteBinOf(cube, offset.x(), offset.y(), offset.z()), x, y, z);
  return {x, y, z};
}

/// A full tree of `depth` levels with random features and thresholds whose nodes all
/// carry statistics (up to `bins` voting bins, 24 orientation bins): costs what a trained
/// tree costs to traverse and vote with.
inline forest::Tree randomTree(int index, int depth, int bins = 48) {
  forest::Tree tree;
  tree.index = index;
  tree.classCount = 4;
  tree.parameters = forest::TrainingParameters::fast();
  tree.parameters.maxDepth = depth;
  tree.parameters.trainAllDepths = true;
  CounterRng rng(1234, std::uint32_t(index), 0);
  const int nodes = (1 << depth) - 1;
  for (int i = 0; i < nodes; ++i) {
    forest::TreeNode n;
    int d = 1;
    while ((1 << d) - 1 <= i) ++d;
    n.depth = d;
    if (d < depth) {
      n.left = 2 * i + 1;
      const bool colour = rng.below(2) == 1;
      n.feature.type = colour ? forest::FeatureType::Colour : forest::FeatureType::Depth;
      n.feature.channel1 = colour ? std::uint8_t(rng.below(3)) : 0;
      n.feature.channel2 = colour ? std::uint8_t(rng.below(3)) : 0;
      n.feature.offset1x = std::int16_t(rng.between(-60, 60));
      n.feature.offset1y = std::int16_t(rng.between(-60, 60));
      n.feature.offset2x = std::int16_t(rng.between(-60, 60));
      n.feature.offset2y = std::int16_t(rng.between(-60, 60));
      n.feature.region1x = std::int16_t(rng.between(0, 3));
      n.feature.region1y = std::int16_t(rng.between(0, 3));
      n.feature.region2x = std::int16_t(rng.between(0, 3));
      n.feature.region2y = std::int16_t(rng.between(0, 3));
      n.threshold = colour ? rng.uniform() * 60.0f - 30.0f : rng.uniform() * 0.4f - 0.2f;
    }
    n.statistics = i;
    tree.nodes.push_back(n);
    // Class counts, 48 voting bins around the centre and 24 orientation bins.
    for (int c = 0; c < 4; ++c) tree.classCounts.push_back(1 + rng.below(100));
    std::uint32_t bin = rng.below(8);
    for (int k = 0; k < bins; ++k) {
      bin += 1 + rng.below(9);
      if (bin >= 512) break;
      tree.voteBin.push_back(bin);
      tree.voteCount.push_back(1 + rng.below(50));
    }
    tree.voteBegin.push_back(std::uint32_t(tree.voteBin.size()));
    std::uint32_t o = rng.below(20);
    for (int k = 0; k < 24; ++k) {
      o += 1 + rng.below(50);
      if (o >= 1331) break;
      tree.orientationBin.push_back(o);
      tree.orientationCount.push_back(1 + rng.below(20));
    }
    tree.orientationBegin.push_back(std::uint32_t(tree.orientationBin.size()));
  }
  tree.validate("random tree");
  return tree;
}

}  // namespace hf::detect::test
