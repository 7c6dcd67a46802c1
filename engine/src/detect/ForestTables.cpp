#include "detect/ForestTables.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace hf::detect {

namespace {

/// Class c's orientation histogram in statistics node s: its entries (per-class trees:
/// the bins in [m³·(c − 1), m³·c); otherwise all of them), total and purity Σ p², the
/// purity in 2^-16 fixed point (rounded on the host once, so both backends weight alike).
kernels::ClassOrientation classOrientationOf(const forest::Tree& tree, int s, int c) {
  const std::uint32_t m = std::uint32_t(tree.parameters.orientation.bins);
  const std::uint32_t bins = m * m * m;
  kernels::ClassOrientation h;
  h.begin = tree.orientationBegin[std::size_t(s)];
  h.end = tree.orientationBegin[std::size_t(s) + 1];
  if (tree.orientationPerClass) {
    const std::uint32_t from = bins * std::uint32_t(c - 1), to = from + bins;
    while (h.begin < h.end && tree.orientationBin[h.begin] < from) ++h.begin;
    std::uint32_t end = h.begin;
    while (end < h.end && tree.orientationBin[end] < to) ++end;
    h.end = end;
  }
  std::uint64_t total = 0;
  for (std::uint32_t k = h.begin; k < h.end; ++k) total += tree.orientationCount[k];
  double purity = 0.0;
  for (std::uint32_t k = h.begin; k < h.end; ++k) {
    const double share = double(tree.orientationCount[k]) / double(total);
    purity += share * share;
  }
  h.total = std::uint32_t(std::min<std::uint64_t>(total, 0xffffffffu));
  h.weight = std::uint32_t(std::lround(std::min(1.0, purity) * double(1u << kernels::kOrientationWeightBits)));
  return h;
}

}  // namespace

ForestTables forestTablesOf(const forest::Tree& tree, int depth) {
  ForestTables totals;
  totals.walk = kernels::walkNodesOf(tree, depth);
  const int n = tree.statisticsCount();
  totals.voteScale.assign(std::size_t(n), 0.0f);
  totals.classTotal.assign(std::size_t(n), 0);
  totals.orientationTotal.assign(std::size_t(n), 0);
  const int C = tree.classCount;
  totals.classOrientation.assign(std::size_t(n) * std::size_t(C), {});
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
    for (int c = 1; c < C; ++c)
      totals.classOrientation[std::size_t(s) * C + c] = classOrientationOf(tree, s, c);
    if (all > 0 && votes > 0) {
      const double objectProbability = double(all - background) / double(all);
      totals.voteScale[s] = float(objectProbability / double(votes));
    }
  }
  return totals;
}

}  // namespace hf::detect
