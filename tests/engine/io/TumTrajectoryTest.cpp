#include "hf/io/TumTrajectory.h"

#include <gtest/gtest.h>

#include "IoTestHelpers.h"
#include "TestSupport.h"

namespace hf::io {
namespace {

using test::errorOf;

TumTrajectory sampleTrajectory() {
  TumTrajectory trajectory;
  for (int i = 0; i < 5; ++i) {
    const float angle = 0.3f * float(i);
    trajectory.push_back({1305031102.175304 + 0.01 * i,
                          poseFromTum(1.3405f + 0.01f * float(i), 0.6266f, 1.6575f, 0.0f, std::sin(angle / 2), 0.0f,
                                      std::cos(angle / 2))});
  }
  return trajectory;
}

TEST(TumTrajectory, WriteThenReadKeepsTimestampsToTheMicrosecondAndPoses) {
  const auto dir = hf::test::freshTempDir("trajectory");
  const TumTrajectory written = sampleTrajectory();
  writeTumTrajectory(dir / "trajectory.txt", written);
  const TumTrajectory read = readTumTrajectory(dir / "trajectory.txt");
  ASSERT_EQ(read.size(), written.size());
  for (std::size_t i = 0; i < read.size(); ++i) {
    EXPECT_NEAR(read[i].timestamp, written[i].timestamp, 1e-6);
    EXPECT_EQ(read[i].pose.translation(), written[i].pose.translation());
    EXPECT_TRUE(read[i].pose.linear().isApprox(written[i].pose.linear(), 1e-6f));
  }
  EXPECT_EQ(test::temporaryFiles(dir), 0);
}

TEST(TumTrajectory, LinesAreTimestampTranslationAndQuaternionScalarLast) {
  const std::string text = tumTrajectoryText({{1305031102.175304, poseFromTum(1, 2, 3, 0, 0, 1, 0)}});
  EXPECT_NE(text.find("1305031102.175304 1 2 3 0 0 1 0\n"), std::string::npos) << text;
}

TEST(TumTrajectory, ReadsTheOfficialFr1XyzGroundTruth) {
  HF_REQUIRE_SHARED_DATA(file, "tum/groundtruth/test/data/freiburg1_xyz-groundtruth.txt");
  const TumTrajectory trajectory = readTumTrajectory(file);
  EXPECT_EQ(trajectory.size(), 3000u);
  for (const auto& sample : trajectory) ASSERT_TRUE(isFinite(sample.pose));
  EXPECT_DOUBLE_EQ(trajectory.front().timestamp, 1305031098.6659);
}

TEST(TumTrajectory, BadLinesNameTheFileAndLine) {
  EXPECT_EQ(errorOf([] { parseTumTrajectory("# c\n1 0 0 0 0 0 0 1\n2 0 0 0 0 0 1\n", "gt.txt"); }),
            "gt.txt line 3: expected 8 numbers `timestamp tx ty tz qx qy qz qw`, got 7 fields");
  EXPECT_EQ(errorOf([] { parseTumTrajectory("1 0 0 zero 0 0 0 1\n", "gt.txt"); }),
            "gt.txt line 1: field 4 is not a number: 'zero'");
  EXPECT_NE(errorOf([] { parseTumTrajectory("1 0 nan 0 0 0 0 1\n", "gt.txt"); }).find("gt.txt line 1: pose has a non-finite"),
            std::string::npos);
  EXPECT_NE(errorOf([] { parseTumTrajectory("1 0 0 0 0 0 0 -inf\n", "gt.txt"); }).find("non-finite"), std::string::npos);
  EXPECT_NE(errorOf([] { parseTumTrajectory("1 0 0 0 0 0 0 0\n", "gt.txt"); }).find("quaternion is zero"), std::string::npos);
  EXPECT_NE(errorOf([] { parseTumTrajectory("inf 0 0 0 0 0 0 1\n", "gt.txt"); }).find("timestamp is not finite"),
            std::string::npos);
}

TEST(TumTrajectory, PoseAtTimeInterpolatesBetweenCloseSamples) {
  const TumTrajectory trajectory{{1.00, poseFromTum(0, 0, 0, 0, 0, 0, 1)},
                                 {1.02, poseFromTum(0.2f, 0, 0, 0, 0, std::sin(0.25f), std::cos(0.25f))}};
  const std::optional<Pose> mid = poseAtTime(trajectory, 1.01);
  ASSERT_TRUE(mid);
  EXPECT_NEAR(mid->translation().x(), 0.1f, 1e-5f);
  EXPECT_NEAR(Eigen::AngleAxisf(mid->linear()).angle(), 0.25f, 1e-4f);  // half of 0.5 rad
  EXPECT_EQ(poseAtTime(trajectory, 1.00)->translation().x(), 0.0f);
}

TEST(TumTrajectory, PoseAtTimeUsesTheNearestSampleAcrossAGapAndNothingFarAway) {
  const TumTrajectory trajectory{{1.00, poseFromTum(0, 0, 0, 0, 0, 0, 1)}, {2.00, poseFromTum(1, 0, 0, 0, 0, 0, 1)}};
  EXPECT_EQ(poseAtTime(trajectory, 1.015)->translation().x(), 0.0f);
  EXPECT_EQ(poseAtTime(trajectory, 1.99)->translation().x(), 1.0f);
  EXPECT_FALSE(poseAtTime(trajectory, 1.5));
  EXPECT_FALSE(poseAtTime(trajectory, 0.97));
  EXPECT_FALSE(poseAtTime(trajectory, 2.03));
  EXPECT_FALSE(poseAtTime({}, 1.0));
}

}  // namespace
}  // namespace hf::io
