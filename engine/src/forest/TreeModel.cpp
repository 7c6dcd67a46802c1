#include "hf/forest/TreeModel.h"

#include <algorithm>

#include "hf/core/Error.h"

namespace hf::forest {

int Tree::depth() const {
  int d = 0;
  for (const TreeNode& n : nodes) d = std::max(d, n.depth);
  return d;
}

TreeView Tree::view() const {
  TreeView v;
  v.nodes = nodes.data();
  v.classCounts = classCounts.data();
  v.voteBegin = voteBegin.data();
  v.voteBin = voteBin.data();
  v.voteCount = voteCount.data();
  v.orientationBegin = orientationBegin.data();
  v.orientationBin = orientationBin.data();
  v.orientationCount = orientationCount.data();
  v.nodeCount = nodeCount();
  v.statisticsCount = statisticsCount();
  v.classCount = classCount;
  v.voteCube = parameters.voteCube;
  v.orientation = parameters.orientation;
  return v;
}

namespace {
void checkRanges(const std::vector<std::uint32_t>& begin, const std::vector<std::uint32_t>& bins,
                 const std::vector<std::uint32_t>& counts, std::uint32_t binLimit, const std::string& what,
                 const std::string& context) {
  HF_REQUIRE(!begin.empty() && begin.front() == 0 && begin.back() == bins.size() && bins.size() == counts.size(),
             context + ": " + what + " ranges do not match their entries");
  for (std::size_t s = 0; s + 1 < begin.size(); ++s) {
    HF_REQUIRE(begin[s] <= begin[s + 1], context + ": " + what + " ranges of statistics " + std::to_string(s) +
                                             " go backwards");
    for (std::uint32_t e = begin[s]; e < begin[s + 1]; ++e) {
      HF_REQUIRE(bins[e] < binLimit, context + ": " + what + " bin " + std::to_string(bins[e]) +
                                         " of statistics " + std::to_string(s) + " is outside [0, " +
                                         std::to_string(binLimit) + ")");
      HF_REQUIRE(e == begin[s] || bins[e] > bins[e - 1],
                 context + ": " + what + " bins of statistics " + std::to_string(s) + " are not ascending");
    }
  }
}
}  // namespace

void Tree::validate(const std::string& context) const {
  parameters.validate();
  HF_REQUIRE(classCount >= 1 && classCount <= 256, context + ": classCount must be in [1, 256], got " +
                                                       std::to_string(classCount));
  HF_REQUIRE(!nodes.empty(), context + ": the tree has no nodes");
  const int stats = statisticsCount();
  HF_REQUIRE(stats >= 0 && classCounts.size() == std::size_t(stats) * std::size_t(classCount),
             context + ": class histograms do not match the number of statistics");
  HF_REQUIRE(int(orientationBegin.size()) - 1 == stats,
             context + ": orientation ranges do not match the number of statistics");
  HF_REQUIRE(nodes.front().depth == 1, context + ": the root must have depth 1");
  for (int i = 0; i < nodeCount(); ++i) {
    const TreeNode& n = nodes[std::size_t(i)];
    const std::string where = context + ": node " + std::to_string(i);
    if (!n.isLeaf()) {
      HF_REQUIRE(n.left > i && n.left + 1 < nodeCount(), where + " has children outside the tree");
      HF_REQUIRE(nodes[std::size_t(n.left)].depth == n.depth + 1 && nodes[std::size_t(n.left) + 1].depth == n.depth + 1,
                 where + ": children must be one level deeper");
      HF_REQUIRE(n.feature.type == FeatureType::Depth || n.feature.type == FeatureType::Colour,
                 where + " has an unknown feature type");
      HF_REQUIRE(n.feature.channel1 < 3 && n.feature.channel2 < 3, where + " has a colour channel outside 0..2");
      HF_REQUIRE(n.feature.region1x >= 0 && n.feature.region1y >= 0 && n.feature.region2x >= 0 &&
                     n.feature.region2y >= 0,
                 where + " has a negative region extent");
    } else {
      HF_REQUIRE(n.statistics >= 0, where + " is a leaf without statistics");
    }
    HF_REQUIRE(n.statistics >= -1 && n.statistics < stats, where + " has a statistics index out of range");
  }
  const std::uint32_t voteBins = std::uint32_t(parameters.voteCube.bins) * parameters.voteCube.bins * parameters.voteCube.bins;
  const std::uint32_t orientationBins =
      std::uint32_t(parameters.orientation.bins) * parameters.orientation.bins * parameters.orientation.bins;
  checkRanges(voteBegin, voteBin, voteCount, voteBins, "vote", context);
  checkRanges(orientationBegin, orientationBin, orientationCount, orientationBins, "orientation", context);
}

DeviceTree DeviceTree::upload(const Tree& tree, const Device& device) {
  HF_REQUIRE(device.isCuda(), "DeviceTree::upload needs a CUDA device, got " + device.toString());
  DeviceTree d;
  d.nodes_ = DeviceBuffer<TreeNode>::fromHost(tree.nodes, device);
  d.classCounts_ = DeviceBuffer<std::uint32_t>::fromHost(tree.classCounts, device);
  d.voteBegin_ = DeviceBuffer<std::uint32_t>::fromHost(tree.voteBegin, device);
  d.voteBin_ = DeviceBuffer<std::uint32_t>::fromHost(tree.voteBin, device);
  d.voteCount_ = DeviceBuffer<std::uint32_t>::fromHost(tree.voteCount, device);
  d.orientationBegin_ = DeviceBuffer<std::uint32_t>::fromHost(tree.orientationBegin, device);
  d.orientationBin_ = DeviceBuffer<std::uint32_t>::fromHost(tree.orientationBin, device);
  d.orientationCount_ = DeviceBuffer<std::uint32_t>::fromHost(tree.orientationCount, device);
  d.meta_ = tree.view();
  return d;
}

TreeView DeviceTree::view() const {
  TreeView v = meta_;
  v.nodes = nodes_.data();
  v.classCounts = classCounts_.data();
  v.voteBegin = voteBegin_.data();
  v.voteBin = voteBin_.data();
  v.voteCount = voteCount_.data();
  v.orientationBegin = orientationBegin_.data();
  v.orientationBin = orientationBin_.data();
  v.orientationCount = orientationCount_.data();
  return v;
}

}  // namespace hf::forest
