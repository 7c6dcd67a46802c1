#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "hf/eval/ConfusionMatrix.h"
#include "hf/eval/OrientationError.h"

namespace hf::eval {
namespace {

TEST(ConfusionMatrix, CountsAccuracyAndGrowth) {
  ConfusionMatrix m;
  m.add(1, 1);
  m.add(1, 2);
  m.add(2, 2);
  m.add(3, 0);
  EXPECT_EQ(m.classCount(), 4);
  EXPECT_EQ(m.count(1, 2), 1);
  EXPECT_EQ(m.count(3, 0), 1);
  EXPECT_EQ(m.total(), 4);
  EXPECT_EQ(m.correct(), 2);
  EXPECT_DOUBLE_EQ(m.accuracy(), 0.5);
  EXPECT_EQ(m.count(7, 7), 0);
}

TEST(ConfusionMatrix, EmptyHasZeroAccuracy) { EXPECT_EQ(ConfusionMatrix(3).accuracy(), 0.0); }

TEST(ConfusionMatrix, ArgmaxSkipsBackgroundAndEmptyScores) {
  EXPECT_EQ(argmaxObjectClass({100.0, 1.0, 3.0, 2.0}), 2);
  EXPECT_EQ(argmaxObjectClass({5.0, 0.0, 0.0}), 0);
  EXPECT_EQ(argmaxObjectClass({}), 0);
  EXPECT_EQ(argmaxObjectClass({0.0, 2.0, 2.0}), 1);
}

TEST(OrientationError, AngleBetweenRotations) {
  const Eigen::Quaternionf identity = Eigen::Quaternionf::Identity();
  const Eigen::Quaternionf turned(Eigen::AngleAxisf(float(std::numbers::pi / 3), Eigen::Vector3f::UnitY()));
  EXPECT_NEAR(orientationErrorRadians(identity, turned), std::numbers::pi / 3, 1e-5);
  // q and -q are the same rotation.
  const Eigen::Quaternionf negated(-turned.w(), -turned.x(), -turned.y(), -turned.z());
  EXPECT_NEAR(orientationErrorRadians(turned, negated), 0.0, 1e-3);
  // Unnormalised input is normalised.
  const Eigen::Quaternionf scaled(2 * turned.w(), 2 * turned.x(), 2 * turned.y(), 2 * turned.z());
  EXPECT_NEAR(orientationErrorRadians(identity, scaled), std::numbers::pi / 3, 1e-5);
  const Eigen::Quaternionf half(Eigen::AngleAxisf(float(std::numbers::pi), Eigen::Vector3f::UnitX()));
  EXPECT_NEAR(orientationErrorRadians(identity, half), std::numbers::pi, 1e-3);
}

TEST(OrientationError, MeanInDegreesAndZeroWhenEmpty) {
  OrientationErrors mean;
  EXPECT_EQ(mean.meanDegrees(), 0.0);
  mean.add(std::numbers::pi / 2);
  mean.add(0.0);
  EXPECT_NEAR(mean.meanDegrees(), 45.0, 1e-9);
  EXPECT_FALSE(std::isnan(OrientationErrors().meanDegrees()));
}

TEST(OrientationError, PercentilesAndShareWithinABound) {
  OrientationErrors errors;
  EXPECT_EQ(errors.percentileDegrees(50.0), 0.0);
  EXPECT_EQ(errors.shareWithinDegrees(30.0), 0.0);
  // 10°, 20°, 30°, 40° and one 180° flip, added out of order: the flip moves the mean, not the median.
  for (const double degrees : {40.0, 180.0, 10.0, 30.0, 20.0}) errors.add(degrees * std::numbers::pi / 180.0);
  EXPECT_NEAR(errors.meanDegrees(), 56.0, 1e-9);
  EXPECT_NEAR(errors.percentileDegrees(50.0), 30.0, 1e-9);
  EXPECT_NEAR(errors.percentileDegrees(0.0), 10.0, 1e-9);
  EXPECT_NEAR(errors.percentileDegrees(100.0), 180.0, 1e-9);
  EXPECT_NEAR(errors.percentileDegrees(90.0), 40.0 + 0.6 * 140.0, 1e-9);  // rank 3.6: between 40° and 180°
  EXPECT_NEAR(errors.shareWithinDegrees(35.0), 0.6, 1e-12);
  EXPECT_NEAR(errors.shareWithinDegrees(5.0), 0.0, 1e-12);
}

TEST(OrientationError, ZeroQuaternionGivesPiNotNaN) {
  const double d = orientationErrorRadians(Eigen::Quaternionf::Identity(), Eigen::Quaternionf(0, 0, 0, 0));
  EXPECT_NEAR(d, std::numbers::pi, 1e-9);
}

}  // namespace
}  // namespace hf::eval
