// The Kinect v1 noise model: each effect alone, against its definition.

#include <gtest/gtest.h>

#include <cmath>

#include "TestSupport.h"
#include "hf/synth/KinectNoiseModel.h"
#include "hf/synth/ProceduralMeshes.h"
#include "hf/synth/Renderer.h"
#include "hf/synth/Trajectory.h"

namespace hf::synth {
namespace {

const Intrinsics kCamera = Intrinsics::kinectV1().resized(160, 120);

// A camera facing the +x wall of a plain room from `distance` metres.
// The room is tall and wide enough that only that wall is in view.
RenderResult wallAt(float distance, RenderScene& scene) {
  Room room;
  room.size = {12.0f, 12.0f, 8.0f};
  scene.setRoom(room);
  scene.build();
  return render(scene, kCamera, lookAt({6.0f - distance, 0.0f, 4.0f}, {6.0f, 0.0f, 4.0f}));
}

struct Statistics {
  double mean = 0.0, sigma = 0.0;
  std::int64_t count = 0, missing = 0;
};

Statistics depthError(const KinectNoiseModel& model, const RenderResult& clean, int frames) {
  double sum = 0.0, sum2 = 0.0;
  Statistics s;
  Image<float> noisy;
  for (int f = 0; f < frames; ++f) {
    model.applyDepth(clean, kCamera, f, noisy);
    for (int y = 10; y < kCamera.height - 10; ++y)
      for (int x = 10; x < kCamera.width - 10; ++x) {
        if (noisy(x, y) == 0.0f) {
          ++s.missing;
          continue;
        }
        const double e = double(noisy(x, y)) - double(clean.depth(x, y));
        sum += e;
        sum2 += e * e;
        ++s.count;
      }
  }
  s.mean = sum / double(s.count);
  s.sigma = std::sqrt(sum2 / double(s.count) - s.mean * s.mean);
  return s;
}

KinectNoiseParameters axialOnly(bool quantisation) {
  KinectNoiseParameters p = KinectNoiseParameters::none();
  p.axial.enabled = true;
  p.quantisation.enabled = quantisation;
  return p;
}

class AxialNoiseAt : public ::testing::TestWithParam<float> {};

TEST_P(AxialNoiseAt, StandardDeviationIsTheModelsWithin10PercentWithQuantisation) {
  const float z = GetParam();
  RenderScene scene;
  const RenderResult clean = wallAt(z, scene);
  const KinectNoiseModel model(axialOnly(true), 11);
  const Statistics s = depthError(model, clean, 4);
  EXPECT_EQ(s.missing, 0);
  EXPECT_NEAR(s.sigma, model.axialSigma(z), 0.1 * model.axialSigma(z)) << "z = " << z;
  EXPECT_LT(std::abs(s.mean), 0.1 * model.axialSigma(z));
}

TEST_P(AxialNoiseAt, StandardDeviationIsTheModelsWithin10PercentWithoutQuantisation) {
  const float z = GetParam();
  RenderScene scene;
  const RenderResult clean = wallAt(z, scene);
  const KinectNoiseModel model(axialOnly(false), 12);
  const Statistics s = depthError(model, clean, 4);
  EXPECT_NEAR(s.sigma, model.axialSigma(z), 0.1 * model.axialSigma(z)) << "z = " << z;
}

std::string depthName(const ::testing::TestParamInfo<float>& param) { return std::to_string(int(param.param)) + "m"; }
INSTANTIATE_TEST_SUITE_P(Depths, AxialNoiseAt, ::testing::Values(1.0f, 2.0f, 3.0f), depthName);

TEST(KinectNoiseModel, AxialSigmaIsNguyensModel) {
  const KinectNoiseModel model(KinectNoiseParameters{}, 1);
  EXPECT_NEAR(model.axialSigma(1.0f), 0.0012f + 0.0019f * 0.36f, 1e-7f);
  EXPECT_NEAR(model.axialSigma(3.0f), 0.0012f + 0.0019f * 6.76f, 1e-7f);
}

TEST(KinectNoiseModel, QuantisedDepthsLieOnTheEighthPixelDisparityGrid) {
  RenderScene scene;
  const RenderResult clean = wallAt(2.3f, scene);
  KinectNoiseParameters p = KinectNoiseParameters::none();
  p.quantisation.enabled = true;
  const KinectNoiseModel model(p, 1);
  Image<float> noisy;
  model.applyDepth(clean, kCamera, 0, noisy);
  const double fb = 580.0 * 0.075;
  for (int y = 0; y < kCamera.height; y += 7)
    for (int x = 0; x < kCamera.width; x += 7) {
      const double steps = 8.0 * fb / double(noisy(x, y));
      ASSERT_NEAR(steps, std::round(steps), 1e-3) << x << "," << y;
      ASSERT_LE(std::abs(noisy(x, y) - 2.3f), 0.5f * model.quantisationStep(2.3f) + 1e-5f);
    }
}

TEST(KinectNoiseModel, NoDepthOutsideTheRange) {
  KinectNoiseParameters p = KinectNoiseParameters::none();
  p.range.enabled = true;
  const KinectNoiseModel model(p, 1);
  for (float z : {0.45f, 4.2f}) {
    RenderScene scene;
    const RenderResult clean = wallAt(z, scene);
    Image<float> noisy;
    model.applyDepth(clean, kCamera, 0, noisy);
    const Statistics s = depthError(model, clean, 1);
    EXPECT_EQ(s.count, 0) << "z = " << z;
  }
  RenderScene scene;
  const RenderResult inside = wallAt(3.9f, scene);
  EXPECT_EQ(depthError(model, inside, 1).missing, 0);
}

TEST(KinectNoiseModel, NoDepthAtGrazingAngles) {
  RenderScene scene;
  Room room;
  room.size = {12.0f, 12.0f, 3.0f};
  scene.setRoom(room);
  scene.build();
  // Looking along the floor from low down: the far floor is seen nearly edge-on.
  const RenderResult clean = render(scene, kCamera, lookAt({-5.5f, 0.0f, 0.3f}, {0.0f, 0.0f, 0.0f}));
  KinectNoiseParameters p = KinectNoiseParameters::none();
  p.grazing.enabled = true;
  const KinectNoiseModel model(p, 1);
  Image<float> noisy;
  model.applyDepth(clean, kCamera, 0, noisy);
  const float limit = std::cos(80.0f * 3.14159265f / 180.0f);
  int grazing = 0;
  for (int y = 0; y < kCamera.height; ++y)
    for (int x = 0; x < kCamera.width; ++x) {
      if (clean.depth(x, y) == 0.0f) continue;
      const bool steep = clean.incidenceCos(x, y) < limit;
      grazing += steep;
      ASSERT_EQ(noisy(x, y) == 0.0f, steep) << x << "," << y;
    }
  EXPECT_GT(grazing, 50);
}

TEST(KinectNoiseModel, ProjectorShadowIsABandLeftOfAnOccluderOfTheExpectedWidth) {
  RenderScene scene;
  Room room;
  room.size = {8.0f, 8.0f, 3.0f};
  scene.setRoom(room);
  // A pole 1 m in front of the camera, the wall 3 m away.
  scene.addMesh(makeBox({1.0f, -0.05f, 0.0f}, {1.1f, 0.05f, 3.0f}, Material{}), Eigen::Affine3f::Identity(), 1, 1);
  scene.build();
  const RenderResult clean = render(scene, kCamera, lookAt({0.0f, 0.0f, 1.5f}, {1.0f, 0.0f, 1.5f}));
  KinectNoiseParameters p = KinectNoiseParameters::none();
  p.shadow.enabled = true;
  const KinectNoiseModel model(p, 1);
  Image<float> noisy;
  model.applyDepth(clean, kCamera, 0, noisy);
  const int y = kCamera.height / 2;
  int left = kCamera.width, right = -1, shadow = 0, shadowFrom = -1;
  for (int x = 0; x < kCamera.width; ++x)
    if (clean.instanceId(x, y) == 1) left = std::min(left, x), right = std::max(right, x);
  ASSERT_LT(left, right);
  for (int x = 0; x < kCamera.width; ++x) {
    const bool missing = noisy(x, y) == 0.0f;
    if (missing) {
      ++shadow;
      if (shadowFrom < 0) shadowFrom = x;
      EXPECT_LT(x, left) << "shadow pixel right of the occluder's left edge";
    }
  }
  // Width fx b (1 / z_near - 1 / z_far) pixels.
  const float expected = kCamera.fx * 0.075f * (1.0f / 1.0f - 1.0f / 4.0f);
  EXPECT_NEAR(float(shadow), expected, 1.5f);
  EXPECT_EQ(shadowFrom + shadow, left);
}

TEST(KinectNoiseModel, EdgeDropoutsHappenOnlyNearDepthEdges) {
  RenderScene scene;
  Room room;
  room.size = {5.0f, 12.0f, 8.0f};
  scene.setRoom(room);
  scene.addMesh(makeBox({1.5f, -0.3f, 3.5f}, {1.6f, 0.3f, 4.5f}, Material{}), Eigen::Affine3f::Identity(), 1, 1);
  scene.build();
  const RenderResult clean = render(scene, kCamera, lookAt({0.0f, 0.0f, 4.0f}, {1.0f, 0.0f, 4.0f}));
  KinectNoiseParameters p = KinectNoiseParameters::none();
  p.edgeDropout.enabled = true;
  const KinectNoiseModel model(p, 3);
  Image<float> noisy;
  model.applyDepth(clean, kCamera, 0, noisy);
  int dropped = 0;
  for (int y = 0; y < kCamera.height; ++y)
    for (int x = 0; x < kCamera.width; ++x) {
      if (noisy(x, y) != 0.0f) continue;
      ++dropped;
      // Edge pixels touch the discontinuity; dropouts reach 2 pixels beyond them.
      bool nearEdge = false;
      for (int dy = -3; dy <= 3; ++dy)
        for (int dx = -3; dx <= 3; ++dx)
          if (clean.depth.view().contains(x + dx, y + dy) &&
              clean.instanceId(x + dx, y + dy) != clean.instanceId(x, y))
            nearEdge = true;
      EXPECT_TRUE(nearEdge) << x << "," << y;
    }
  EXPECT_GT(dropped, 10);
}

TEST(KinectNoiseModel, OffMeansTheRenderUnchanged) {
  RenderScene scene;
  const RenderResult clean = wallAt(2.0f, scene);
  const KinectNoiseModel model(KinectNoiseParameters::none(), 5);
  Image<float> depth;
  model.applyDepth(clean, kCamera, 0, depth);
  EXPECT_TRUE(depth == clean.depth);
  Image<Rgb8> colour, truth;
  model.applyColour(clean.radiance, 0, 0.0, colour);
  encodeSrgb(clean.radiance, truth);
  EXPECT_TRUE(colour == truth);
}

TEST(KinectNoiseModel, SameFrameSameNoiseOtherFrameOtherNoise) {
  RenderScene scene;
  const RenderResult clean = wallAt(2.0f, scene);
  const KinectNoiseModel model(KinectNoiseParameters{}, 5);
  Image<float> a, b, c;
  model.applyDepth(clean, kCamera, 3, a);
  model.applyDepth(clean, kCamera, 3, b);
  model.applyDepth(clean, kCamera, 4, c);
  EXPECT_TRUE(a == b);
  EXPECT_FALSE(a == c);
}

TEST(KinectNoiseModel, ColourNoiseHasTheModelsStandardDeviation) {
  Image<Eigen::Vector3f> grey(120, 100, Eigen::Vector3f::Constant(0.2f));
  KinectNoiseParameters p = KinectNoiseParameters::none();
  p.colourNoise.enabled = true;
  const KinectNoiseModel model(p, 9);
  Image<Rgb8> out;
  model.applyColour(grey, 0, 0.0, out);
  double sum = 0, sum2 = 0;
  for (int y = 0; y < 100; ++y)
    for (int x = 0; x < 120; ++x) {
      const double v = srgbToLinear(float(out(x, y).g) / 255.0f);
      sum += v;
      sum2 += v * v;
    }
  const double n = 12000, mean = sum / n, sigma = std::sqrt(sum2 / n - mean * mean);
  const double expected = std::sqrt(0.004 * 0.004 + 0.0005 * 0.2);
  EXPECT_NEAR(mean, 0.2, 0.003);
  EXPECT_NEAR(sigma, expected, 0.15 * expected);  // 8-bit rounding adds a little
}

TEST(KinectNoiseModel, ExposureVariesSmoothlyAroundOne) {
  const KinectNoiseModel model(KinectNoiseParameters{}, 2);
  double logSum = 0;
  float previous = model.exposureGain(0.0);
  for (int i = 1; i <= 600; ++i) {
    const float gain = model.exposureGain(0.1 * i);
    EXPECT_LT(std::abs(gain - previous), 0.05f);  // 0.1 s apart: no jumps
    logSum += std::log2(gain);
    previous = gain;
  }
  EXPECT_NEAR(logSum / 600, 0.0, 0.1);
}

TEST(KinectNoiseModel, RejectsParametersOutOfRange) {
  KinectNoiseParameters p;
  p.range.minMetres = 5.0f;
  EXPECT_THROW(KinectNoiseModel(p, 1), Error);
  p = KinectNoiseParameters{};
  p.edgeDropout.probability = 1.5f;
  EXPECT_THROW(KinectNoiseModel(p, 1), Error);
}

}  // namespace
}  // namespace hf::synth
