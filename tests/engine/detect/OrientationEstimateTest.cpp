// The orientation of a region from its histogram over the forest's (qx, qy, qz) bins:
// the thesis's modal bin, and the refined estimate that treats bins as rotations.

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "detect/OrientationEstimate.h"
#include "hf/forest/TreeModel.h"

namespace hf::detect {
namespace {

constexpr double kDegree = 3.14159265358979 / 180.0;

int binOf(int ix, int iy, int iz, int m = 11) { return ix + m * (iy + m * iz); }

/// The bin centre's rotation as the estimates build it (qw = sqrt(max(0, 1 − |v|²))).
Eigen::Quaternionf centreOf(const forest::OrientationGeometry& g, int bin) {
  float x, y, z;
  forest::orientationBinCentre(g, bin, x, y, z);
  const float w = std::sqrt(std::max(0.0f, 1.0f - x * x - y * y - z * z));
  return Eigen::Quaternionf(w, x, y, z).normalized();
}

TEST(OrientationEstimate, EmptyHistogramGivesNoOrientation) {
  const forest::OrientationGeometry g;
  const std::vector<unsigned long long> votes(1331, 0);
  Eigen::Quaternionf q(0.0f, 1.0f, 0.0f, 0.0f);
  EXPECT_FALSE(modalOrientation(g, votes.data(), q));
  EXPECT_TRUE(q.isApprox(Eigen::Quaternionf::Identity()));
  q = Eigen::Quaternionf(0.0f, 1.0f, 0.0f, 0.0f);
  EXPECT_FALSE(refinedOrientation(g, votes.data(), 45.0f, q));
  EXPECT_TRUE(q.isApprox(Eigen::Quaternionf::Identity()));
}

TEST(OrientationEstimate, ModalIsTheHeaviestBinsCentre) {
  const forest::OrientationGeometry g;
  std::vector<unsigned long long> votes(1331, 0);
  votes[std::size_t(binOf(6, 5, 4))] = 7;
  votes[std::size_t(binOf(2, 8, 5))] = 9;
  Eigen::Quaternionf q;
  ASSERT_TRUE(modalOrientation(g, votes.data(), q));
  EXPECT_LT(q.angularDistance(centreOf(g, binOf(2, 8, 5))), 1e-5f);
  EXPECT_GE(q.w(), 0.0f);
}

TEST(OrientationEstimate, RefinedSettlesBetweenNeighbouringBinsByTheirVotes) {
  const forest::OrientationGeometry g;
  std::vector<unsigned long long> votes(1331, 0);
  const int a = binOf(6, 5, 5), b = binOf(7, 5, 5);  // neighbours in qx, about 21 degrees apart
  votes[std::size_t(a)] = 30;
  votes[std::size_t(b)] = 10;
  votes[std::size_t(binOf(0, 10, 2))] = 25;  // far away: outside the kernel, it must not pull
  Eigen::Quaternionf q;
  ASSERT_TRUE(refinedOrientation(g, votes.data(), 45.0f, q));
  const float toA = q.angularDistance(centreOf(g, a)), toB = q.angularDistance(centreOf(g, b));
  EXPECT_GT(toA, 1.0 * kDegree);
  EXPECT_LT(toA, toB);                                  // nearer the heavier bin
  EXPECT_NEAR(toA + toB, centreOf(g, a).angularDistance(centreOf(g, b)), 1e-3);  // on the arc between them
  EXPECT_NEAR(q.norm(), 1.0f, 1e-5f);
}

TEST(OrientationEstimate, RotationSplitAcrossTheHemisphereBoundaryCountsAsOne) {
  // A rotation with qw ≈ 0: its samples with qw >= 0 and those flipped from qw < 0 land
  // in bins at opposite corners, (0.91, 0.36, 0.36) and (−0.91, −0.36, −0.36), one
  // rotation (q and −q). A third bin elsewhere has more votes than either half.
  const forest::OrientationGeometry g;
  std::vector<unsigned long long> votes(1331, 0);
  const int half = binOf(10, 7, 7), otherHalf = binOf(0, 3, 3), distractor = binOf(5, 8, 5);
  votes[std::size_t(half)] = 40;
  votes[std::size_t(otherHalf)] = 35;
  votes[std::size_t(distractor)] = 50;
  EXPECT_NEAR(std::abs(centreOf(g, half).dot(centreOf(g, otherHalf))), 1.0f, 1e-5f);  // antipodal
  Eigen::Quaternionf modal, refined;
  ASSERT_TRUE(modalOrientation(g, votes.data(), modal));
  ASSERT_TRUE(refinedOrientation(g, votes.data(), 45.0f, refined));
  EXPECT_LT(modal.angularDistance(centreOf(g, distractor)), 1e-5f);  // the thesis picks the distractor
  EXPECT_LT(refined.angularDistance(centreOf(g, half)), 1.0 * kDegree);
}

}  // namespace
}  // namespace hf::detect
