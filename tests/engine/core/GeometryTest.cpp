#include <gtest/gtest.h>

#include <cmath>

#include "hf/core/Error.h"
#include "hf/core/Intrinsics.h"
#include "hf/core/Pose.h"

namespace hf {
namespace {

TEST(Intrinsics, ProjectInvertsBackProject) {
  const Intrinsics k = Intrinsics::kinectV1();
  float x, y, u, v;
  k.backProject(100.25f, 400.5f, 2.0f, x, y);
  k.project(x, y, 2.0f, u, v);
  EXPECT_NEAR(u, 100.25f, 1e-4f);
  EXPECT_NEAR(v, 400.5f, 1e-4f);
  k.project(0, 0, 1, u, v);
  EXPECT_FLOAT_EQ(u, 319.5f);
  EXPECT_FLOAT_EQ(v, 239.5f);
}

TEST(Intrinsics, PyramidLevelKeepsTheImageCentreAtTheCentre) {
  const Intrinsics level2 = Intrinsics::kinectV1().pyramidLevel(2);
  EXPECT_EQ(level2.width, 160);
  EXPECT_EQ(level2.height, 120);
  EXPECT_FLOAT_EQ(level2.fx, 525.0f / 4);
  EXPECT_FLOAT_EQ(level2.cx, 79.5f);
  EXPECT_FLOAT_EQ(level2.cy, 59.5f);
}

TEST(Intrinsics, ValidateRejectsNonFiniteOrNonPositive) {
  Intrinsics k;
  EXPECT_NO_THROW(k.validate("camera.json"));
  k.fx = std::nanf("");
  EXPECT_THROW(k.validate("camera.json"), Error);
  k = Intrinsics{};
  k.fy = -1;
  EXPECT_THROW(k.validate("camera.json"), Error);
  k = Intrinsics{};
  k.width = 0;
  try {
    k.validate("camera.json");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("camera.json"), std::string::npos);
  }
}

TEST(Pose, TumRoundTripNormalisesTheQuaternion) {
  const Pose pose = poseFromTum(1, 2, 3, 0, 0, 2 * std::sin(0.25f), 2 * std::cos(0.25f));
  const auto tum = poseToTum(pose);
  EXPECT_FLOAT_EQ(tum[0], 1);
  EXPECT_FLOAT_EQ(tum[2], 3);
  EXPECT_NEAR(tum[5], std::sin(0.25f), 1e-6f);
  EXPECT_NEAR(tum[6], std::cos(0.25f), 1e-6f);
}

TEST(Pose, NanOrZeroQuaternionIsAnErrorNamingTheContext) {
  try {
    poseFromTum(0, std::nanf(""), 0, 0, 0, 0, 1, "groundtruth.txt line 4");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("groundtruth.txt line 4"), std::string::npos);
  }
  EXPECT_THROW(poseFromTum(0, 0, 0, 0, 0, 0, 0), Error);
}

TEST(Pose, MatrixMustBeRigid) {
  std::array<double, 16> m = {0, -1, 0, 1, 1, 0, 0, 2, 0, 0, 1, 3, 0, 0, 0, 1};
  const Pose pose = poseFromMatrix(m);
  EXPECT_NEAR((pose * Eigen::Vector3f(1, 0, 0) - Eigen::Vector3f(1, 3, 3)).norm(), 0, 1e-6f);
  m[0] = 2;  // scaled
  EXPECT_THROW(poseFromMatrix(m), Error);
  m[0] = 0;
  m[15] = 2;
  EXPECT_THROW(poseFromMatrix(m), Error);
  m[15] = 1;
  m[5] = std::numeric_limits<double>::infinity();
  EXPECT_THROW(poseFromMatrix(m), Error);
}

TEST(Pose, QuaternionHalfSpaceAndAngles) {
  const Eigen::Matrix3f r = Eigen::AngleAxisf(3.0f, Eigen::Vector3f::UnitZ()).toRotationMatrix();
  const auto q = quaternionXyzwPositive(r);
  EXPECT_GE(q[3], 0.0f);
  const Eigen::Quaternionf a(Eigen::AngleAxisf(0.3f, Eigen::Vector3f::UnitX()));
  const Eigen::Quaternionf b(Eigen::AngleAxisf(0.8f, Eigen::Vector3f::UnitX()));
  EXPECT_NEAR(rotationAngle(a, b), 0.5f, 1e-5f);
  EXPECT_NEAR(rotationAngle(a, Eigen::Quaternionf(-a.coeffs())), 0.0f, 1e-3f);
}

TEST(Rigid3f, AppliesLikeThePose) {
  Pose pose = Pose::Identity();
  pose.linear() = Eigen::AngleAxisf(0.7f, Eigen::Vector3f(1, 2, 3).normalized()).toRotationMatrix();
  pose.translation() = Eigen::Vector3f(0.1f, -0.2f, 0.3f);
  const Rigid3f rigid = Rigid3f::fromPose(pose);
  float x, y, z;
  rigid.apply(1, 2, 3, x, y, z);
  const Eigen::Vector3f expected = pose * Eigen::Vector3f(1, 2, 3);
  EXPECT_NEAR(x, expected.x(), 1e-6f);
  EXPECT_NEAR(y, expected.y(), 1e-6f);
  EXPECT_NEAR(z, expected.z(), 1e-6f);
}

}  // namespace
}  // namespace hf
