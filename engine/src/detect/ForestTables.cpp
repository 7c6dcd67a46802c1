#include "detect/ForestTables.h"

#include <algorithm>
#include <climits>
#include <cmath>
#include <limits>

#include "detect/DetectBackends.h"
#include "hf/Config.h"
#include "hf/core/Error.h"

namespace hf::detect {

ForestTables forestTablesOf(const forest::Tree& tree, int depth) {
  ForestTables totals;
  totals.walk = kernels::walkNodesOf(tree, depth);
  totals.fullWalk = kernels::walkNodesOf(tree, INT_MAX);
  totals.nodeDepth.reserve(tree.nodes.size());
  for (const forest::TreeNode& node : tree.nodes) totals.nodeDepth.push_back(node.depth);
  const int n = tree.statisticsCount();
  totals.voteScale.assign(std::size_t(n), 0.0f);
  totals.classTotal.assign(std::size_t(n), 0);
  totals.orientationTotal.assign(std::size_t(n), 0);
  totals.orientationWeight.assign(std::size_t(n), 0);
  for (std::size_t k = 0; k < tree.voteBin.size(); ++k)
    totals.votes.push_back(kernels::voteEntryOf(tree.parameters.voteCube, int(tree.voteBin[k]), tree.voteCount[k]));
  totals.voteBox.assign(std::size_t(n) * 6, 0.0f);
  for (int s = 0; s < n; ++s) {
    float* box = &totals.voteBox[std::size_t(s) * 6];
    if (tree.voteBegin[s] == tree.voteBegin[s + 1]) continue;
    for (int a = 0; a < 3; ++a) {
      box[a] = std::numeric_limits<float>::max();
      box[3 + a] = -std::numeric_limits<float>::max();
    }
    for (std::uint32_t k = tree.voteBegin[s]; k < tree.voteBegin[s + 1]; ++k) {
      const kernels::VoteEntry& e = totals.votes[k];
      const float o[3] = {e.ox, e.oy, e.oz};
      for (int a = 0; a < 3; ++a) {
        box[a] = std::min(box[a], o[a]);
        box[3 + a] = std::max(box[3 + a], o[a]);
      }
    }
  }
  for (int s = 0; s < n; ++s) {
    std::uint64_t all = 0;
    for (int c = 0; c < tree.classCount; ++c) all += tree.classCounts[std::size_t(s) * tree.classCount + c];
    const std::uint64_t background = tree.classCount > 0 ? tree.classCounts[std::size_t(s) * tree.classCount] : 0;
    std::uint64_t votes = 0;
    for (std::uint32_t k = tree.voteBegin[s]; k < tree.voteBegin[s + 1]; ++k) votes += tree.voteCount[k];
    std::uint64_t orientations = 0;
    for (std::uint32_t k = tree.orientationBegin[s]; k < tree.orientationBegin[s + 1]; ++k)
      orientations += tree.orientationCount[k];
    totals.classTotal[s] = std::uint32_t(std::min<std::uint64_t>(all, 0xffffffffu));
    totals.orientationTotal[s] = std::uint32_t(std::min<std::uint64_t>(orientations, 0xffffffffu));
    // Purity Σ p² of the orientation histogram, 2^-16 fixed point (rounded on the host
    // once, so both backends weight alike).
    double purity = 0.0;
    for (std::uint32_t k = tree.orientationBegin[s]; k < tree.orientationBegin[s + 1]; ++k) {
      const double share = double(tree.orientationCount[k]) / double(orientations);
      purity += share * share;
    }
    totals.orientationWeight[s] =
        std::uint32_t(std::lround(std::min(1.0, purity) * double(1u << kernels::kOrientationWeightBits)));
    if (all > 0 && votes > 0) {
      const double objectProbability = double(all - background) / double(all);
      totals.voteScale[s] = float(objectProbability / double(votes));
    }
  }
  return totals;
}

void setWalkDepth(ForestTables& tables, int depth) {
  detail::walkAtDepthCpu(tables.fullWalk.data(), tables.nodeDepth.data(), std::int64_t(tables.fullWalk.size()), depth,
                         tables.walk.data());
}

void setWalkDepth(DeviceForestTables& tables, int depth) {
#if HF_HAVE_CUDA
  detail::walkAtDepthCuda(tables.fullWalk.data(), tables.nodeDepth.data(), std::int64_t(tables.fullWalk.size()), depth,
                          tables.walk.data());
#else
  (void)tables;
  (void)depth;
  throw DeviceError("detector: changing the depth on a CUDA device needs CUDA, which this build lacks");
#endif
}

}  // namespace hf::detect
