// KinectFusion end to end on a synthetic orbit with exact ground truth: tracking
// accuracy with and without Kinect noise, the per-frame states, determinism.

#include <gtest/gtest.h>

#include "FusionTestScene.h"
#include "TestSupport.h"
#include "hf/fusion/KinectFusion.h"

namespace hf::fusion {
namespace {

using test::orbitPoses;
using test::renderFrame;

Intrinsics smallKinect() { return Intrinsics::kinectV1().resized(160, 120); }

struct RunResult {
  std::vector<TrackingResult> results;
  float maxTranslationError = 0.0f, rmsTranslationError = 0.0f, maxRotationError = 0.0f;
};

RunResult runOrbit(int frames, bool noisy, const Device& device = Device::cpu()) {
  const synth::RenderScene scene = test::makeTestScene();
  const Intrinsics k = smallKinect();
  const std::vector<Pose> poses = orbitPoses(frames);
  FusionOptions options = test::testOptions();
  options.initialPose = poses[0];
  KinectFusion fusion(k, options, device);
  synth::KinectNoiseModel noise(synth::KinectNoiseParameters{}, 3);
  RunResult run;
  double sum2 = 0.0;
  for (int i = 0; i < frames; ++i) {
    const io::Frame frame = renderFrame(scene, k, poses[std::size_t(i)], i, noisy ? &noise : nullptr);
    const TrackingResult result = fusion.processFrame(frame);
    run.results.push_back(result);
    const float e = test::translationError(result.pose, poses[std::size_t(i)]);
    run.maxTranslationError = std::max(run.maxTranslationError, e);
    run.maxRotationError = std::max(run.maxRotationError, test::rotationErrorDegrees(result.pose, poses[std::size_t(i)]));
    sum2 += double(e) * e;
  }
  run.rmsTranslationError = float(std::sqrt(sum2 / frames));
  return run;
}

TEST(KinectFusionTracking, NoiseFreeOrbitIsTrackedToAFewMillimetres) {
  const RunResult run = runOrbit(30, false);
  EXPECT_EQ(run.results[0].state, TrackingState::First);
  for (std::size_t i = 1; i < run.results.size(); ++i)
    EXPECT_EQ(run.results[i].state, TrackingState::Tracked) << run.results[i].message;
  EXPECT_LT(run.maxTranslationError, 0.005f);
  EXPECT_LT(run.maxRotationError, 0.3f);
}

TEST(KinectFusionTracking, NoisyOrbitStaysWithinOneCentimetre) {
  const RunResult run = runOrbit(40, true);
  for (std::size_t i = 1; i < run.results.size(); ++i)
    EXPECT_EQ(run.results[i].state, TrackingState::Tracked) << run.results[i].message;
  EXPECT_LT(run.rmsTranslationError, 0.01f);
  EXPECT_LT(run.maxRotationError, 1.0f);
}

}  // namespace
}  // namespace hf::fusion
