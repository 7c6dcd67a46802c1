// The CPU level backend's thresholds and histogram pass (responses per sample, then
// binning per node and block of features, in segments of a response budget) against the
// definition: thresholds are responses of the samples CounterRng draws per (node,
// threshold); every sample of a node goes to the bin of its response, for every feature.
// Compared through the best split of every (node, feature), bit for bit, for both objectives.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <memory>
#include <string>
#include <utility>
#include <random>
#include <vector>

#include "forest/LevelBackend.h"
#include "forest/LevelKernelsImpl.h"
#include "forest/SplitKernels.h"
#include "hf/core/Random.h"
#include "hf/forest/FeatureImages.h"

namespace hf::forest::detail {
namespace {

struct Level {
  std::vector<FeatureImages> images;
  std::vector<FeatureImagesView> views;
  std::vector<TrainingSample> samples;  // grouped by node, each node's samples sorted by image
  std::vector<NodeSegment> nodes;
  std::vector<Feature> features;
  std::vector<std::uint8_t> objective;  // per node
  LevelSettings settings;
  std::vector<double> xlnx;
};

Level randomLevel(bool relaxed, unsigned seed, bool wideOffsets = false, int classes = 3) {
  std::mt19937 rng(seed);
  Level level;
  const int w = 48, h = 36, imageCount = 3;
  for (int i = 0; i < imageCount; ++i) {
    Image<Rgb8> color(w, h);
    Image<float> depth(w, h);
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        color(x, y) = Rgb8{std::uint8_t(rng() % 256), std::uint8_t(rng() % 256), std::uint8_t(rng() % 256)};
        depth(x, y) = rng() % 6 == 0 ? 0.0f : 0.6f + float(rng() % 3000) * 0.001f;  // holes: NaN responses
      }
    level.images.push_back(computeFeatureImages(color.view(), depth.view(), {}));
  }
  for (const FeatureImages& f : level.images) level.views.push_back(f.view());
  const int nodeSizes[] = {70, 1, 130, 45};
  for (int a = 0; a < 4; ++a) {
    NodeSegment node{std::int64_t(level.samples.size()), nodeSizes[a], 10 + a};
    std::vector<TrainingSample> mine;
    while (int(mine.size()) < nodeSizes[a]) {
      TrainingSample s;
      s.image = int(rng() % imageCount);
      s.x = std::int16_t(rng() % w);
      s.y = std::int16_t(rng() % h);
      s.depth = level.images[std::size_t(s.image)].depth()(s.x, s.y);
      if (!(s.depth > 0.0f)) continue;
      s.label = int(rng() % classes);
      if (s.label > 0)
        for (int k = 0; k < 3; ++k) s.offset[k] = int(rng() % 200000) - 100000;
      mine.push_back(s);
    }
    std::stable_sort(mine.begin(), mine.end(),
                     [](const TrainingSample& p, const TrainingSample& q) { return p.image < q.image; });
    level.samples.insert(level.samples.end(), mine.begin(), mine.end());
    level.nodes.push_back(node);
    level.objective.push_back(a % 2 == 0 ? kClassObjective : kOffsetObjective);
  }
  for (int f = 0; f < 37; ++f) {
    Feature feature;
    feature.type = f % 3 == 0 ? FeatureType::Depth : FeatureType::Colour;
    if (feature.type == FeatureType::Colour) {
      feature.channel1 = std::uint8_t(rng() % 3);
      feature.channel2 = std::uint8_t(rng() % 3);
    }
    auto offset = [&] { return std::int16_t(int(rng() % 41) - 20); };
    auto extent = [&] { return std::int16_t(1 + rng() % 3); };
    feature.offset1x = offset(), feature.offset1y = offset(), feature.region1x = extent(), feature.region1y = extent();
    feature.offset2x = offset(), feature.offset2y = offset(), feature.region2x = extent(), feature.region2y = extent();
    level.features.push_back(feature);
  }
  // One far offset makes the per-sample table of scaled offsets too large: the direct path.
  if (wideOffsets) level.features[5].offset2y = 3000;
  LevelSettings& s = level.settings;
  s.featureCount = int(level.features.size());
  s.thresholds = 7;
  s.classCount = classes;
  s.offsetGroups = relaxed ? classes - 1 : 1;
  s.relaxed = relaxed;
  s.stride = histogramStride(classes, s.offsetGroups);
  s.seed = seed;
  s.thresholdStream = 5;
  level.xlnx.assign(level.samples.size() + 1, 0.0);
  for (std::size_t k = 1; k < level.xlnx.size(); ++k) level.xlnx[k] = double(k) * exactLog(double(k));
  return level;
}

/// Best split per (node, feature) from histograms accumulated by the definition.
std::vector<SplitCandidate> definitionSplits(const Level& level) {
  const LevelSettings& s = level.settings;
  const int A = int(level.nodes.size()), F = s.featureCount, T = s.thresholds;
  // Threshold t of node a: the response of the node's sample drawn by CounterRng(seed, stream, node·T + t).
  std::vector<float> thresholds(std::size_t(A) * F * T, 0.0f);
  for (int a = 0; a < A; ++a)
    for (int t = 0; t < T; ++t) {
      const NodeSegment& node = level.nodes[std::size_t(a)];
      CounterRng rng(s.seed, s.thresholdStream, std::uint64_t(node.node) * std::uint64_t(T) + std::uint64_t(t));
      const TrainingSample& sample = level.samples[std::size_t(node.begin + rng.below(std::uint32_t(node.count)))];
      for (int f = 0; f < F; ++f)
        thresholds[std::size_t((std::int64_t(a) * F + f) * T + t)] = featureResponse(
            level.views[std::size_t(sample.image)], level.features[std::size_t(f)], sample.x, sample.y, sample.depth);
    }
  for (std::int64_t pair = 0; pair < std::int64_t(A) * F; ++pair) sortThresholds(thresholds.data() + pair * T, T);
  std::vector<std::int64_t> hist(std::size_t(A) * F * (T + 1) * s.stride, 0);
  for (int a = 0; a < A; ++a)
    for (std::int64_t i = level.nodes[a].begin; i < level.nodes[a].begin + level.nodes[a].count; ++i) {
      const TrainingSample& sample = level.samples[std::size_t(i)];
      for (int f = 0; f < F; ++f) {
        const std::int64_t pair = std::int64_t(a) * F + f;
        const float theta = featureResponse(level.views[std::size_t(sample.image)], level.features[std::size_t(f)],
                                            sample.x, sample.y, sample.depth);
        addToHistogram(sample, responseBin(theta, thresholds.data() + pair * T, T),
                       hist.data() + pair * (T + 1) * s.stride, s.classCount, s.stride, s.relaxed);
      }
    }
  ScoreSettings score;
  score.classCount = s.classCount;
  score.thresholds = T;
  score.stride = s.stride;
  score.offsetGroups = s.offsetGroups;
  score.relaxed = s.relaxed;
  score.xlnxTable = level.xlnx.data();
  score.xlnxTableSize = std::int64_t(level.xlnx.size());
  std::vector<SplitCandidate> out(std::size_t(A) * F);
  std::vector<double> scratch(static_cast<std::size_t>(T));
  for (int a = 0; a < A; ++a)
    for (int f = 0; f < F; ++f) {
      const std::int64_t pair = std::int64_t(a) * F + f;
      SplitCandidate& c = out[std::size_t(pair)];
      c.threshold = bestThreshold(hist.data() + pair * (T + 1) * s.stride, thresholds.data() + pair * T,
                                  level.objective[std::size_t(a)] == kOffsetObjective, score, scratch.data(), c.score);
      c.value = c.threshold >= 0 ? thresholds[std::size_t(pair * T + c.threshold)] : 0.0f;
    }
  return out;
}

/// A backend after the level's histogram pass (thresholds and histograms of every node).
std::unique_ptr<LevelBackend> accumulatedBackend(const Level& level, std::size_t responseBudgetBytes, bool simd) {
  std::unique_ptr<LevelBackend> backend = makeCpuLevelBackend(responseBudgetBytes, simd);
  backend->setXlnxTable(level.xlnx);
  backend->setSamples(level.samples);
  backend->setFeatures(level.features);
  backend->setImages(level.views, 0);
  backend->beginChunk(level.nodes, level.settings);
  backend->thresholdResponses();
  backend->sortThresholds();
  std::vector<HistogramPiece> pieces;
  for (int a = 0; a < int(level.nodes.size()); ++a) {
    const NodeSegment& node = level.nodes[std::size_t(a)];
    pieces.push_back(HistogramPiece{a, std::int32_t(node.begin), std::int32_t(node.begin + node.count)});
  }
  backend->accumulate(pieces);
  return backend;
}

std::vector<SplitCandidate> backendSplits(const Level& level, std::size_t responseBudgetBytes, bool simd) {
  const std::unique_ptr<LevelBackend> backend = accumulatedBackend(level, responseBudgetBytes, simd);
  std::vector<SplitCandidate> out;
  backend->bestSplits(level.objective, kClassObjective, out);
  backend->bestSplits(level.objective, kOffsetObjective, out);
  return out;
}

void expectSameSplits(const std::vector<SplitCandidate>& expected, const std::vector<SplitCandidate>& actual) {
  ASSERT_EQ(expected.size(), actual.size());
  int splits = 0;
  for (std::size_t i = 0; i < expected.size(); ++i) {
    EXPECT_EQ(expected[i].threshold, actual[i].threshold) << "pair " << i;
    EXPECT_EQ(std::memcmp(&expected[i].score, &actual[i].score, sizeof(double)), 0) << "pair " << i;
    EXPECT_EQ(std::memcmp(&expected[i].value, &actual[i].value, sizeof(float)), 0) << "pair " << i;
    splits += expected[i].threshold >= 0;
  }
  EXPECT_GT(splits, int(expected.size()) / 2);  // the comparison is not vacuous
}

TEST(LevelCpu, HistogramsEqualTheDefinition) {
  const Level level = randomLevel(false, 3);
  for (const bool simd : {true, false})
    expectSameSplits(definitionSplits(level), backendSplits(level, kCpuResponseBudgetBytes, simd));
}

TEST(LevelCpu, HistogramsWithoutTheOffsetTableEqualTheDefinition) {
  const Level level = randomLevel(false, 5, true);
  for (const bool simd : {true, false})
    expectSameSplits(definitionSplits(level), backendSplits(level, kCpuResponseBudgetBytes, simd));
}

TEST(LevelCpu, HistogramsOfEveryBinWidthEqualTheDefinition) {
  // Bins of 8 entries (4 classes, one offset group: whole AVX-512 adds), 6 (2 classes,
  // relaxed: masked adds), besides the 7 and 11 of the tests around.
  for (const auto& [classes, relaxed] : {std::pair{4, false}, std::pair{2, true}}) {
    const Level level = randomLevel(relaxed, 11, false, classes);
    SCOPED_TRACE("stride " + std::to_string(level.settings.stride));
    for (const bool simd : {true, false})
      expectSameSplits(definitionSplits(level), backendSplits(level, kCpuResponseBudgetBytes, simd));
  }
}

TEST(LevelCpu, HistogramsInManySegmentsEqualTheDefinition) {
  // A budget of 5 response rows: the pass runs in ~50 segments, most nodes split across several.
  const Level level = randomLevel(true, 4);
  const std::size_t rows = 5 * level.features.size() * sizeof(float);
  for (const bool simd : {true, false}) {
    expectSameSplits(definitionSplits(level), backendSplits(level, rows, simd));
    expectSameSplits(definitionSplits(level), backendSplits(level, 1, simd));  // one row at a time
  }
}

TEST(LevelCpu, NodeSplitsAreTheFirstBestFeatureOfTheDefinition) {
  // Features 3 and 20 repeat features 1 and 2: equal candidates, so the lower index must win.
  Level level = randomLevel(false, 13);
  level.features[3] = level.features[1];
  level.features[20] = level.features[2];
  const std::vector<SplitCandidate> candidates = definitionSplits(level);
  const int F = level.settings.featureCount;
  const std::unique_ptr<LevelBackend> backend = accumulatedBackend(level, kCpuResponseBudgetBytes, true);
  std::vector<NodeSplit> chosen;
  backend->bestNodeSplits(level.objective, kClassObjective, chosen);
  backend->bestNodeSplits(level.objective, kOffsetObjective, chosen);
  ASSERT_EQ(chosen.size(), level.nodes.size());
  int split = 0;
  for (std::size_t a = 0; a < level.nodes.size(); ++a) {
    // The trainer's former rule: the first valid candidate, replaced only by a higher score.
    int feature = -1;
    for (int f = 0; f < F; ++f) {
      const SplitCandidate& c = candidates[a * std::size_t(F) + std::size_t(f)];
      if (c.threshold >= 0 && (feature < 0 || c.score > candidates[a * std::size_t(F) + std::size_t(feature)].score))
        feature = f;
    }
    EXPECT_EQ(chosen[a].feature, feature) << "node " << a;
    if (feature < 0) continue;
    ++split;
    EXPECT_NE(feature, 3) << "node " << a;  // a repeat never beats its first occurrence
    EXPECT_NE(feature, 20) << "node " << a;
    const SplitCandidate& c = candidates[a * std::size_t(F) + std::size_t(feature)];
    EXPECT_EQ(chosen[a].split.threshold, c.threshold);
    EXPECT_EQ(std::memcmp(&chosen[a].split.score, &c.score, sizeof(double)), 0);
  }
  EXPECT_GE(split, 2);  // the 1-sample node cannot split
}

TEST(LevelCpu, BetterSplitChoosesTheSameInAnyReductionOrder) {
  // A GPU block reduces a node's candidates as a tree; any order must give the scan's pick.
  std::mt19937 rng(3);
  for (int round = 0; round < 200; ++round) {
    const int F = 1 + int(rng() % 40);
    std::vector<SplitCandidate> c(static_cast<std::size_t>(F));
    for (SplitCandidate& x : c) {
      x.threshold = rng() % 5 == 0 ? -1 : int(rng() % 7);
      x.score = double(rng() % 4) * 0.25;  // many ties
      if (rng() % 17 == 0) x.score = std::nan("");
    }
    const NodeSplit scan = bestOfNode(c.data(), F);
    std::vector<int> order(static_cast<std::size_t>(F));
    for (int f = 0; f < F; ++f) order[std::size_t(f)] = f;
    std::shuffle(order.begin(), order.end(), rng);
    NodeSplit any;
    for (int f : order)
      if (betterSplit(c[std::size_t(f)], f, any.split, any.feature)) {
        any.split = c[std::size_t(f)];
        any.feature = f;
      }
    ASSERT_EQ(any.feature, scan.feature) << "round " << round;
    if (scan.feature >= 0) {
      EXPECT_FALSE(std::isnan(scan.split.score));
      EXPECT_GE(scan.split.threshold, 0);
    }
  }
}

/// Expects the flags of the definition (flag 2: not split) and some samples on each side.
void expectDefinitionFlags(const Level& level, const std::vector<std::int32_t>& active,
                           const std::vector<Feature>& nodeFeature, const std::vector<float>& nodeThreshold,
                           const std::vector<std::uint8_t>& flags) {
  int left = 0, right = 0;
  for (std::size_t i = 0; i < level.samples.size(); ++i) {
    const TrainingSample& s = level.samples[i];
    std::uint8_t expected = 2;
    if (active[i] >= 0)
      expected = goesLeft(featureResponse(level.views[std::size_t(s.image)], nodeFeature[std::size_t(active[i])], s.x,
                                          s.y, s.depth),
                          nodeThreshold[std::size_t(active[i])])
                     ? 1
                     : 0;
    EXPECT_EQ(flags[i], expected) << "sample " << i;
    left += expected == 1;
    right += expected == 0;
  }
  EXPECT_GT(left, 0);
  EXPECT_GT(right, 0);
}

TEST(LevelCpu, SplitFlagsFromTheHistogramRowsEqualTheDefinition) {
  // After the histogram pass the backend reads the chosen features' responses back from
  // its rows (all of them kept, or only the last segments' with a small budget); a node
  // whose feature is not one of the level's goes through the kernel.
  const Level level = randomLevel(false, 7);
  const std::size_t row = level.features.size() * sizeof(float);
  for (const std::size_t budget : {kCpuResponseBudgetBytes, 5 * row, std::size_t(1)})
    for (const bool simd : {true, false}) {
      const std::unique_ptr<LevelBackend> backend = accumulatedBackend(level, budget, simd);
      const int A = int(level.nodes.size());
      std::vector<std::int32_t> active(level.samples.size(), -1);
      std::vector<Feature> nodeFeature;
      std::vector<float> nodeThreshold;
      for (int a = 0; a < A; ++a) {
        const NodeSegment& node = level.nodes[std::size_t(a)];
        for (std::int64_t i = node.begin; i < node.begin + node.count; ++i) active[std::size_t(i)] = a;
        Feature f = level.features[std::size_t(7 * a + 2)];
        if (a == 3) f.offset1x = std::int16_t(f.offset1x + 1);  // not a feature of the level
        // A threshold in the middle of the node's responses: both sides get samples.
        std::vector<float> theta;
        for (std::int64_t i = node.begin; i < node.begin + node.count; ++i) {
          const TrainingSample& s = level.samples[std::size_t(i)];
          const float r = featureResponse(level.views[std::size_t(s.image)], f, s.x, s.y, s.depth);
          if (!std::isnan(r)) theta.push_back(r);
        }
        std::sort(theta.begin(), theta.end());
        nodeFeature.push_back(f);
        nodeThreshold.push_back(theta.empty() ? 0.0f : theta[theta.size() / 2]);
      }
      std::vector<std::uint8_t> flags(level.samples.size(), 2);
      backend->splitFlags(active, nodeFeature, nodeThreshold, int(level.views.size()), flags);
      SCOPED_TRACE("budget " + std::to_string(budget) + (simd ? ", simd" : ", scalar"));
      expectDefinitionFlags(level, active, nodeFeature, nodeThreshold, flags);
    }
}

TEST(LevelCpu, SplitFlagsEqualTheDefinition) {
  const Level level = randomLevel(false, 6);
  const std::unique_ptr<LevelBackend> backend = makeCpuLevelBackend();
  backend->setSamples(level.samples);
  backend->setImages(level.views, 0);
  // Node 1 is not split (its samples keep flag 2); the others test one feature each.
  std::vector<std::int32_t> active(level.samples.size(), -1);
  for (int a = 0; a < int(level.nodes.size()); ++a)
    for (std::int64_t i = level.nodes[std::size_t(a)].begin;
         i < level.nodes[std::size_t(a)].begin + level.nodes[std::size_t(a)].count; ++i)
      active[std::size_t(i)] = a == 1 ? -1 : a;
  const std::vector<Feature> nodeFeature = {level.features[0], level.features[1], level.features[2], level.features[4]};
  const std::vector<float> nodeThreshold = {0.01f, 0.0f, -3.0f, 5.0f};
  std::vector<std::uint8_t> flags(level.samples.size(), 2);
  backend->splitFlags(active, nodeFeature, nodeThreshold, int(level.views.size()), flags);
  expectDefinitionFlags(level, active, nodeFeature, nodeThreshold, flags);
}

}  // namespace
}  // namespace hf::forest::detail
