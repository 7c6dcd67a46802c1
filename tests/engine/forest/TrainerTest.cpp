// Training on tiny hand-made sets: separability, determinism, streaming, statistics,
// and clear errors for bad input.

#include <gtest/gtest.h>
#include <omp.h>

#include <fstream>

#include "ForestTestData.h"
#include "TestSupport.h"
#include "hf/forest/FeatureImages.h"
#include "hf/forest/Trainer.h"
#include "hf/io/DatasetReader.h"

namespace hf::forest {
namespace {

TrainingParameters smallParameters() {
  TrainingParameters p;
  p.trees = 2;
  p.maxTrainingSamples = 100;
  p.featureCount = 40;
  p.numThresholds = 10;
  p.samplesPerImage = 300;
  p.maxDepth = 8;
  p.minSampleCount = 10;
  p.boxRadius = 12;
  p.regionSize = 2;
  p.percentageUsageOfDispersion = 50;
  p.randomSeed = 99;
  return p;
}

std::filesystem::path toySet(const std::string& name, const test::ToySetOptions& options = {}) {
  const auto folder = test::freshTempDir(name);
  test::writeToySet(folder, options);
  return folder;
}

/// Fraction of pixels with depth of a dataset whose majority class over the forest matches the mask.
double pixelAccuracy(const std::vector<Tree>& trees, const std::filesystem::path& folder) {
  io::DatasetReader reader(folder);
  long correct = 0, total = 0;
  for (std::int64_t i = 0; i < reader.frameCount(); ++i) {
    const io::DatasetFrame frame = reader.read(i);
    const Image<float> depth = depthMetresFromMillimetres(frame.depthMm);
    const FeatureImages images = computeFeatureImages(frame.color.view(), depth.view(), {});
    for (int y = 0; y < depth.height(); ++y)
      for (int x = 0; x < depth.width(); ++x) {
        if (!(depth(x, y) > 0)) continue;
        std::vector<double> votes(std::size_t(trees.front().classCount), 0.0);
        for (const Tree& t : trees) {
          const TreeView v = t.view();
          const int node = traverse(v, images.view(), x, y, depth(x, y), 1 << 30);
          const int s = v.nodes[node].statistics;
          double n = 0;
          for (int c = 0; c < v.classCount; ++c) n += v.classCounts[s * v.classCount + c];
          for (int c = 0; c < v.classCount; ++c) votes[std::size_t(c)] += v.classCounts[s * v.classCount + c] / n;
        }
        const int predicted = int(std::max_element(votes.begin(), votes.end()) - votes.begin());
        const int truth = frame.mask(x, y) == 0 ? 0 : frame.objects[std::size_t(frame.mask(x, y) - 1)].classId;
        correct += predicted == truth;
        ++total;
      }
  }
  return double(correct) / double(total);
}

TEST(Trainer, SeparableSetClassifiesHeldOutPixels) {
  const auto train = toySet("train", {.frames = 8, .seed = 1});
  const auto held = toySet("held", {.frames = 3, .seed = 2});
  TrainingParameters p = smallParameters();
  p.boxRadius = 4;  // features around the pixel itself: the toy objects are 16 px wide
  p.maxDepth = 12;
  p.percentageUsageOfDispersion = 20;
  const std::vector<Tree> trees = trainForest(train, p, Device::cpu());
  ASSERT_EQ(trees.size(), 2u);
  EXPECT_EQ(trees[0].classCount, 3);
  EXPECT_GT(trees[0].nodeCount(), 3);
  EXPECT_GE(pixelAccuracy(trees, held), 0.99);
  for (const Tree& t : trees) EXPECT_NO_THROW(t.validate("trained"));
}

TEST(Trainer, SameTreesForAnyThreadCount) {
  const auto train = toySet("train", {.frames = 4});
  TrainingParameters p = smallParameters();
  p.trees = 1;
  const int threads = omp_get_max_threads();
  omp_set_num_threads(1);
  const Tree one = trainTree(train, p, 0, Device::cpu());
  omp_set_num_threads(std::max(2, threads));
  const Tree many = trainTree(train, p, 0, Device::cpu());
  omp_set_num_threads(threads);
  EXPECT_EQ(one, many);
  // trainTree(i) is the tree trainForest makes at i.
  p.trees = 2;
  EXPECT_EQ(trainTree(train, p, 1, Device::cpu()), trainForest(train, p, Device::cpu())[1]);
}

TEST(Trainer, StreamingThroughATinyCacheGivesTheSameTree) {
  // 320x240 frames take ~2 MiB in the cache: a 1 MiB cache holds one at a time, so
  // every pass of every level streams the images from disk again.
  const auto train = toySet("train", {.frames = 4, .width = 320, .height = 240, .objectSize = 60});
  TrainingParameters p = smallParameters();
  p.trees = 1;
  p.maxDepth = 6;
  p.maxAdditionalSamples = 200;
  const Tree resident = trainTree(train, p, 0, Device::cpu());
  p.cacheSizeLimitMiB = 1;
  Tree streamed = trainTree(train, p, 0, Device::cpu());
  EXPECT_EQ(streamed.parameters.cacheSizeLimitMiB, 1);
  streamed.parameters = resident.parameters;
  EXPECT_EQ(resident, streamed);
}

TEST(Trainer, AllDepthsKeepStatisticsInEveryNode) {
  const auto train = toySet("train", {.frames = 4});
  TrainingParameters p = smallParameters();
  p.trees = 1;
  p.trainAllDepths = true;
  const Tree t = trainTree(train, p, 0, Device::cpu());
  for (const TreeNode& n : t.nodes) EXPECT_GE(n.statistics, 0);
  // The root holds every sample; children partition their parent.
  const auto total = [&](int node) {
    long s = 0;
    for (int c = 0; c < t.classCount; ++c) s += t.classCounts[std::size_t(t.nodes[std::size_t(node)].statistics * t.classCount + c)];
    return s;
  };
  EXPECT_EQ(total(0), 4 * p.samplesPerImage);
  for (int i = 0; i < t.nodeCount(); ++i)
    if (!t.nodes[std::size_t(i)].isLeaf()) {
      EXPECT_EQ(total(i), total(t.nodes[std::size_t(i)].left) + total(t.nodes[std::size_t(i)].left + 1));
    }
  // Votes: object samples near their centre (the toy objects are 0.2 m boxes) all land in the cube.
  long votes = 0;
  for (std::uint32_t e = t.voteBegin[0]; e < t.voteBegin[1]; ++e) votes += t.voteCount[e];
  const long objects = total(0) - long(t.classCounts[0]);
  EXPECT_EQ(votes, objects);
  long orientations = 0;
  for (std::uint32_t e = t.orientationBegin[0]; e < t.orientationBegin[1]; ++e) orientations += t.orientationCount[e];
  EXPECT_EQ(orientations, objects);
}

TEST(Trainer, AdditionalSamplesAreAddedToTheLeaves) {
  const auto train = toySet("train", {.frames = 4});
  TrainingParameters p = smallParameters();
  p.trees = 1;
  const Tree plain = trainTree(train, p, 0, Device::cpu());
  p.maxAdditionalSamples = 1000;
  const Tree more = trainTree(train, p, 0, Device::cpu());
  ASSERT_EQ(plain.nodes.size(), more.nodes.size());
  long a = 0, b = 0;
  for (std::uint32_t c : plain.classCounts) a += c;
  for (std::uint32_t c : more.classCounts) b += c;
  EXPECT_EQ(b - a, 1000);
}

TEST(Trainer, ClassUniformAndPixelUniformSampling) {
  const auto train = toySet("train", {.frames = 3});
  TrainingParameters p = smallParameters();
  p.trees = 1;
  p.trainAllDepths = true;
  p.subsamplingType = SubsamplingType::ClassUniform;
  const Tree uniform = trainTree(train, p, 0, Device::cpu());
  // Three classes per image: a third each.
  EXPECT_EQ(uniform.classCounts[0], 300u);
  p.subsamplingType = SubsamplingType::PixelUniform;
  const Tree pixels = trainTree(train, p, 0, Device::cpu());
  EXPECT_GT(pixels.classCounts[0], 600u);  // background is most of the image
}

TEST(Trainer, EmptyFolderIsAClearError) {
  const auto empty = test::freshTempDir("empty");
  try {
    trainForest(empty, smallParameters(), Device::cpu());
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("not a dataset folder"), std::string::npos) << e.what();
  }
}

TEST(Trainer, MissingMaskIsAClearError) {
  const auto train = toySet("train", {.frames = 2});
  std::filesystem::remove(train / "frame-000001.mask.png");
  try {
    trainForest(train, smallParameters(), Device::cpu());
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("frame-000001.mask.png"), std::string::npos) << e.what();
  }
}

TEST(Trainer, MaskIdMissingFromTheJsonIsAClearError) {
  const auto train = toySet("train", {.frames = 2, .undeclaredMaskId = 7});
  try {
    trainForest(train, smallParameters(), Device::cpu());
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("object id 7"), std::string::npos) << e.what();
  }
}

TEST(Trainer, ZeroValidDepthIsAClearError) {
  const auto train = toySet("train", {.frames = 2, .zeroDepth = true});
  try {
    trainForest(train, smallParameters(), Device::cpu());
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("valid depth"), std::string::npos) << e.what();
  }
}

TEST(Trainer, BadParametersNameTheParameter) {
  const auto train = toySet("train", {.frames = 1});
  TrainingParameters p = smallParameters();
  p.numThresholds = 0;
  try {
    trainForest(train, p, Device::cpu());
    FAIL();
  } catch (const Error& e) {
    // In the engine's terms (the parameter's name), not a command-line flag.
    EXPECT_NE(std::string(e.what()).find("numThresholds must be in [1, 128], got 0"), std::string::npos) << e.what();
    EXPECT_EQ(std::string(e.what()).find("--"), std::string::npos) << e.what();
  }
}

TEST(Trainer, CancelStopsTraining) {
  const auto train = toySet("train", {.frames = 2});
  Progress progress;
  progress.cancel();
  EXPECT_THROW(trainForest(train, smallParameters(), Device::cpu(), progress), Cancelled);
}

TEST(Trainer, CudaWithoutCudaIsAClearError) {
  if (cudaBuilt()) GTEST_SKIP() << "this build has CUDA";
  const auto train = toySet("train", {.frames = 1});
  EXPECT_THROW(Device::cuda(), Error);
}

}  // namespace
}  // namespace hf::forest
