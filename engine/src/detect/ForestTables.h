#pragma once
// What the detector derives from each tree once (kernels::NodeTotalsView): per statistics
// node the vote scale (object probability / votes in the cube), class and orientation
// totals, the box of its votes' offsets and the weight of its orientation histogram; per vote entry the bin's centre
// (kernels::VoteEntry); per node the walk node (WalkKernels.h) at the chosen depth, and
// what re-derives it for another depth without the tree: the walk node at the leaves and
// the node's depth.

#include <cstdint>
#include <vector>

#include "detect/DetectKernels.h"
#include "hf/core/DeviceBuffer.h"
#include "hf/forest/TreeModel.h"

namespace hf::detect {

/// One tree's tables on the host.
struct ForestTables {
  std::vector<float> voteScale;
  std::vector<std::uint32_t> classTotal, orientationTotal;
  std::vector<kernels::VoteEntry> votes;
  std::vector<kernels::WalkNode> walk;      // [nodeCount], at the chosen depth
  std::vector<kernels::WalkNode> fullWalk;  // [nodeCount], at the leaves
  std::vector<std::int32_t> nodeDepth;      // [nodeCount], root = 1
  std::vector<float> voteBox;  // [statisticsCount, 6]
  std::vector<std::uint32_t> orientationWeight;  // [statisticsCount], 2^-16

  /// Host pointers for the CPU kernels.
  kernels::NodeTotalsView view() const {
    return {voteScale.data(), classTotal.data(), orientationTotal.data(), votes.data(),
            walk.data(),      voteBox.data(),    orientationWeight.data()};
  }
};

/// The same tables in GPU memory (move-only).
struct DeviceForestTables {
  DeviceBuffer<float> voteScale;
  DeviceBuffer<std::uint32_t> classTotal, orientationTotal;
  DeviceBuffer<kernels::VoteEntry> votes;
  DeviceBuffer<kernels::WalkNode> walk, fullWalk;
  DeviceBuffer<std::int32_t> nodeDepth;
  DeviceBuffer<float> voteBox;
  DeviceBuffer<std::uint32_t> orientationWeight;

  static DeviceForestTables upload(const ForestTables& host, const Device& device) {
    DeviceForestTables d;
    d.voteScale = DeviceBuffer<float>::fromHost(host.voteScale, device);
    d.classTotal = DeviceBuffer<std::uint32_t>::fromHost(host.classTotal, device);
    d.orientationTotal = DeviceBuffer<std::uint32_t>::fromHost(host.orientationTotal, device);
    d.votes = DeviceBuffer<kernels::VoteEntry>::fromHost(host.votes, device);
    d.walk = DeviceBuffer<kernels::WalkNode>::fromHost(host.walk, device);
    d.fullWalk = DeviceBuffer<kernels::WalkNode>::fromHost(host.fullWalk, device);
    d.nodeDepth = DeviceBuffer<std::int32_t>::fromHost(host.nodeDepth, device);
    d.voteBox = DeviceBuffer<float>::fromHost(host.voteBox, device);
    d.orientationWeight = DeviceBuffer<std::uint32_t>::fromHost(host.orientationWeight, device);
    return d;
  }
  /// Device pointers for the CUDA kernels.
  kernels::NodeTotalsView view() const {
    return {voteScale.data(), classTotal.data(), orientationTotal.data(), votes.data(),
            walk.data(),      voteBox.data(),    orientationWeight.data()};
  }
};

/// The tables of `tree` walked to depth `depth` (root = 1).
ForestTables forestTablesOf(const forest::Tree& tree, int depth);

/// Re-derives `tables.walk` for depth `depth` from its fullWalk and nodeDepth, on the
/// host (kernels::walkNodeAtDepth over parallelFor).
void setWalkDepth(ForestTables& tables, int depth);
/// The same on the device: `tables.walk` from its fullWalk and nodeDepth, no upload.
void setWalkDepth(DeviceForestTables& tables, int depth);

}  // namespace hf::detect
