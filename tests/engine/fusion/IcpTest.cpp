// The ICP reduction against normal equations built directly with Eigen, its
// independence of the thread count, and pose recovery from a known offset.

#include <gtest/gtest.h>

#include <omp.h>

#include <cmath>
#include <vector>

#include "FusionTestScene.h"
#include "fusion/FusionBackends.h"
#include "hf/fusion/KinectFusion.h"

namespace hf::fusion {
namespace {

using namespace detail;

constexpr int kW = 48, kH = 36;

struct Maps {
  std::vector<Float3> liveV, liveN, modelV, modelN;
  IcpParams params;
};

// Model: a corner of three planes seen from the model camera (world = model camera);
// live: the same points seen from a camera moved by `offset`, some normals perturbed.
Maps makeMaps(const Pose& liveFromWorld) {
  Maps m;
  const float f = 40.0f, c0 = 23.5f, c1 = 17.5f;
  m.modelV.resize(kW * kH);
  m.modelN.resize(kW * kH);
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x) {
      const Eigen::Vector3f ray((x - c0) / f, (y - c1) / f, 1.0f);
      Eigen::Vector3f n;
      float t;
      if (x < kW / 3) {
        n = Eigen::Vector3f(1, 0, -0.3f).normalized();
        t = n.dot(Eigen::Vector3f(-0.4f, 0, 1.5f)) / n.dot(ray);
      } else if (y < kH / 2) {
        n = Eigen::Vector3f(0, 0, -1);
        t = 1.6f;
      } else {
        n = Eigen::Vector3f(0, -1, -0.4f).normalized();
        t = n.dot(Eigen::Vector3f(0, 0.3f, 1.5f)) / n.dot(ray);
      }
      m.modelV[y * kW + x] = Float3::fromEigen(t * ray);
      m.modelN[y * kW + x] = Float3::fromEigen(n);
    }
  m.liveV.resize(kW * kH);
  m.liveN.resize(kW * kH);
  for (int i = 0; i < kW * kH; ++i) {
    m.liveV[i] = Float3::fromEigen(liveFromWorld * m.modelV[i].toEigen());
    m.liveN[i] = Float3::fromEigen(liveFromWorld.linear() * m.modelN[i].toEigen());
  }
  m.liveV[7] = Float3::invalid();
  m.liveN[100] = Float3{0, 1, 0};  // rejected by the angle test
  m.params.modelFromWorld = Rigid3f::fromPose(Pose::Identity());
  m.params.fx = m.params.fy = f;
  m.params.cx = c0;
  m.params.cy = c1;
  m.params.modelWidth = m.params.liveWidth = kW;
  m.params.modelHeight = m.params.liveHeight = kH;
  m.params.distanceThreshold = 0.1f;
  m.params.cosAngleThreshold = std::cos(0.35f);
  return m;
}

// The reduction against normal equations built directly, each pair weighted by
// (1 m / z)^3 (z its live depth) when depthWeights and by min(1, huber / |r|) when huber > 0.
void expectReductionMatchesDirect(bool depthWeights, float huber) {
  Pose liveFromWorld = Pose::Identity();
  liveFromWorld.translation() = Eigen::Vector3f(0.01f, -0.005f, 0.02f);
  Maps m = makeMaps(liveFromWorld);
  m.params.depthWeights = depthWeights;
  m.params.huber = huber;
  const Pose estimate = Pose::Identity();  // T_world_live guess: off by the offset
  m.params.worldFromLive = Rigid3f::fromPose(estimate);
  double sums[kIcpTerms];
  icpReduce(Device::cpu(), m.params, m.liveV.data(), m.liveN.data(), m.modelV.data(), m.modelN.data(), nullptr, sums);

  Eigen::Matrix<double, 6, 6> A = Eigen::Matrix<double, 6, 6>::Zero();
  Eigen::Matrix<double, 6, 1> b = Eigen::Matrix<double, 6, 1>::Zero();
  double count = 0, r2 = 0;
  for (int i = 0; i < kW * kH; ++i) {
    if (!m.liveV[i].valid()) continue;
    const Eigen::Vector3d p = (estimate * m.liveV[i].toEigen()).cast<double>();
    const Eigen::Vector3d pn = (estimate.linear() * m.liveN[i].toEigen()).cast<double>();
    const int u = int(std::floor(m.params.fx * p.x() / p.z() + m.params.cx + 0.5));
    const int v = int(std::floor(m.params.fy * p.y() / p.z() + m.params.cy + 0.5));
    if (u < 0 || v < 0 || u >= kW || v >= kH) continue;
    const Eigen::Vector3d q = m.modelV[v * kW + u].toEigen().cast<double>();
    const Eigen::Vector3d n = m.modelN[v * kW + u].toEigen().cast<double>();
    if ((p - q).norm() > 0.1 || pn.dot(n) < std::cos(0.35)) continue;
    const double r = n.dot(p - q);
    Eigen::Matrix<double, 6, 1> J;
    J << p.cross(n), n;
    const double z = m.liveV[i].z;
    double w = depthWeights ? 1.0 / (z * z * z) : 1.0;
    if (huber > 0.0f && std::abs(r) > huber) w *= huber / std::abs(r);
    A += w * J * J.transpose();
    b -= w * J * r;
    count += 1;
    r2 += r * r;
  }
  ASSERT_GT(count, kW * kH / 2);
  EXPECT_EQ(sums[27], count);
  EXPECT_NEAR(sums[28], r2, 1e-6 * r2 + 1e-12);
  int k = 0;
  for (int i = 0; i < 6; ++i)
    for (int j = i; j < 6; ++j, ++k) EXPECT_NEAR(sums[k], A(i, j), 1e-5 * (std::abs(A(i, j)) + 1.0)) << i << j;
  for (int i = 0; i < 6; ++i) EXPECT_NEAR(sums[21 + i], b(i), 1e-5 * (std::abs(b(i)) + 1e-3)) << i;
}

TEST(Icp, ReductionEqualsNormalEquationsBuiltDirectly) { expectReductionMatchesDirect(false, 0.0f); }

TEST(Icp, DepthAndHuberWeightsScaleEachPairsNormalEquations) {
  expectReductionMatchesDirect(true, 0.0f);
  expectReductionMatchesDirect(true, 0.004f);  // below most of the residuals here
}

TEST(Icp, ReductionIsBitIdenticalForAnyThreadCount) {
  Pose liveFromWorld = Pose::Identity();
  liveFromWorld.translation() = Eigen::Vector3f(0.02f, 0.01f, -0.01f);
  Maps m = makeMaps(liveFromWorld);
  double one[kIcpTerms], two[kIcpTerms];
  const int threads = omp_get_max_threads();
  omp_set_num_threads(1);
  icpReduce(Device::cpu(), m.params, m.liveV.data(), m.liveN.data(), m.modelV.data(), m.modelN.data(), nullptr, one);
  omp_set_num_threads(3);
  icpReduce(Device::cpu(), m.params, m.liveV.data(), m.liveN.data(), m.modelV.data(), m.modelN.data(), nullptr, two);
  omp_set_num_threads(threads);
  for (int k = 0; k < kIcpTerms; ++k) EXPECT_EQ(one[k], two[k]) << k;
}

TEST(Icp, TrackingRecoversAKnownOffsetFromTheModel) {
  const synth::RenderScene scene = test::makeTestScene();
  const Intrinsics k = Intrinsics::kinectV1().resized(160, 120);
  const Pose first = synth::lookAt({1.6f, 0.4f, 1.3f}, test::kTarget);
  Pose second = first;
  second.translation() += Eigen::Vector3f(0.03f, -0.02f, 0.01f);
  second.linear() = (Eigen::AngleAxisf(0.03f, Eigen::Vector3f::UnitZ()) * first.linear()).eval();
  FusionOptions options = test::testOptions();
  KinectFusion fusion(k, options);
  fusion.integrateAtPose(test::renderFrame(scene, k, first, 0), first);
  const TrackingResult result = fusion.processFrame(test::renderFrame(scene, k, second, 1));
  ASSERT_EQ(result.state, TrackingState::Tracked) << result.message;
  EXPECT_LT(test::translationError(result.pose, second), 0.002f);
  EXPECT_LT(test::rotationErrorDegrees(result.pose, second), 0.1f);
  EXPECT_NEAR(result.motionTranslation, (second.translation() - first.translation()).norm(), 0.002f);
  EXPECT_GT(result.inliers, 1000);
  EXPECT_LT(result.residualRms, 0.005f);
}

}  // namespace
}  // namespace hf::fusion
