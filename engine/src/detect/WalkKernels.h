#pragma once
// The trees as the detector walks them, compiled for both backends: one flat array of
// 32-byte nodes per tree, made once per Detector (walkNodesOf), with the feature, the
// planes each region sums, and `left` = -1 wherever the walk stops (a leaf, or a node
// at the detector's depth). walkResponse is
// forest::featureResponseInverseDepth (hf/forest/Feature.h) written without branches:
// the same operations on the same values, so the same θ bit for bit (DetectorTest
// checks it against the forest's function), and the same nodes as training saw. Without
// branches a CPU core can run several pixels' walks side by side, and a mispredicted
// feature type no longer throws that work away.

#include <cstdint>
#include <vector>

#include "hf/core/HostDevice.h"
#include "hf/forest/ExactMath.h"
#include "hf/forest/Feature.h"
#include "hf/forest/TreeModel.h"

namespace hf::detect::kernels {

struct WalkNode {
  std::int16_t offset1x = 0, offset1y = 0, region1x = 0, region1y = 0;  ///< pixel·metres, as in Feature
  std::int16_t offset2x = 0, offset2y = 0, region2x = 0, region2y = 0;
  float threshold = 0;
  std::int32_t left = -1;         ///< left child (right = left + 1); -1: the walk stops here
  std::int32_t statistics = -1;   ///< the tree's statistics index; -1 = none
  std::uint8_t depthFeature = 1;  ///< 1: depth feature (regions sum planes 0 and 1), 0: colour
  std::uint8_t plane1 = forest::kDepthPlane, plane2 = forest::kDepthPlane;  ///< the plane each region sums
  std::uint8_t reserved = 0;
};
static_assert(sizeof(WalkNode) == 32, "WalkNode is 32 bytes");

/// The walk nodes of a tree descended to depth `maxDepth` (root = 1).
inline std::vector<WalkNode> walkNodesOf(const forest::Tree& tree, int maxDepth) {
  std::vector<WalkNode> out(tree.nodes.size());
  for (std::size_t i = 0; i < tree.nodes.size(); ++i) {
    const forest::TreeNode& n = tree.nodes[i];
    WalkNode& w = out[i];
    w.statistics = n.statistics;
    if (n.isLeaf() || n.depth >= maxDepth) continue;  // stops: a zero feature, never used
    const forest::Feature& f = n.feature;
    w.offset1x = f.offset1x;
    w.offset1y = f.offset1y;
    w.region1x = f.region1x;
    w.region1y = f.region1y;
    w.offset2x = f.offset2x;
    w.offset2y = f.offset2y;
    w.region2x = f.region2x;
    w.region2y = f.region2y;
    w.threshold = n.threshold;
    w.left = n.left;
    w.depthFeature = f.type == forest::FeatureType::Depth ? 1 : 0;
    w.plane1 = std::uint8_t(w.depthFeature ? forest::kDepthPlane : forest::kColourPlane0 + f.channel1);
    w.plane2 = std::uint8_t(w.depthFeature ? forest::kDepthPlane : forest::kColourPlane0 + f.channel2);
  }
  return out;
}

/// Walk node i of a tree descended to `maxDepth`, from its node descended to the leaves
/// (`full` = walkNodesOf(tree, INT_MAX)[i]) and its depth (root = 1): the same node
/// walkNodesOf(tree, maxDepth) makes, so a detector can change its depth on the device
/// without the trees (Detector::setOptions).
HF_HD_INLINE WalkNode walkNodeAtDepth(const WalkNode& full, std::int32_t nodeDepth, int maxDepth) {
  if (full.left < 0 || nodeDepth < maxDepth) return full;
  WalkNode stopped;
  stopped.statistics = full.statistics;
  return stopped;
}

/// forest::regionMeanDepthMm (depth) or regionMeanColour (colour) of a clipped region,
/// without branches: a depth region without valid pixels sums 0 over 0 pixels, and
/// 0/0 is the NaN that regionMeanDepthMm returns.
HF_HD_INLINE float walkRegionMean(const forest::FeatureImagesView& images, bool depthFeature, int plane, int x0, int y0,
                                  int x1, int y1) {
  const std::uint32_t sum = forest::regionSum(images, plane, x0, y0, x1, y1);
  const std::uint32_t count = forest::regionSum(images, forest::kValidPlane, x0, y0, x1, y1);
  const float numerator = depthFeature ? float(sum) : float(std::int32_t(sum));
  const float denominator = depthFeature ? float(count) : float((x1 - x0) * (y1 - y0));
  return forest::exact::div(numerator, denominator);
}

/// θ of node n at pixel (x, y) with inv = exact::div(1, depth): the value
/// forest::featureResponseInverseDepth gives for the node's feature.
HF_HD_INLINE float walkResponse(const WalkNode& n, const forest::FeatureImagesView& images, int x, int y, float inv) {
  namespace e = forest::exact;
  int ax0, ay0, ax1, ay1, bx0, by0, bx1, by1;
  const bool a =
      forest::clippedRegion(x + forest::scaleByDepth(n.offset1x, inv), y + forest::scaleByDepth(n.offset1y, inv),
                            forest::scaleByDepth(n.region1x, inv), forest::scaleByDepth(n.region1y, inv), images.width,
                            images.height, ax0, ay0, ax1, ay1);
  const bool b =
      forest::clippedRegion(x + forest::scaleByDepth(n.offset2x, inv), y + forest::scaleByDepth(n.offset2y, inv),
                            forest::scaleByDepth(n.region2x, inv), forest::scaleByDepth(n.region2y, inv), images.width,
                            images.height, bx0, by0, bx1, by1);
  const bool valid = a & b;
  // An empty region (fully outside) may have corners outside the planes: read the
  // origin instead; its θ is replaced by NaN below.
  ax0 = valid ? ax0 : 0, ay0 = valid ? ay0 : 0, ax1 = valid ? ax1 : 0, ay1 = valid ? ay1 : 0;
  bx0 = valid ? bx0 : 0, by0 = valid ? by0 : 0, bx1 = valid ? bx1 : 0, by1 = valid ? by1 : 0;
  const bool depth = n.depthFeature != 0;
  const float meanA = walkRegionMean(images, depth, n.plane1, ax0, ay0, ax1, ay1);
  const float meanB = walkRegionMean(images, depth, n.plane2, bx0, by0, bx1, by1);
  const float theta = e::mul(e::sub(meanA, meanB), depth ? 0.001f : images.colourScale);
  return valid ? theta : forest::invalidResponse();
}

/// One level of the walk of pixel (x, y): the child of `node` the pixel goes to, or
/// `node` itself where the walk stops (then θ is computed on a zero feature and unused).
HF_HD_INLINE int walkStep(const WalkNode* nodes,  // [nodeCount]
                          const forest::FeatureImagesView& images, int x, int y, float inv, int node) {
  const WalkNode& n = nodes[node];
  const int child = n.left + (forest::goesLeft(walkResponse(n, images, x, y, inv), n.threshold) ? 0 : 1);
  return n.left < 0 ? node : child;
}

/// The node where pixel (x, y) of depth `depth` (metres > 0) stops: forest::traverse's.
HF_HD_INLINE int walkTree(const WalkNode* nodes,  // [nodeCount]
                          const forest::FeatureImagesView& images, int x, int y, float depth) {
  const float inv = forest::exact::div(1.0f, depth);
  int node = 0;
  while (nodes[node].left >= 0) node = walkStep(nodes, images, x, y, inv, node);
  return node;
}

}  // namespace hf::detect::kernels
