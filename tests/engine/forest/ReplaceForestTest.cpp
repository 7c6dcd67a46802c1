// replaceForest: a forest appears whole or not at all; an existing forest is replaced,
// its stale trees removed, and kept as it was when writing fails.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "ForestTestData.h"
#include "TestSupport.h"
#include "hf/forest/ForestFile.h"
#include "hf/forest/Trainer.h"
#include "hf/io/AtomicFile.h"

namespace hf::forest {
namespace {

std::vector<Tree> smallForest(std::uint64_t seed) {
  const auto folder = test::freshTempDir("set");
  test::writeToySet(folder, {.frames = 3});
  TrainingParameters p;
  p.trees = 2;
  p.featureCount = 10;
  p.numThresholds = 4;
  p.samplesPerImage = 100;
  p.maxDepth = 4;
  p.minSampleCount = 10;
  p.boxRadius = 10;
  p.randomSeed = seed;
  return trainForest(folder, p, Device::cpu());
}

std::vector<std::string> entries(const std::filesystem::path& folder) {
  std::vector<std::string> names;
  for (const auto& e : std::filesystem::directory_iterator(folder)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

TEST(ReplaceForest, ANewFolderAppearsWholeAndNoStagingFolderStays) {
  const std::vector<Tree> trees = smallForest(1);
  const auto root = test::freshTempDir("root");
  replaceForest(root / "trees", trees);
  EXPECT_EQ(entries(root), std::vector<std::string>{"trees"});
  EXPECT_EQ(entries(root / "trees"), (std::vector<std::string>{"tree-0.json.gz", "tree-1.json.gz"}));
  EXPECT_EQ(readForest({root / "trees"}), trees);
}

TEST(ReplaceForest, AnExistingForestIsReplacedItsStaleTreesGoOtherFilesStay) {
  const auto root = test::freshTempDir("root");
  const std::vector<Tree> old = smallForest(1);
  std::vector<Tree> oldOfThree = old;
  oldOfThree.push_back(old[1]);
  oldOfThree.back().index = 2;
  writeForest(root / "trees", oldOfThree);
  io::writeFileAtomic(root / "trees" / "notes.txt", std::string_view("mine"));
  const std::vector<Tree> fresh = smallForest(2);
  ASSERT_NE(fresh, old);
  replaceForest(root / "trees/", fresh);  // a trailing separator names the same folder
  EXPECT_EQ(entries(root), std::vector<std::string>{"trees"});
  EXPECT_EQ(entries(root / "trees"), (std::vector<std::string>{"notes.txt", "tree-0.json.gz", "tree-1.json.gz"}));
  EXPECT_EQ(readForest({root / "trees"}), fresh);
}

TEST(ReplaceForest, AFailedWriteLeavesTheOldForestAndNoStagingFolder) {
  const auto root = test::freshTempDir("root");
  const std::vector<Tree> old = smallForest(1);
  writeForest(root / "trees", old);
  const auto before0 = io::readFileBytes(root / "trees" / "tree-0.json.gz");
  const auto before1 = io::readFileBytes(root / "trees" / "tree-1.json.gz");
  std::vector<Tree> broken = smallForest(2);
  broken[1].nodes[0].threshold = std::numeric_limits<float>::quiet_NaN();  // JSON cannot hold it
  EXPECT_THROW(replaceForest(root / "trees", broken), Error);
  EXPECT_EQ(entries(root), std::vector<std::string>{"trees"});
  EXPECT_EQ(io::readFileBytes(root / "trees" / "tree-0.json.gz"), before0);
  EXPECT_EQ(io::readFileBytes(root / "trees" / "tree-1.json.gz"), before1);
  // And a folder that did not exist does not appear.
  EXPECT_THROW(replaceForest(root / "other", broken), Error);
  EXPECT_EQ(entries(root), std::vector<std::string>{"trees"});
}

TEST(ReplaceForest, TheStagingFolderIsBesideTheOutputFolder) {
  const auto root = test::freshTempDir("root");
  const std::filesystem::path staging = stagingFolder(root / "trees");
  EXPECT_EQ(staging.parent_path(), std::filesystem::absolute(root).lexically_normal());
  EXPECT_EQ(staging.filename().string().rfind(".trees.staging-", 0), 0u) << staging;
  EXPECT_EQ(stagingFolder(root / "trees/"), staging);
}

TEST(ReplaceForest, AFileInTheWayIsAClearError) {
  const auto root = test::freshTempDir("root");
  io::writeFileAtomic(root / "trees", std::string_view("not a folder"));
  try {
    replaceForest(root / "trees", smallForest(1));
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("exists and is not a folder"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace hf::forest
