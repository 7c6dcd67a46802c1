// ATE as the TUM benchmark defines it: association by timestamp, rigid alignment,
// RMSE / median; and reading TUM files and 7-Scenes folders.

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "TestSupport.h"
#include "hf/core/Error.h"
#include "hf/fusion/TrajectoryError.h"

namespace hf::fusion {
namespace {

io::TumTrajectory wigglyTrajectory(int n, double t0 = 0.0) {
  io::TumTrajectory trajectory;
  for (int i = 0; i < n; ++i) {
    const float s = float(i) / float(n);
    io::TimedPose p;
    p.timestamp = t0 + i / 30.0;
    p.pose = Pose::Identity();
    p.pose.translation() = Eigen::Vector3f(std::sin(6.0f * s), std::cos(4.0f * s), 0.5f * s);
    p.pose.linear() = Eigen::AngleAxisf(s, Eigen::Vector3f::UnitZ()).toRotationMatrix();
    trajectory.push_back(p);
  }
  return trajectory;
}

TEST(TrajectoryError, ARigidlyMovedCopyHasZeroError) {
  const io::TumTrajectory gt = wigglyTrajectory(100);
  Pose moved = Pose::Identity();
  moved.linear() = Eigen::AngleAxisf(0.7f, Eigen::Vector3f(1, 2, 3).normalized()).toRotationMatrix();
  moved.translation() = Eigen::Vector3f(3, -2, 1);
  io::TumTrajectory estimate = gt;
  for (auto& p : estimate) p.pose = moved * p.pose;
  const TrajectoryError ate = absoluteTrajectoryError(estimate, gt);
  EXPECT_EQ(ate.pairs, 100);
  EXPECT_LT(ate.rmse, 1e-5);
  EXPECT_LT(ate.max, 1e-5);
}

TEST(TrajectoryError, KnownOffsetsGiveTheirRmseAndMedian) {
  const io::TumTrajectory gt = wigglyTrajectory(101);
  io::TumTrajectory estimate = gt;
  // Alternate +-1 cm along z and +-1 cm along x: the best alignment stays the identity
  // (symmetric errors), every error is sqrt(2) cm.
  for (std::size_t i = 0; i < estimate.size(); ++i) {
    const float s = i % 2 ? 0.01f : -0.01f;
    estimate[i].pose.translation() += Eigen::Vector3f(s, 0, -s);
  }
  const TrajectoryError ate = absoluteTrajectoryError(estimate, gt);
  EXPECT_NEAR(ate.rmse, 0.01 * std::sqrt(2.0), 2e-4);
  EXPECT_NEAR(ate.median, 0.01 * std::sqrt(2.0), 2e-4);
}

TEST(TrajectoryError, AssociationPairsClosestTimestampsOnceWithinTheLimit) {
  const io::TumTrajectory gt = wigglyTrajectory(60);
  io::TumTrajectory estimate = wigglyTrajectory(60, 0.005);  // 5 ms late
  estimate.erase(estimate.begin() + 10);
  const TrajectoryError ate = absoluteTrajectoryError(estimate, gt, 0.02);
  EXPECT_EQ(ate.pairs, 59);
  EXPECT_THROW(absoluteTrajectoryError(estimate, gt, 0.001), Error);  // nothing within 1 ms
}

TEST(TrajectoryError, ReadsSevenScenesFoldersAndTumFiles) {
  const auto folder = test::freshTempDir("7scenes");
  for (int i = 0; i < 3; ++i) {
    std::ofstream pose(folder / ("frame-00000" + std::to_string(i) + ".pose.txt"));
    pose << "1 0 0 " << 0.1 * i << "\n0 1 0 0\n0 0 1 0\n0 0 0 1\n";
  }
  const io::TumTrajectory sevenScenes = readTrajectory(folder);
  ASSERT_EQ(sevenScenes.size(), 3u);
  EXPECT_NEAR(sevenScenes[2].timestamp, 2.0 / 30.0, 1e-12);
  EXPECT_NEAR(sevenScenes[2].pose.translation().x(), 0.2f, 1e-6f);
  io::writeTumTrajectory(folder / "t.txt", sevenScenes);
  EXPECT_EQ(readTrajectory(folder / "t.txt").size(), 3u);
  EXPECT_THROW(readTrajectory(folder / "missing.txt"), Error);
  EXPECT_THROW(readTrajectory(test::freshTempDir("empty")), Error);
}

}  // namespace
}  // namespace hf::fusion
