// tree-<n>.json.gz: exact round trip, and clear errors for truncated, corrupt, foreign
// and inconsistent files.

#include <gtest/gtest.h>

#include <fstream>

#include "ForestTestData.h"
#include "TestSupport.h"
#include "hf/forest/ForestFile.h"
#include "hf/forest/Trainer.h"
#include "hf/io/AtomicFile.h"

namespace hf::forest {
namespace {

Tree trainedTree() {
  const auto folder = test::freshTempDir("set");
  test::writeToySet(folder, {.frames = 3});
  TrainingParameters p;
  p.trees = 1;
  p.featureCount = 20;
  p.numThresholds = 8;
  p.samplesPerImage = 200;
  p.maxDepth = 6;
  p.minSampleCount = 10;
  p.boxRadius = 10;
  p.trainAllDepths = true;
  p.useCIELab = true;
  p.randomSeed = 123456789012345ull;
  return trainTree(folder, p, 0, Device::cpu());
}

std::string errorOf(const std::filesystem::path& path) {
  try {
    readTreeFile(path);
  } catch (const Error& e) {
    return e.what();
  }
  return "no error";
}

TEST(ForestFile, RoundTripIsExact) {
  const Tree tree = trainedTree();
  ASSERT_GT(tree.nodeCount(), 3);
  const auto folder = test::freshTempDir("out");
  writeForest(folder, {tree});
  ASSERT_TRUE(std::filesystem::exists(folder / "tree-0.json.gz"));
  const Tree back = readTreeFile(folder / "tree-0.json.gz");
  EXPECT_EQ(back, tree);
  const std::vector<Tree> forest = readForest({folder});
  ASSERT_EQ(forest.size(), 1u);
  EXPECT_EQ(forest[0], tree);
  EXPECT_EQ(treeFromJson(treeToJson(tree), "text"), tree);
}

TEST(ForestFile, AForestIsWrittenInOrderAndAFailedFileNamesItself) {
  // writeForest compresses the trees in parallel; the files are still written one by
  // one, each atomically: a file that cannot be written names itself, and the trees
  // before it are on disk, whole.
  Tree tree = trainedTree();
  std::vector<Tree> trees;
  for (int i = 0; i < 4; ++i) {
    tree.index = i;
    trees.push_back(tree);
  }
  const auto folder = test::freshTempDir("out");
  writeForest(folder, trees);
  const std::vector<Tree> back = readForest({folder});
  ASSERT_EQ(back.size(), trees.size());
  for (std::size_t i = 0; i < trees.size(); ++i) EXPECT_EQ(back[i], trees[i]) << "tree " << i;

  const auto blocked = test::freshTempDir("blocked");
  std::filesystem::create_directories(blocked / "tree-2.json.gz" / "in-the-way");  // not a file
  try {
    writeForest(blocked, trees);
    FAIL() << "writing over a folder must fail";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("tree-2.json.gz"), std::string::npos) << e.what();
  }
  EXPECT_EQ(readTreeFile(blocked / "tree-0.json.gz"), trees[0]);
  EXPECT_EQ(readTreeFile(blocked / "tree-1.json.gz"), trees[1]);
  EXPECT_FALSE(std::filesystem::exists(blocked / "tree-3.json.gz"));
}

TEST(ForestFile, TruncatedFileIsAClearError) {
  const auto folder = test::freshTempDir("out");
  writeTreeFile(folder / "tree-0.json.gz", trainedTree());
  std::vector<std::uint8_t> bytes = io::readFileBytes(folder / "tree-0.json.gz");
  bytes.resize(bytes.size() / 2);
  io::writeFileAtomic(folder / "cut.json.gz", bytes);
  EXPECT_NE(errorOf(folder / "cut.json.gz").find("truncated"), std::string::npos) << errorOf(folder / "cut.json.gz");
}

TEST(ForestFile, CorruptFileIsAClearError) {
  const auto folder = test::freshTempDir("out");
  writeTreeFile(folder / "tree-0.json.gz", trainedTree());
  std::vector<std::uint8_t> bytes = io::readFileBytes(folder / "tree-0.json.gz");
  for (std::size_t i = 20; i < bytes.size() - 20; i += 7) bytes[i] ^= 0x5a;
  io::writeFileAtomic(folder / "bad.json.gz", bytes);
  const std::string e = errorOf(folder / "bad.json.gz");
  EXPECT_NE(e.find("bad.json.gz"), std::string::npos) << e;
  EXPECT_NE(e, "no error");
}

TEST(ForestFile, ForeignJsonIsAClearError) {
  const auto folder = test::freshTempDir("out");
  io::writeFileAtomic(folder / "camera.json", std::string(R"({"fx":525,"fy":525})"));
  EXPECT_NE(errorOf(folder / "camera.json").find("not a HoughFusion tree file"), std::string::npos);
  io::writeFileAtomic(folder / "text.json", std::string("hello"));
  EXPECT_NE(errorOf(folder / "text.json").find("invalid JSON"), std::string::npos) << errorOf(folder / "text.json");
  io::writeFileAtomic(folder / "empty.json.gz", std::string());
  EXPECT_NE(errorOf(folder / "empty.json.gz").find("empty file"), std::string::npos);
}

TEST(ForestFile, OtherVersionIsAClearError) {
  std::string text = treeToJson(trainedTree());
  text.replace(text.find("\"version\":1"), 11, "\"version\":9");
  try {
    treeFromJson(text, "v9.json");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("version 9"), std::string::npos) << e.what();
  }
}

TEST(ForestFile, HandEditedInconsistentTreeIsAClearError) {
  const Tree tree = trainedTree();
  std::string text = treeToJson(tree);
  // Point the root's left child far outside the tree.
  const std::size_t at = text.find("\"nodes\":[[1,");
  ASSERT_NE(at, std::string::npos);
  const std::size_t comma = text.find(',', at + 12);
  text.replace(at + 12, comma - (at + 12), "100000");
  try {
    treeFromJson(text, "edited.json");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("children outside the tree"), std::string::npos) << e.what();
  }
  std::string unknown = treeToJson(tree);
  unknown.insert(1, "\"colour\":1,");
  EXPECT_THROW(treeFromJson(unknown, "extra.json"), Error);
}

TEST(ForestFile, MissingFileAndEmptyFolderAreClearErrors) {
  const auto folder = test::freshTempDir("out");
  EXPECT_NE(errorOf(folder / "tree-7.json.gz").find("tree-7.json.gz"), std::string::npos);
  EXPECT_THROW(readForest({folder}), Error);
}

}  // namespace
}  // namespace hf::forest
