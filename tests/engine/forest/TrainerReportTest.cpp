// The trainer's structured reports (TrainingReport) and its work-weighted progress:
// tree and level numbers as the trees grow, fractions that never go back, and trees
// that do not depend on being observed.

#include <gtest/gtest.h>

#include <map>

#include "ForestTestData.h"
#include "TestSupport.h"
#include "hf/forest/Trainer.h"

namespace hf::forest {
namespace {

TrainingParameters reportParameters() {
  TrainingParameters p;
  p.trees = 2;
  p.featureCount = 20;
  p.numThresholds = 6;
  p.samplesPerImage = 300;
  p.maxDepth = 7;
  p.minSampleCount = 10;
  p.boxRadius = 8;
  p.randomSeed = 5;
  return p;
}

/// Internal (split) nodes of a tree per depth.
std::map<int, std::int64_t> splitNodesByDepth(const Tree& tree) {
  std::map<int, std::int64_t> split;
  for (const TreeNode& n : tree.nodes)
    if (!n.isLeaf()) ++split[n.depth];
  return split;
}

TEST(TrainerReport, LevelsAndFractionsFollowTheTreesAsTheyGrow) {
  const auto folder = test::freshTempDir("set");
  test::writeToySet(folder, {.frames = 4});
  const TrainingParameters p = reportParameters();
  std::vector<TrainingReport> reports;
  std::vector<double> fractions;
  const Progress progress([&](const ProgressReport& r) { fractions.push_back(r.fraction); });
  const std::vector<Tree> trees =
      trainForest(folder, p, Device::cpu(), progress, nullptr, [&](const TrainingReport& r) { reports.push_back(r); });
  ASSERT_EQ(trees.size(), 2u);
  EXPECT_EQ(trees, trainForest(folder, p, Device::cpu())) << "observing changes nothing";

  for (int t = 0; t < 2; ++t) {
    std::vector<TrainingReport> mine;
    for (const TrainingReport& r : reports)
      if (r.tree == t) mine.push_back(r);
    ASSERT_GE(mine.size(), 4u);
    EXPECT_EQ(mine.front().stage, TrainingReport::Stage::Sampling);
    EXPECT_EQ(mine.front().treeFraction, 0.0);
    EXPECT_EQ(mine.back().stage, TrainingReport::Stage::TreeDone);
    EXPECT_EQ(mine.back().treeFraction, 1.0);
    EXPECT_EQ(mine.back().nodes, trees[std::size_t(t)].nodeCount());
    const std::map<int, std::int64_t> split = splitNodesByDepth(trees[std::size_t(t)]);
    int lastLevel = 0;
    std::int64_t lastSamples = INT64_MAX;
    for (std::size_t i = 0; i < mine.size(); ++i) {
      const TrainingReport& r = mine[i];
      EXPECT_EQ(r.trees, 2);
      EXPECT_EQ(r.maxDepth, p.maxDepth);
      if (i > 0) {
        EXPECT_GE(r.treeFraction, mine[i - 1].treeFraction) << "tree " << t << " report " << i;
      }
      if (r.stage != TrainingReport::Stage::Level) continue;
      EXPECT_EQ(r.level, lastLevel + 1) << "levels come in order, one report each";
      lastLevel = r.level;
      EXPECT_LE(r.samples, lastSamples) << "a level splits at most the samples of the one above";
      lastSamples = r.samples;
      EXPECT_GE(r.nodesOpen, split.count(r.level) ? split.at(r.level) : 0) << "level " << r.level;
      EXPECT_LE(r.nodesOpen, std::int64_t(1) << (r.level - 1));
      if (r.level == 1) {
        EXPECT_EQ(r.nodesOpen, 1);
        EXPECT_EQ(r.samples, r.treeSamples) << "the root holds every sample";
      }
    }
    // Every depth with a split node was a level; the leaves' depth was not.
    EXPECT_EQ(lastLevel, trees[std::size_t(t)].depth() - 1);
  }
  ASSERT_FALSE(fractions.empty());
  for (std::size_t i = 1; i < fractions.size(); ++i) EXPECT_GE(fractions[i], fractions[i - 1]) << i;
  EXPECT_EQ(fractions.back(), 1.0);
}

TEST(TrainerReport, TrainTreeReportsItsOwnIndex) {
  const auto folder = test::freshTempDir("set");
  test::writeToySet(folder, {.frames = 3});
  std::vector<TrainingReport> reports;
  trainTree(folder, reportParameters(), 1, Device::cpu(), Progress(), nullptr,
            [&](const TrainingReport& r) { reports.push_back(r); });
  ASSERT_FALSE(reports.empty());
  for (const TrainingReport& r : reports) EXPECT_EQ(r.tree, 1);
}

}  // namespace
}  // namespace hf::forest
