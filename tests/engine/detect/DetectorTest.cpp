#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>

#include "DetectTestSupport.h"
#include "hf/core/Error.h"
#include "hf/detect/Detector.h"
#include "hf/detect/Overlay.h"

namespace hf::detect {
namespace {

using test::LeafSpec;
using test::Patch;

LeafSpec objectLeaf(int classId = 1, Eigen::Vector3f offset = {0.0f, 0.0f, 0.2f}) {
  LeafSpec leaf;
  leaf.classCounts = {10, 0, 0, 0};
  leaf.classCounts[std::size_t(classId)] = 90;
  leaf.offset = offset;
  leaf.qx = 0.3f;
  leaf.qy = -0.2f;
  leaf.qz = 0.1f;
  return leaf;
}

std::string errorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "no error";
}

TEST(HoughGeometry, CellsFollowTheImageAndDepth) {
  HoughGeometry g;
  EXPECT_EQ(g.cellCount(), 160 * 140 * 180);
  EXPECT_FLOAT_EQ(g.zFar(), 5.0f);
  int ix, iy, iz;
  // The principal point at 2 m: image centre column/row, z cell (2 - 0.5) / 0.025 = 60.
  ASSERT_TRUE(cellOf(g, 0.0f, 0.0f, 2.0f, ix, iy, iz));
  EXPECT_EQ(ix, 80);
  EXPECT_EQ(iy, 70);
  EXPECT_EQ(iz, 60);
  EXPECT_FALSE(cellOf(g, 0.0f, 0.0f, 0.4f, ix, iy, iz));   // before the near plane
  EXPECT_FALSE(cellOf(g, 0.0f, 0.0f, 5.01f, ix, iy, iz));  // beyond the far plane
  EXPECT_FALSE(cellOf(g, 3.0f, 0.0f, 1.0f, ix, iy, iz));   // outside the view
  EXPECT_FALSE(cellOf(g, 0.0f, 0.0f, -1.0f, ix, iy, iz));
  // A cell centre maps back into the same cell.
  float x, y, z;
  pointAt(g, 12.5f, 100.5f, 33.5f, x, y, z);
  ASSERT_TRUE(cellOf(g, x, y, z, ix, iy, iz));
  EXPECT_EQ(ix, 12);
  EXPECT_EQ(iy, 100);
  EXPECT_EQ(iz, 33);
}

// Every pixel of these trees votes with the same offset, so a patch's votes form a flat
// copy of it; patches are kept smaller than the 9-cell window (24 px ~ 6 cells) so
// that it has one maximum.
TEST(Detector, FindsTheCentreClassAndOrientationOfAPatch) {
  const Patch patch{300, 200, 324, 224, 2.0f};
  Image<Rgb8> color;
  Image<float> depth;
  test::patchFrame({patch}, color, depth);
  const forest::Tree tree = test::leafTree(objectLeaf(2), 4);
  DetectorOptions options;
  options.classBoxSizes[2] = Eigen::Vector3f(0.4f, 0.5f, 0.9f);
  Detector detector({tree}, options, Device::cpu());
  StageTimings timings;
  const FrameDetections found = detector.detect(color, depth, Intrinsics::kinectV1(), &timings);
  ASSERT_EQ(found.detections.size(), 1u);
  const Detection& d = found.detections[0];
  const Eigen::Vector3f expected =
      test::patchMean(patch) + test::binCentreOf(tree.parameters.voteCube, objectLeaf().offset);
  EXPECT_LT((d.centre - expected).norm(), 0.02f) << d.centre.transpose() << " vs " << expected.transpose();
  EXPECT_EQ(d.classId, 2);
  EXPECT_NEAR(d.score, 1.0f, 1e-3f);  // every vote is inside the window
  EXPECT_EQ(d.size, Eigen::Vector3f(0.4f, 0.5f, 0.9f));
  float qx, qy, qz;
  forest::orientationBinCentre(tree.parameters.orientation,
                               forest::orientationBinOf(tree.parameters.orientation, 0.3f, -0.2f, 0.1f), qx, qy, qz);
  // The bin centre with qw = sqrt(1 - |q|^2) is already a unit quaternion.
  EXPECT_NEAR(d.orientation.x(), qx, 1e-5);
  EXPECT_NEAR(d.orientation.y(), qy, 1e-5);
  EXPECT_NEAR(d.orientation.z(), qz, 1e-5);
  EXPECT_GT(d.orientation.w(), 0.0f);
  EXPECT_NEAR(d.orientation.norm(), 1.0f, 1e-5f);
  EXPECT_EQ(found.validPixels, 24 * 24);
  // Total votes: pixels x object probability (0.9) x depth (2 m).
  EXPECT_NEAR(found.totalVotes, 576 * 0.9 * 2.0, 0.01);
  for (const char* stage : {"preprocessing", "voting", "mean shift", "second pass"}) {
    bool present = false;
    for (const StageTiming& t : timings.stages()) present |= t.name == stage;
    EXPECT_TRUE(present) << stage;
  }
}

TEST(Detector, RefinedOrientationLiesBetweenTheModalBinAndItsNeighbour) {
  const Patch patch{300, 200, 324, 224, 2.0f};
  Image<Rgb8> color;
  Image<float> depth;
  test::patchFrame({patch}, color, depth);
  forest::Tree tree = test::leafTree(objectLeaf(1), 2);
  const std::uint32_t mode = tree.orientationBin[0];
  tree.orientationBin = {mode, mode + 1};  // the next bin in qx
  tree.orientationCount = {30, 10};
  tree.orientationBegin = {0, 2};
  float modeX, qy, qz, nextX;
  forest::orientationBinCentre(tree.parameters.orientation, int(mode), modeX, qy, qz);
  forest::orientationBinCentre(tree.parameters.orientation, int(mode) + 1, nextX, qy, qz);
  DetectorOptions options;
  options.refineOrientation = false;
  Detector modal({tree}, options, Device::cpu());
  const FrameDetections a = modal.detect(color, depth, Intrinsics::kinectV1());
  ASSERT_EQ(a.detections.size(), 1u);
  EXPECT_NEAR(a.detections[0].orientation.x(), modeX, 1e-5f);
  Detector refined({tree}, {}, Device::cpu());
  const FrameDetections b = refined.detect(color, depth, Intrinsics::kinectV1());
  ASSERT_EQ(b.detections.size(), 1u);
  EXPECT_GT(b.detections[0].orientation.x(), modeX + 0.01f);
  EXPECT_LT(b.detections[0].orientation.x(), 0.5f * (modeX + nextX));
  EXPECT_NEAR(b.detections[0].orientation.norm(), 1.0f, 1e-5f);
}

TEST(Detector, TwoPatchesGiveTwoDetectionsStrongestFirst) {
  const Patch big{100, 100, 124, 124, 2.0f}, small{450, 300, 466, 316, 3.0f};
  Image<Rgb8> color;
  Image<float> depth;
  test::patchFrame({big, small}, color, depth);
  const forest::Tree tree = test::leafTree(objectLeaf(1), 2);
  Detector detector({tree}, {}, Device::cpu());
  const FrameDetections found = detector.detect(color, depth, Intrinsics::kinectV1());
  ASSERT_EQ(found.detections.size(), 2u);
  const Eigen::Vector3f offset = test::binCentreOf(tree.parameters.voteCube, objectLeaf().offset);
  EXPECT_LT((found.detections[0].centre - (test::patchMean(big) + offset)).norm(), 0.03f);
  EXPECT_LT((found.detections[1].centre - (test::patchMean(small) + offset)).norm(), 0.03f);
  EXPECT_GT(found.detections[0].score, found.detections[1].score);
  // Big: 576 px x 2 m, small: 256 px x 3 m.
  EXPECT_NEAR(found.detections[0].score, 1152.0 / (1152.0 + 768.0), 0.01);
}

TEST(Detector, StrideVotesWithEveryStrideThPixel) {
  const Patch patch{300, 200, 340, 240, 1.5f};
  Image<Rgb8> color;
  Image<float> depth;
  test::patchFrame({patch}, color, depth);
  const forest::Tree tree = test::leafTree(objectLeaf(1), 2);
  DetectorOptions options;
  options.stride = 4;
  Detector detector({tree}, options, Device::cpu());
  const FrameDetections found = detector.detect(color, depth, Intrinsics::kinectV1());
  EXPECT_EQ(found.validPixels, 10 * 10);
  ASSERT_EQ(found.detections.size(), 1u);
  const Eigen::Vector3f expected =
      test::patchMean(patch, Intrinsics::kinectV1(), 4) + test::binCentreOf(tree.parameters.voteCube, objectLeaf().offset);
  EXPECT_LT((found.detections[0].centre - expected).norm(), 0.02f);
}

TEST(Detector, FrameWithoutDepthGivesNoDetectionsAndNoNaN) {
  Image<Rgb8> color;
  Image<float> depth;
  test::patchFrame({}, color, depth);
  Detector detector({test::leafTree(objectLeaf(1), 2)}, {}, Device::cpu());
  const FrameDetections found = detector.detect(color, depth, Intrinsics::kinectV1());
  EXPECT_TRUE(found.detections.empty());
  EXPECT_EQ(found.validPixels, 0);
  EXPECT_EQ(found.totalVotes, 0.0);
  const HoughSpace space = detector.houghSpace();
  for (float m : space.mass) ASSERT_EQ(m, 0.0f);
  EXPECT_TRUE(detector.evaluationBlocks().empty());
  HoughRegion sphere;
  sphere.centre = {0, 0, 2};
  const std::vector<RegionVotes> votes = detector.retrieve({sphere});
  ASSERT_EQ(votes.size(), 1u);
  EXPECT_EQ(votes[0].mass, 0.0);
  EXPECT_EQ(votes[0].classId, 0);
  EXPECT_FALSE(votes[0].hasOrientation);
}

TEST(Detector, DepthChoosesTheNodesThatVote) {
  const Patch patch{300, 200, 340, 240, 2.0f};
  Image<Rgb8> color;
  Image<float> depth;
  test::patchFrame({patch}, color, depth);
  const forest::Tree tree = test::splitTree(objectLeaf(3), objectLeaf(1), objectLeaf(2), 0.5f);
  DetectorOptions options;
  options.depth = 1;
  Detector rootOnly({tree}, options, Device::cpu());
  EXPECT_EQ(rootOnly.depth(), 1);
  ASSERT_EQ(rootOnly.detect(color, depth, Intrinsics::kinectV1()).detections.size(), 1u);
  EXPECT_EQ(rootOnly.detect(color, depth, Intrinsics::kinectV1()).detections[0].classId, 3);
  Detector leaves({tree}, {}, Device::cpu());
  EXPECT_EQ(leaves.depth(), 2);
  const FrameDetections found = leaves.detect(color, depth, Intrinsics::kinectV1());
  ASSERT_EQ(found.detections.size(), 1u);
  EXPECT_EQ(found.detections[0].classId, 1);  // θ = 0 <= 0.5: the left leaf
}

TEST(Detector, SeveralTreesVoteTogether) {
  const Patch patch{300, 200, 340, 240, 2.0f};
  Image<Rgb8> color;
  Image<float> depth;
  test::patchFrame({patch}, color, depth);
  Detector detector({test::leafTree(objectLeaf(1), 2, 0), test::leafTree(objectLeaf(1), 2, 1)}, {}, Device::cpu());
  const FrameDetections found = detector.detect(color, depth, Intrinsics::kinectV1());
  EXPECT_NEAR(found.totalVotes, 2 * 1600 * 0.9 * 2.0, 0.02);
  ASSERT_EQ(found.detections.size(), 1u);
}

TEST(Detector, ThresholdDropsWeakCentres) {
  const Patch big{100, 100, 124, 124, 2.0f}, small{450, 300, 456, 306, 3.0f};
  Image<Rgb8> color;
  Image<float> depth;
  test::patchFrame({big, small}, color, depth);
  DetectorOptions options;
  options.meanShift.threshold = 0.1f;  // the small patch has 108 / 1260 = 8.6%
  Detector detector({test::leafTree(objectLeaf(1), 2)}, options, Device::cpu());
  EXPECT_EQ(detector.detect(color, depth, Intrinsics::kinectV1()).detections.size(), 1u);
}

TEST(Detector, HoughSpaceIsTheSameForAnyThreadCount) {
  const Patch a{100, 100, 200, 200, 2.0f}, b{400, 250, 500, 330, 3.5f};
  Image<Rgb8> color;
  Image<float> depth;
  test::patchFrame({a, b}, color, depth);
  const forest::Tree tree = test::leafTree(objectLeaf(1), 2);
  Detector detector({tree}, {}, Device::cpu());
  const int threads = omp_get_max_threads();
  omp_set_num_threads(1);
  const FrameDetections one = detector.detect(color, depth, Intrinsics::kinectV1());
  const HoughSpace spaceOne = detector.houghSpace();
  omp_set_num_threads(std::max(threads, 2));
  const FrameDetections many = detector.detect(color, depth, Intrinsics::kinectV1());
  const HoughSpace spaceMany = detector.houghSpace();
  omp_set_num_threads(threads);
  EXPECT_EQ(spaceOne.mass, spaceMany.mass);
  EXPECT_EQ(one.totalVotes, many.totalVotes);
  ASSERT_EQ(one.detections.size(), many.detections.size());
  for (std::size_t i = 0; i < one.detections.size(); ++i) {
    EXPECT_EQ(one.detections[i].centre, many.detections[i].centre);
    EXPECT_EQ(one.detections[i].score, many.detections[i].score);
  }
}

TEST(Detector, SphereRegionsCollectTheClassVotesOfAnObject) {
  const Patch patch{300, 200, 340, 240, 2.0f};
  Image<Rgb8> color;
  Image<float> depth;
  test::patchFrame({patch}, color, depth);
  const forest::Tree tree = test::leafTree(objectLeaf(2), 3);
  Detector detector({tree}, {}, Device::cpu());
  detector.detect(color, depth, Intrinsics::kinectV1());
  const Eigen::Vector3f centre = test::patchMean(patch) + test::binCentreOf(tree.parameters.voteCube, objectLeaf().offset);
  HoughRegion near, far;
  near.centre = centre;
  far.centre = centre + Eigen::Vector3f(1.0f, 0.0f, 0.0f);
  const std::vector<RegionVotes> votes = detector.retrieve({near, far});
  ASSERT_EQ(votes.size(), 2u);
  EXPECT_NEAR(votes[0].mass, 1.0, 1e-3);
  EXPECT_EQ(votes[0].classId, 2);
  // Class shares of the votes: 10% background, 90% class 2.
  EXPECT_NEAR(votes[0].classScores[2] / (votes[0].classScores[0] + votes[0].classScores[2]), 0.9, 1e-4);
  EXPECT_TRUE(votes[0].hasOrientation);
  EXPECT_EQ(votes[1].mass, 0.0);
  EXPECT_EQ(votes[1].classId, 0);
}

TEST(Detector, EvaluationBlocksHoldAllTheMass) {
  const Patch a{100, 100, 200, 200, 2.0f}, b{400, 250, 500, 330, 3.5f};
  Image<Rgb8> color;
  Image<float> depth;
  test::patchFrame({a, b}, color, depth);
  Detector detector({test::leafTree(objectLeaf(1), 2)}, {}, Device::cpu());
  detector.detect(color, depth, Intrinsics::kinectV1());
  const std::vector<EvaluationBlock> blocks = detector.evaluationBlocks(8);
  ASSERT_FALSE(blocks.empty());
  double total = 0.0;
  for (const EvaluationBlock& block : blocks) {
    total += block.mass;
    EXPECT_EQ(block.classId, 1);
    EXPECT_TRUE(block.centre.allFinite());
  }
  EXPECT_NEAR(total, 1.0, 1e-5);
}

TEST(Detector, HoughProjectionsShowTheVotes) {
  const Patch patch{300, 200, 324, 224, 2.0f};
  Image<Rgb8> color;
  Image<float> depth;
  test::patchFrame({patch}, color, depth);
  const forest::Tree tree = test::leafTree(objectLeaf(1), 2);
  Detector detector({tree}, {}, Device::cpu());
  detector.detect(color, depth, Intrinsics::kinectV1());
  const HoughSpace space = detector.houghSpace();
  const Image<Rgb8> front = renderHoughProjection(space, 2);
  const Image<Rgb8> top = renderHoughProjection(space, 1, HoughView::AlongY);
  EXPECT_EQ(front.width(), 320);
  EXPECT_EQ(front.height(), 280);
  EXPECT_EQ(top.height(), 180);
  // Bright at the cell of the vote centre, black in a corner far from it.
  const Eigen::Vector3f centre = test::patchMean(patch) + test::binCentreOf(tree.parameters.voteCube, objectLeaf().offset);
  int ix, iy, iz;
  ASSERT_TRUE(cellOf(space.geometry, centre.x(), centre.y(), centre.z(), ix, iy, iz));
  EXPECT_GT(int(front(2 * ix, 2 * iy).r), 100);
  EXPECT_GT(int(top(ix, iz).r), 100);
  EXPECT_EQ(front(2, 2), (Rgb8{0, 0, 0}));
}

TEST(Detector, RejectsTreesOfMixedParameters) {
  forest::Tree a = test::leafTree(objectLeaf(1), 2, 0), b = test::leafTree(objectLeaf(1), 2, 1);
  b.parameters.featureCount = 500;
  const std::string message = errorOf([&] { Detector({a, b}, {}, Device::cpu()); });
  EXPECT_NE(message.find("tree-1 was trained with other parameters than tree-0 (featureCount 250 vs 500)"),
            std::string::npos)
      << message;
  forest::Tree c = test::leafTree(objectLeaf(1), 3, 1);
  EXPECT_NE(errorOf([&] { Detector({a, c}, {}, Device::cpu()); }).find("classes"), std::string::npos);
  EXPECT_NE(errorOf([&] { Detector({}, {}, Device::cpu()); }).find("no trees"), std::string::npos);
}

TEST(Detector, RejectsADepthBeyondTheTrainedDepthOrAboveTheLeaves) {
  const forest::Tree all = test::splitTree(objectLeaf(3), objectLeaf(1), objectLeaf(2), 0.5f);
  DetectorOptions options;
  options.depth = 3;
  EXPECT_NE(errorOf([&] { Detector({all}, options, Device::cpu()); }).find("depth 3 is beyond the trained depth 2"),
            std::string::npos);
  forest::Tree leavesOnly = all;
  leavesOnly.parameters.trainAllDepths = false;
  options.depth = 1;
  EXPECT_NE(errorOf([&] { Detector({leavesOnly}, options, Device::cpu()); }).find("trainAllDepths"),
            std::string::npos);
}

TEST(Detector, RejectsFramesOfTheWrongSize) {
  Detector detector({test::leafTree(objectLeaf(1), 2)}, {}, Device::cpu());
  Image<Rgb8> color(320, 240);
  Image<float> depth(320, 240);
  EXPECT_NE(errorOf([&] { detector.detect(color, depth, Intrinsics::kinectV1()); }).find("320x240 but the camera 640x480"),
            std::string::npos);
  Image<float> otherDepth(640, 480);
  EXPECT_NE(errorOf([&] { detector.detect(color, otherDepth, Intrinsics::kinectV1()); }).find("of one size"),
            std::string::npos);
}

TEST(Detector, CudaWithoutCudaIsAClearError) {
  if (cudaBuilt()) GTEST_SKIP() << "this build has CUDA";
  EXPECT_THROW(Detector({test::leafTree(objectLeaf(1), 2)}, {}, Device::cuda()), Error);
}

}  // namespace
}  // namespace hf::detect
