// Detector::setOptions: options change between frames without copying the trees again,
// and the detector then detects as a new one built with those options would.

#include <gtest/gtest.h>

#include <climits>
#include <cstring>

#include "DetectTestSupport.h"
#include "detect/WalkKernels.h"
#include "hf/core/Error.h"
#include "hf/detect/Detector.h"

namespace hf::detect {
namespace {

using test::LeafSpec;
using test::Patch;

LeafSpec objectLeaf(int classId) {
  LeafSpec leaf;
  leaf.classCounts = {10, 0, 0, 0};
  leaf.classCounts[std::size_t(classId)] = 90;
  leaf.offset = {0.0f, 0.0f, 0.2f};
  leaf.qx = 0.3f;
  return leaf;
}

void expectSameFrame(const FrameDetections& a, const FrameDetections& b) {
  EXPECT_EQ(a.validPixels, b.validPixels);
  EXPECT_EQ(a.totalVotes, b.totalVotes);
  ASSERT_EQ(a.detections.size(), b.detections.size());
  for (std::size_t i = 0; i < a.detections.size(); ++i) {
    EXPECT_EQ(a.detections[i].classId, b.detections[i].classId) << i;
    EXPECT_EQ(a.detections[i].score, b.detections[i].score) << i;
    EXPECT_EQ(a.detections[i].centre, b.detections[i].centre) << i;
    EXPECT_EQ(a.detections[i].orientation.coeffs(), b.detections[i].orientation.coeffs()) << i;
  }
}

std::string errorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "no error";
}

class DetectorOptionsTest : public ::testing::Test {
 protected:
  void SetUp() override { test::patchFrame({big, small}, color, depth); }
  const Patch big{100, 100, 124, 124, 2.0f}, small{450, 300, 466, 316, 3.0f};
  const forest::Tree tree = test::splitTree(objectLeaf(3), objectLeaf(1), objectLeaf(2), 0.5f);
  Image<Rgb8> color;
  Image<float> depth;
  const Intrinsics camera = Intrinsics::kinectV1();
};

TEST_F(DetectorOptionsTest, DepthStrideAndThresholdChangeWithoutAnotherTreeUpload) {
  Detector detector({tree}, {}, Device::cpu());
  EXPECT_EQ(detector.treeUploads(), 1);
  ASSERT_FALSE(detector.detect(color, depth, camera).detections.empty());
  EXPECT_EQ(detector.detect(color, depth, camera).detections[0].classId, 1);  // the left leaf

  DetectorOptions options;
  options.depth = 1;
  options.stride = 2;
  detector.setOptions(options);
  EXPECT_EQ(detector.depth(), 1);
  const FrameDetections shallow = detector.detect(color, depth, camera);
  Detector fresh({tree}, options, Device::cpu());
  expectSameFrame(shallow, fresh.detect(color, depth, camera));
  ASSERT_FALSE(shallow.detections.empty());
  EXPECT_EQ(shallow.detections[0].classId, 3);  // the root votes

  options.meanShift.threshold = 0.5f;  // the small patch has 768 / 1920 of the votes
  detector.setOptions(options);
  EXPECT_EQ(detector.detect(color, depth, camera).detections.size(), 1u);

  options.depth = 0;  // back to the leaves
  detector.setOptions(options);
  EXPECT_EQ(detector.depth(), 2);
  expectSameFrame(detector.detect(color, depth, camera), Detector({tree}, options, Device::cpu()).detect(color, depth, camera));
  EXPECT_EQ(detector.treeUploads(), 1);
}

TEST_F(DetectorOptionsTest, BadOptionsAreRefusedAndTheOldOnesKept) {
  Detector detector({tree}, {}, Device::cpu());
  DetectorOptions options;
  options.depth = 3;
  EXPECT_NE(errorOf([&] { detector.setOptions(options); }).find("depth 3 is beyond the trained depth 2"),
            std::string::npos);
  options.depth = 0;
  options.stride = 0;
  EXPECT_NE(errorOf([&] { detector.setOptions(options); }).find("stride must be >= 1"), std::string::npos);
  options.stride = 1;
  options.meanShift.threshold = 1.5f;
  EXPECT_NE(errorOf([&] { detector.setOptions(options); }).find("threshold"), std::string::npos);
  options.meanShift.threshold = 0.02f;
  options.orientationKernelDegrees = 0.0f;
  EXPECT_NE(errorOf([&] { detector.checkOptions(options); }).find("orientation kernel"), std::string::npos);
  EXPECT_EQ(detector.options().stride, 1);
  EXPECT_EQ(detector.options().meanShift.threshold, 0.02f);
  EXPECT_EQ(detector.depth(), 2);

  forest::Tree leavesOnly = tree;
  leavesOnly.parameters.trainAllDepths = false;
  Detector leaves({leavesOnly}, {}, Device::cpu());
  options = {};
  options.depth = 1;
  EXPECT_NE(errorOf([&] { leaves.setOptions(options); }).find("trainAllDepths"), std::string::npos);
}

TEST_F(DetectorOptionsTest, NewGridCellCountsDropTheLastFrame) {
  Detector detector({tree}, {}, Device::cpu());
  detector.detect(color, depth, camera);
  DetectorOptions options;
  options.grid.nx = 80;
  options.grid.ny = 70;
  detector.setOptions(options);
  EXPECT_NE(errorOf([&] { detector.houghSpace(); }).find("needs a frame"), std::string::npos);
  const FrameDetections found = detector.detect(color, depth, camera);
  expectSameFrame(found, Detector({tree}, options, Device::cpu()).detect(color, depth, camera));
  EXPECT_EQ(detector.houghSpace().mass.size(), std::size_t(80) * 70 * 180);
}

TEST(WalkNodeAtDepth, GivesTheNodesWalkNodesOfMakesAtEveryDepth) {
  const forest::Tree tree = test::randomTree(0, 6);
  const std::vector<kernels::WalkNode> full = kernels::walkNodesOf(tree, INT_MAX);
  for (int depth = 1; depth <= 7; ++depth) {
    const std::vector<kernels::WalkNode> expected = kernels::walkNodesOf(tree, depth);
    for (std::size_t i = 0; i < full.size(); ++i) {
      const kernels::WalkNode node = kernels::walkNodeAtDepth(full[i], tree.nodes[i].depth, depth);
      EXPECT_EQ(std::memcmp(&node, &expected[i], sizeof node), 0) << "node " << i << " depth " << depth;
    }
  }
}

TEST(Detector, ADepthChangeOnRandomTreesDetectsAsANewDetector) {
  const std::vector<forest::Tree> trees{test::randomTree(0, 7), test::randomTree(1, 7)};
  Image<Rgb8> color;
  Image<float> depth;
  test::patchFrame({{100, 100, 220, 200, 1.5f}, {300, 250, 420, 400, 2.5f}}, color, depth);
  DetectorOptions options;
  options.meanShift.threshold = 0.0f;
  Detector detector(trees, options, Device::cpu());
  for (int d : {3, 7, 1, 5}) {
    options.depth = d;
    detector.setOptions(options);
    Detector fresh(trees, options, Device::cpu());
    expectSameFrame(detector.detect(color, depth, Intrinsics::kinectV1()), fresh.detect(color, depth, Intrinsics::kinectV1()));
    EXPECT_EQ(detector.houghSpace().mass, fresh.houghSpace().mass) << "depth " << d;
  }
  EXPECT_EQ(detector.treeUploads(), 1);
}

}  // namespace
}  // namespace hf::detect
