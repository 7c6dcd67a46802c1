// KinectFusion on the start of a chairs-train video (hf synth, thesis protocol): a
// dining chair on a plank floor, seen from 1.15-1.9 m while the camera orbits it at
// seat height, with Kinect noise. The views are mostly floor, which leaves sliding and
// turning along the floor to the chair's thin spindles and legs; with voxel-noisy model
// normals the floor pairs damped every ICP step along those directions, so the tracker
// fell behind the orbit from the first frames (7 cm after 6 frames, docs/fusion.md).

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "FusionTestScene.h"
#include "TestSupport.h"
#include "hf/fusion/KinectFusion.h"
#include "hf/synth/FrameSynthesizer.h"
#include "hf/synth/Presets.h"
#include "hf/synth/Trajectory.h"

namespace hf::fusion {
namespace {

struct ChairVideo {
  Intrinsics camera;
  std::vector<Pose> poses;
  std::vector<io::Frame> frames;
};

// The first `frames` frames of chairs-train lounge-class1-q0-near at 60 frames over its
// 10 s (6 frames/s: 3-6 cm and 1-3 degrees between frames), at `width` x `height`.
ChairVideo chairVideo(const std::filesystem::path& models, int frames, int width, int height) {
  synth::PresetOptions options;
  options.frames = 60;
  options.width = width;
  options.height = height;
  options.modelsFolder = models;
  const synth::SceneSet set = synth::makePreset("chairs-train", options);
  const synth::Scene* scene = nullptr;
  for (const synth::Scene& s : set.scenes)
    if (s.name == "lounge-class1") scene = &s;
  EXPECT_NE(scene, nullptr);
  const synth::SequenceSpec& sequence = scene->sequences.front();
  EXPECT_EQ(sequence.name, "q0-near");
  synth::ModelLibrary library(set);
  const synth::BuiltScene built = synth::buildScene(set, *scene, library);
  ChairVideo video;
  video.camera = set.camera;
  const std::vector<Pose> poses =
      synth::generateTrajectory(sequence.trajectory, sequence.frames, sequence.durationSeconds, 11);
  const synth::KinectNoiseModel noise(set.noise, 11);
  synth::SyntheticFrame rendered;
  for (int i = 0; i < frames; ++i) {
    const double t = double(i) * sequence.durationSeconds / double(sequence.frames);
    synth::synthesizeFrame(built, set.camera, noise, poses[std::size_t(i)], i, t, rendered);
    io::Frame frame;
    frame.index = i;
    frame.timestamp = t;
    frame.depth = rendered.sensorDepth;
    frame.groundTruthPose = poses[std::size_t(i)];
    video.frames.push_back(std::move(frame));
    video.poses.push_back(poses[std::size_t(i)]);
  }
  return video;
}

TEST(ChairVideoTracking, FollowsAnOrbitAroundAChairOnTheFloor) {
  HF_REQUIRE_SHARED_DATA(models, "models");
  const ChairVideo video = chairVideo(models, 12, 640, 480);
  // The annotation tool's volume: 2 m, 256^3, centred on the chair (the world origin).
  FusionOptions options;
  options.colorVolume = false;
  options.initialPose = video.poses[0];
  Pose volume = Pose::Identity();
  volume.translation() = Eigen::Vector3f(-1.0f, -1.0f, -0.55f);
  options.volumePose = volume;
  KinectFusion fusion(video.camera, options);
  double sum2 = 0.0;
  float worstRotation = 0.0f;
  for (const io::Frame& frame : video.frames) {
    const TrackingResult result = fusion.processFrame(frame);
    EXPECT_TRUE(result.good()) << result.message;
    const float e = test::translationError(result.pose, *frame.groundTruthPose);
    sum2 += double(e) * e;
    worstRotation = std::max(worstRotation, test::rotationErrorDegrees(result.pose, *frame.groundTruthPose));
    SCOPED_TRACE("frame " + std::to_string(frame.index));
    EXPECT_LT(e, 0.03f);
  }
  std::printf("RMS %.2f cm, worst rotation %.2f deg\n", 100.0 * std::sqrt(sum2 / double(video.frames.size())), worstRotation);
  // annotate's targets are 3 cm and 3 degrees for the object; the camera must do better.
  EXPECT_LT(std::sqrt(sum2 / double(video.frames.size())), 0.015);
  EXPECT_LT(worstRotation, 1.5f);
}

}  // namespace
}  // namespace hf::fusion
