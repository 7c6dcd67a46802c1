// Tracking failure is a per-frame state, never silent drift: a view that leaves the pose
// undetermined (a floor and nothing else: sliding along it and turning about its normal
// move no point off the plane) is reported Lost / Degenerate with its pose standard
// deviation, while a well-constrained view (the room of FusionTestScene.h) is not.

#include <gtest/gtest.h>

#include <cmath>

#include "FusionTestScene.h"
#include "hf/fusion/KinectFusion.h"

namespace hf::fusion {
namespace {

const Intrinsics kCamera = Intrinsics::kinectV1().resized(160, 120);

// A 20 m x 20 m floor slab, nothing else (no room: rays that miss it see nothing).
synth::RenderScene floorScene() {
  synth::RenderScene scene;
  synth::Material grey;
  scene.addMesh(synth::makeBox({-10.0f, -10.0f, -0.1f}, {10.0f, 10.0f, 0.0f}, grey), Eigen::Affine3f::Identity(), 1, 1);
  scene.build();
  return scene;
}

FusionOptions optionsAt(const Pose& start) {
  FusionOptions options;
  options.volumeSize = 3.0f;
  options.voxelsPerSide = 128;
  Pose volume = Pose::Identity();
  volume.translation() = Eigen::Vector3f(-0.5f, -1.5f, -1.0f);
  options.volumePose = volume;
  options.initialPose = start;
  return options;
}

TEST(DegenerateTracking, AFloorAloneSeenAfterASlideIsLostAsDegenerate) {
  // Exact depth: the normals are the plane's, the in-plane directions unconstrained (the
  // formal std alone misses it: with sigma that small it is no larger than a room's).
  const synth::RenderScene scene = floorScene();
  const Pose first = synth::lookAt({0.0f, 0.0f, 1.2f}, {0.3f, 0.0f, 0.0f});
  const Pose slid = synth::lookAt({0.0f, 0.02f, 1.2f}, {0.3f, 0.02f, 0.0f});  // 2 cm sideways along the floor
  KinectFusion fusion(kCamera, optionsAt(first));
  EXPECT_EQ(fusion.processFrame(test::renderFrame(scene, kCamera, first, 0)).state, TrackingState::First);
  const TrackingResult result = fusion.processFrame(test::renderFrame(scene, kCamera, slid, 1));
  EXPECT_EQ(result.state, TrackingState::Lost) << "pose std " << result.poseStdTranslation << " m";
  EXPECT_EQ(result.reason, LostReason::Degenerate) << result.message;
  EXPECT_NE(result.message.find("degenerate"), std::string::npos) << result.message;
  EXPECT_LT(result.weakestConstraint, FusionOptions{}.minConstraint);
  EXPECT_FALSE(result.integrated);
  EXPECT_TRUE(result.pose.isApprox(first));  // the last good pose, not a drifted one
}

TEST(DegenerateTracking, AWellConstrainedViewIsTrackedWithASmallPoseStd) {
  const synth::RenderScene scene = test::makeTestScene();
  const std::vector<Pose> poses = test::orbitPoses(30);
  synth::KinectNoiseModel noise(synth::KinectNoiseParameters{}, 5);
  FusionOptions options = test::testOptions();
  options.initialPose = poses[0];
  KinectFusion fusion(kCamera, options);
  fusion.processFrame(test::renderFrame(scene, kCamera, poses[0], 0, &noise));
  for (int i = 1; i < 10; ++i) {
    const TrackingResult result = fusion.processFrame(test::renderFrame(scene, kCamera, poses[std::size_t(i)], i, &noise));
    EXPECT_EQ(result.state, TrackingState::Tracked) << "frame " << i << ": " << result.message;
    EXPECT_GT(result.weakestConstraint, 10.0f * options.minConstraint) << "frame " << i;
    EXPECT_GT(result.poseStdTranslation, 0.0f);
    EXPECT_LT(result.poseStdTranslation, 0.004f) << "frame " << i;  // a few mm at 160x120
    EXPECT_GT(result.poseStdRotation, 0.0f);
    EXPECT_TRUE(std::isfinite(result.poseStdRotation));
  }
}

TEST(DegenerateTracking, AFloorWithKinectNoiseIsDegenerateByItsShareNotItsStd) {
  const synth::RenderScene scene = floorScene();
  const Pose first = synth::lookAt({0.0f, 0.0f, 1.2f}, {0.3f, 0.0f, 0.0f});
  const Pose slid = synth::lookAt({0.0f, 0.02f, 1.2f}, {0.3f, 0.02f, 0.0f});
  synth::KinectNoiseModel noise(synth::KinectNoiseParameters{}, 5);
  KinectFusion fusion(kCamera, optionsAt(first));
  fusion.processFrame(test::renderFrame(scene, kCamera, first, 0, &noise));
  const TrackingResult result = fusion.processFrame(test::renderFrame(scene, kCamera, slid, 1, &noise));
  EXPECT_EQ(result.reason, LostReason::Degenerate) << result.message;
  EXPECT_LT(result.weakestConstraint, FusionOptions{}.minConstraint);  // noisy normals: ~0.2 %
  EXPECT_GT(result.weakestConstraint, 0.0f);
}

TEST(DegenerateTracking, TheLimitsAreOptionsAndZeroTurnsThemOff) {
  FusionOptions options;
  options.maxPoseStd = -1.0f;
  EXPECT_THROW(options.validate(), Error);
  options = FusionOptions{};
  options.minConstraint = 0.5f;
  EXPECT_THROW(options.validate(), Error);
  const synth::RenderScene scene = floorScene();
  const Pose first = synth::lookAt({0.0f, 0.0f, 1.2f}, {0.3f, 0.0f, 0.0f});
  const Pose slid = synth::lookAt({0.0f, 0.02f, 1.2f}, {0.3f, 0.02f, 0.0f});
  auto secondFrame = [&](float limit) {
    synth::KinectNoiseModel noise(synth::KinectNoiseParameters{}, 5);  // a finite std (see above)
    FusionOptions o = optionsAt(first);
    o.maxPoseStd = limit;
    o.minConstraint = 0.0f;
    KinectFusion fusion(kCamera, o);
    fusion.processFrame(test::renderFrame(scene, kCamera, first, 0, &noise));
    return fusion.processFrame(test::renderFrame(scene, kCamera, slid, 1, &noise));
  };
  const TrackingResult off = secondFrame(0.0f);
  ASSERT_TRUE(std::isfinite(off.poseStdTranslation)) << off.message;
  EXPECT_GT(off.poseStdTranslation, 0.0f);
  EXPECT_NE(off.reason, LostReason::Degenerate) << off.message;
  // A limit under the frame's std (at 160x120 the limit is 4x maxPoseStd) makes it Lost.
  const TrackingResult tight = secondFrame(0.2f * off.poseStdTranslation);
  EXPECT_EQ(tight.state, TrackingState::Lost);
  EXPECT_EQ(tight.reason, LostReason::Degenerate) << tight.message;
  EXPECT_FLOAT_EQ(tight.poseStdTranslation, off.poseStdTranslation);
}

}  // namespace
}  // namespace hf::fusion
