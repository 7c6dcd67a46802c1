// Bad input gives a clear state or error and never corrupts the model: frames without
// depth, of the wrong size, with NaN depth, sudden jumps, an impossible volume, bad options.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "FusionTestScene.h"
#include "TestSupport.h"
#include "fusion/Buffer.h"
#include "hf/fusion/KinectFusion.h"

namespace hf::fusion {
namespace {

const Intrinsics kCamera = Intrinsics::kinectV1().resized(160, 120);

struct Fixture {
  synth::RenderScene scene = test::makeTestScene();
  std::vector<Pose> poses = test::orbitPoses(60);
  FusionOptions options = [this] {
    FusionOptions o = test::testOptions();
    o.initialPose = poses[0];
    return o;
  }();
  io::Frame frame(int i) { return test::renderFrame(scene, kCamera, poses[std::size_t(i)], i); }
};

TEST(BadInput, AFrameWithoutDepthIsLostAndLeavesTheModelUnchanged) {
  Fixture f;
  KinectFusion fusion(kCamera, f.options);
  fusion.processFrame(f.frame(0));
  const RaycastImages before = fusion.raycast(f.poses[0], kCamera);
  io::Frame empty = f.frame(1);
  empty.depth.fill(0.0f);
  const TrackingResult result = fusion.processFrame(empty);
  EXPECT_EQ(result.state, TrackingState::Lost);
  EXPECT_EQ(result.reason, LostReason::NoDepth);
  EXPECT_FALSE(result.integrated);
  EXPECT_NE(result.message.find("no depth"), std::string::npos) << result.message;
  EXPECT_TRUE(result.pose.isApprox(f.poses[0]));
  EXPECT_EQ(fusion.raycast(f.poses[0], kCamera).depth, before.depth);
  // The next good frame is tracked again.
  EXPECT_EQ(fusion.processFrame(f.frame(2)).state, TrackingState::Tracked);
}

TEST(BadInput, AFrameOfAnotherSizeIsAnErrorNamingBothSizes) {
  Fixture f;
  KinectFusion fusion(kCamera, f.options);
  fusion.processFrame(f.frame(0));
  io::Frame wrong = f.frame(1);
  wrong.depth = Image<float>(80, 60, 1.0f);
  try {
    fusion.processFrame(wrong);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("80x60"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("160x120"), std::string::npos) << e.what();
  }
  io::Frame badColour = f.frame(1);
  badColour.color = Image<Rgb8>(10, 10);
  EXPECT_THROW(fusion.processFrame(badColour), Error);
  EXPECT_EQ(fusion.processFrame(f.frame(1)).state, TrackingState::Tracked);
}

TEST(BadInput, NaNAndInfiniteDepthCountAsMissing) {
  Fixture f;
  KinectFusion fusion(kCamera, f.options);
  fusion.processFrame(f.frame(0));
  io::Frame frame = f.frame(1);
  for (int y = 0; y < frame.depth.height(); ++y)
    for (int x = 0; x < frame.depth.width(); x += 3)
      frame.depth(x, y) = (x + y) % 2 ? std::numeric_limits<float>::quiet_NaN() : std::numeric_limits<float>::infinity();
  const TrackingResult result = fusion.processFrame(frame);
  EXPECT_EQ(result.state, TrackingState::Tracked) << result.message;
  EXPECT_LT(test::translationError(result.pose, f.poses[1]), 0.005f);
  const RaycastImages view = fusion.raycast(result.pose, kCamera);
  for (int y = 0; y < view.depth.height(); ++y)
    for (int x = 0; x < view.depth.width(); ++x) ASSERT_TRUE(std::isfinite(view.depth(x, y)));
  EXPECT_GT(view.hitCount(), kCamera.width * kCamera.height / 2);
}

TEST(BadInput, SuddenJumpsAreTrackedOrReportedNeverSilentDrift) {
  // Keep 10 frames, drop 10, keep 10, ...: the camera jumps by ten frames of motion.
  Fixture f;
  KinectFusion fusion(kCamera, f.options);
  int tracked = 0;
  for (int i = 0; i < 60; ++i) {
    if ((i / 10) % 2 == 1) continue;
    const TrackingResult result = fusion.processFrame(f.frame(i));
    if (result.state == TrackingState::Tracked) {
      ++tracked;
      // The tracker's own evidence is printed on failure: a silent drift usually passes the
      // inlier test only just (see minInlierFraction).
      EXPECT_LT(test::translationError(result.pose, f.poses[std::size_t(i)]), 0.01f)
          << "frame " << i << ": " << result.inliers << " inliers of " << result.validPixels
          << " valid pixels, residual " << result.residualRms << " m, motion " << result.motionTranslation << " m";
    } else if (result.state == TrackingState::Lost) {
      EXPECT_NE(result.reason, LostReason::None);
      EXPECT_FALSE(result.message.empty());
    }
  }
  EXPECT_GE(tracked, 25);
}

TEST(BadInput, ImplausibleMotionIsReportedAndTheLastGoodPoseKept) {
  Fixture f;
  f.options.maxTranslation = 0.005f;  // the orbit moves more than this per frame
  KinectFusion fusion(kCamera, f.options);
  fusion.processFrame(f.frame(0));
  const TrackingResult result = fusion.processFrame(f.frame(6));
  EXPECT_EQ(result.state, TrackingState::Lost);
  EXPECT_EQ(result.reason, LostReason::ImplausibleMotion) << result.message;
  EXPECT_TRUE(fusion.pose().isApprox(f.poses[0]));
}

TEST(BadInput, ResetAfterLostFramesRestartsTheModel) {
  Fixture f;
  f.options.resetAfterLostFrames = 2;
  KinectFusion fusion(kCamera, f.options);
  fusion.processFrame(f.frame(0));
  io::Frame empty = f.frame(1);
  empty.depth.fill(0.0f);
  EXPECT_EQ(fusion.processFrame(empty).state, TrackingState::Lost);
  io::Frame far = f.frame(2);
  for (int y = 0; y < far.depth.height(); ++y)
    for (int x = 0; x < far.depth.width(); ++x) far.depth(x, y) = 0.5f + 0.01f * float(x % 7);  // no match
  const TrackingResult result = fusion.processFrame(far);
  EXPECT_EQ(result.state, TrackingState::Reset) << result.message;
  EXPECT_TRUE(result.integrated);
  fusion.reset();
  EXPECT_TRUE(fusion.empty());
  EXPECT_EQ(fusion.processFrame(f.frame(3)).state, TrackingState::First);
}

TEST(BadInput, AVolumeThatCannotBeAllocatedSaysHowMuchWasAskedFor) {
  FusionOptions options;
  options.voxelsPerSide = 2048;
  if (volumeBytes(2048, true) <= detail::hostPhysicalMemory())
    GTEST_SKIP() << "this machine has room for a 2048^3 volume";
  try {
    KinectFusion fusion(kCamera, options);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("MiB"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("2048^3"), std::string::npos) << e.what();
  }
}

TEST(BadInput, OptionsOutOfRangeAreErrorsNamingTheField) {
  auto message = [](FusionOptions o) {
    try {
      KinectFusion fusion(kCamera, o);
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  FusionOptions o;
  o.volumeSize = -1.0f;
  EXPECT_NE(message(o).find("volumeSize"), std::string::npos);
  o = FusionOptions{};
  o.voxelsPerSide = 4;
  EXPECT_NE(message(o).find("voxelsPerSide"), std::string::npos);
  o = FusionOptions{};
  o.icpIterations = {0, 0, 0};
  EXPECT_NE(message(o).find("icpIterations"), std::string::npos);
  o = FusionOptions{};
  o.truncation = 0.001f;
  EXPECT_NE(message(o).find("truncation"), std::string::npos);
  EXPECT_FLOAT_EQ(FusionOptions{}.effectiveTruncation(), 4.0f * 2.0f / 256.0f);
}

TEST(BadInput, CudaWithoutCudaIsAnError) {
  if (cudaBuilt()) GTEST_SKIP() << "this build has CUDA";
  EXPECT_THROW(Device::cuda(0), Error);
}

}  // namespace
}  // namespace hf::fusion
