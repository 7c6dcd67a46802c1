// The photometric term (FusionOptions::photometricWeight) recovers the motions depth
// cannot see: on a textured floor alone a slide along it moves no point off the plane,
// so depth-only ICP stays at the last pose (DegenerateTrackingTest), while the floor's
// texture pins it; an orbit about one box on a floor (the annotation's view) is
// followed without the lag that smoothed intensities across the box's edges caused; and a
// camera too fast for a start at the last pose is followed from the constant-velocity one.

#include <gtest/gtest.h>

#include <cmath>

#include "FusionTestScene.h"
#include "hf/core/Error.h"
#include "hf/fusion/KinectFusion.h"
#include "hf/synth/ProceduralTextures.h"

namespace hf::fusion {
namespace {

const Intrinsics kCamera = Intrinsics::kinectV1().resized(320, 240);

// A carpet-textured 20 m x 20 m floor slab, and optionally a red box standing on it.
synth::RenderScene floorScene(bool withBox) {
  synth::RenderScene scene;
  synth::Material floor;
  floor.texture = synth::makeProceduralTexture("carpet", {0.6f, 0.5f, 0.4f}, 3, 512);
  scene.addMesh(synth::makeBox({-10.0f, -10.0f, -0.1f}, {10.0f, 10.0f, 0.0f}, floor, 2.0f), Eigen::Affine3f::Identity(),
                1, 1);
  if (withBox) {
    synth::Material red;
    red.albedo = Eigen::Vector3f(0.8f, 0.2f, 0.2f);
    scene.addMesh(synth::makeBox({1.8f, -0.2f, 0.0f}, {2.2f, 0.2f, 0.8f}, red), Eigen::Affine3f::Identity(), 2, 2);
  }
  scene.build();
  return scene;
}

FusionOptions floorOptions(const Pose& start, float photometricWeight) {
  FusionOptions options;
  options.volumeSize = 4.0f;
  options.voxelsPerSide = 256;
  Pose volume = Pose::Identity();
  volume.translation() = Eigen::Vector3f(0.0f, -2.0f, -0.5f);
  options.volumePose = volume;
  options.initialPose = start;
  options.photometricWeight = photometricWeight;
  return options;
}

// The camera 2.2 m from a point above the box, 1 m up, `degrees` round it.
Pose orbitPose(float degrees) {
  const Eigen::Vector3f target(2.0f, 0.0f, 0.3f);
  const float a = degrees * float(M_PI) / 180.0f;
  return synth::lookAt(target + Eigen::Vector3f(-2.2f * std::cos(a), -2.2f * std::sin(a), 1.0f), target);
}

TEST(PhotometricTracking, ASlideAlongATexturedFloorIsFollowed) {
  const synth::RenderScene scene = floorScene(false);
  const Pose first = synth::lookAt({0.5f, 0.0f, 1.2f}, {1.1f, 0.0f, 0.0f});
  const Pose slid = synth::lookAt({0.5f, 0.02f, 1.2f}, {1.1f, 0.02f, 0.0f});  // 2 cm sideways
  const io::Frame a = test::renderFrame(scene, kCamera, first, 0), b = test::renderFrame(scene, kCamera, slid, 1);

  KinectFusion depthOnly(kCamera, floorOptions(first, 0.0f));
  depthOnly.processFrame(a);
  const TrackingResult lost = depthOnly.processFrame(b);
  EXPECT_EQ(lost.state, TrackingState::Lost) << "depth alone cannot see the slide";
  EXPECT_EQ(lost.reason, LostReason::Degenerate) << lost.message;

  KinectFusion photometric(kCamera, floorOptions(first, 0.01f));
  photometric.processFrame(a);
  const TrackingResult tracked = photometric.processFrame(b);
  ASSERT_EQ(tracked.state, TrackingState::Tracked) << tracked.message;
  EXPECT_LT(test::translationError(tracked.pose, slid), 0.001f);  // measured 0.06 mm
  EXPECT_LT(test::rotationErrorDegrees(tracked.pose, slid), 0.05f);
  // The texture constrains the slide: the weakest direction's share is no longer a plane's.
  EXPECT_GT(tracked.weakestConstraint, FusionOptions{}.minConstraint);
  EXPECT_GT(tracked.weakestConstraint, 10.0f * lost.weakestConstraint);
}

TEST(PhotometricTracking, AnOrbitAboutABoxOnAFloorDoesNotLag) {
  const synth::RenderScene scene = floorScene(true);
  float depthOnlyError = 0.0f, photometricError = 0.0f, photometricDegrees = 0.0f;
  for (float weight : {0.0f, 0.01f}) {
    KinectFusion fusion(kCamera, floorOptions(orbitPose(0.0f), weight));
    fusion.processFrame(test::renderFrame(scene, kCamera, orbitPose(0.0f), 0));
    Pose last = orbitPose(0.0f);
    for (int i = 1; i <= 8; ++i) {  // 1 degree (3.8 cm) a frame
      const Pose truth = orbitPose(float(i));
      const TrackingResult result = fusion.processFrame(test::renderFrame(scene, kCamera, truth, i));
      if (result.good()) last = result.pose;
      if (weight > 0.0f) {
        EXPECT_EQ(result.state, TrackingState::Tracked) << "frame " << i << ": " << result.message;
      }
    }
    const float error = test::translationError(last, orbitPose(8.0f));
    (weight > 0.0f ? photometricError : depthOnlyError) = error;
    if (weight > 0.0f) photometricDegrees = test::rotationErrorDegrees(last, orbitPose(8.0f));
  }
  EXPECT_GT(depthOnlyError, 0.01f) << "the scene should defeat depth alone";
  // Measured 1.9 mm / 0.065 deg after 8 frames (30.7 cm depth alone); with intensities
  // smoothed across the box's edges used as well (IcpParams::liveSupport off) 2.8 mm / 0.145 deg.
  EXPECT_LT(photometricError, 0.0024f) << "depth alone: " << depthOnlyError << " m";
  EXPECT_LT(photometricDegrees, 0.1f);
}

TEST(PhotometricTracking, AFastSlideIsFollowedFromTheConstantVelocityStart) {
  const synth::RenderScene scene = floorScene(false);
  const auto at = [](float y) { return synth::lookAt({0.5f, y, 1.2f}, {1.1f, y, 0.0f}); };
  // Speeding up along the floor: depth sees nothing of it, and the last pose soon lies
  // beyond the intensities' reach.
  const float positions[] = {0.01f, 0.03f, 0.06f, 0.10f, 0.15f, 0.21f, 0.27f, 0.33f};
  float error[2] = {0.0f, 0.0f};
  for (bool velocityStart : {false, true}) {
    FusionOptions options = floorOptions(at(0.0f), 0.01f);
    options.photometricVelocityStart = velocityStart;
    KinectFusion fusion(kCamera, options);
    fusion.processFrame(test::renderFrame(scene, kCamera, at(0.0f), 0));
    Pose last = at(0.0f);
    int frame = 1;
    for (float y : positions) {
      const TrackingResult result = fusion.processFrame(test::renderFrame(scene, kCamera, at(y), frame++));
      if (result.good()) last = result.pose;
    }
    error[velocityStart] = test::translationError(last, at(positions[7]));
  }
  // Measured: 6.1 cm from the last pose alone, 0.9 mm with the constant-velocity start.
  EXPECT_GT(error[0], 0.02f) << "the slide should outrun a start at the last pose";
  EXPECT_LT(error[1], 0.003f) << "from the last pose alone: " << error[0] << " m";
}

TEST(PhotometricTracking, FramesWithoutColourAreTrackedByDepthAlone) {
  const synth::RenderScene scene = test::makeTestScene();
  const std::vector<Pose> poses = test::orbitPoses(30);
  const Intrinsics camera = Intrinsics::kinectV1().resized(160, 120);
  FusionOptions options = test::testOptions();
  options.initialPose = poses[0];
  FusionOptions withPhotometric = options;
  withPhotometric.photometricWeight = 0.01f;
  KinectFusion a(camera, options), b(camera, withPhotometric);
  for (int i = 0; i < 4; ++i) {
    io::Frame frame = test::renderFrame(scene, camera, poses[std::size_t(i)], i);
    frame.color = Image<Rgb8>();
    const TrackingResult ra = a.processFrame(frame), rb = b.processFrame(frame);
    EXPECT_EQ(ra.state, rb.state) << "frame " << i;
    EXPECT_TRUE(ra.pose.isApprox(rb.pose)) << "frame " << i;
  }
}

TEST(PhotometricTracking, OptionsOutOfRangeAreErrors) {
  FusionOptions options;
  options.photometricWeight = -1.0f;
  EXPECT_THROW(options.validate(), Error);
  options.photometricWeight = std::nanf("");
  EXPECT_THROW(options.validate(), Error);
  options = FusionOptions{};
  options.photometricIterations[3] = 101;
  EXPECT_THROW(options.validate(), Error);
  options = FusionOptions{};
  options.photometricHuber = -0.1f;
  EXPECT_THROW(options.validate(), Error);
}

}  // namespace
}  // namespace hf::fusion
