// CPU = CUDA: the same feature planes, and the same trees for the same parameters and
// seed (features, thresholds, chosen splits and statistics). Skipped without a GPU.

// nvcc notes that ImageView<const T>'s conversion to itself is never used (core/Image.h).
#pragma nv_diag_suppress 554

#include <gtest/gtest.h>

#include <random>
#include <utility>

#include "ForestTestData.h"
#include "TestSupport.h"
#include "hf/forest/FeatureImages.h"
#include "hf/forest/Trainer.h"

namespace hf::forest {
namespace {

TEST(ForestAgreementCuda, FeaturePlanesAreIdentical) {
  HF_REQUIRE_CUDA();
  // Sizes around the scan kernels' tiles (32 columns, 32 row segments, 32-wide row chunks).
  const std::pair<int, int> sizes[] = {{97, 61}, {640, 480}, {5, 3}, {33, 1}, {1, 70}};
  for (const auto& [w, h] : sizes) {
    std::mt19937 rng(3);
    Image<Rgb8> color(w, h);
    Image<float> depth(w, h);
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        color(x, y) = Rgb8{std::uint8_t(rng()), std::uint8_t(rng()), std::uint8_t(rng())};
        depth(x, y) = rng() % 4 == 0 ? 0.0f : 0.4f + float(rng() % 5000) * 0.001f;
      }
    for (bool lab : {false, true})
      for (bool fill : {false, true}) {
        const FeatureImages cpu = computeFeatureImages(color.view(), depth.view(), {lab, fill});
        const DeviceFeatureImages gpu =
            computeFeatureImagesOnDevice(Device::cuda(), color.view(), depth.view(), {lab, fill});
        const std::vector<std::uint32_t> host(cpu.planes().begin(), cpu.planes().end());
        EXPECT_EQ(gpu.planesToHost(), host) << w << "x" << h << " lab " << lab << " fill " << fill;
        const std::vector<float> d = gpu.depthToHost();
        EXPECT_TRUE(std::equal(d.begin(), d.end(), cpu.depth().data))
            << w << "x" << h << " lab " << lab << " fill " << fill;
      }
  }
}

void expectSameTrees(TrainingParameters p, const test::ToySetOptions& set) {
  const auto folder = test::freshTempDir("set");
  test::writeToySet(folder, set);
  const std::vector<Tree> cpu = trainForest(folder, p, Device::cpu());
  const std::vector<Tree> gpu = trainForest(folder, p, Device::cuda());
  ASSERT_EQ(cpu.size(), gpu.size());
  for (std::size_t t = 0; t < cpu.size(); ++t) {
    EXPECT_GT(cpu[t].nodeCount(), 3);
    EXPECT_EQ(cpu[t].nodes, gpu[t].nodes) << "tree " << t;
    EXPECT_EQ(cpu[t], gpu[t]) << "tree " << t;
  }
}

TrainingParameters agreementParameters() {
  TrainingParameters p;
  p.trees = 2;
  p.featureCount = 64;
  p.numThresholds = 16;
  p.samplesPerImage = 800;
  p.maxDepth = 12;
  p.minSampleCount = 10;
  p.boxRadius = 30;
  p.regionSize = 4;
  p.randomSeed = 2024;
  p.trainAllDepths = true;
  p.maxAdditionalSamples = 500;
  return p;
}

TEST(ForestAgreementCuda, SameTreesRgb) {
  HF_REQUIRE_CUDA();
  expectSameTrees(agreementParameters(), {.frames = 6, .width = 160, .height = 120, .objectSize = 40});
}

TEST(ForestAgreementCuda, SameTreesCieLabWeightedRelaxedStreamed) {
  HF_REQUIRE_CUDA();
  TrainingParameters p = agreementParameters();
  p.useCIELab = true;
  p.useDepthFilling = true;
  p.backgroundWeight = 3.0;
  p.relaxedOffsetUncertainty = true;
  p.subsamplingType = SubsamplingType::PixelUniform;
  p.randomBucketEachTree = true;
  p.maxTrainingSamples = 4;
  p.cacheSizeLimitMiB = 1;  // one 320x240 frame at a time
  expectSameTrees(p, {.frames = 5, .width = 320, .height = 240, .objectSize = 60});
}

TEST(ForestAgreementCuda, SameFastForestOnLargerFrames) {
  HF_REQUIRE_CUDA();
  TrainingParameters p = TrainingParameters::fast();
  p.samplesPerImage = 2000;
  p.minSampleCount = 50;
  expectSameTrees(p, {.frames = 8, .width = 320, .height = 240, .objectSize = 70});
}

}  // namespace
}  // namespace hf::forest
