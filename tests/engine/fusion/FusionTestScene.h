#pragma once
// A small synthetic world for the fusion tests: a room with boxes and a sphere, seen
// along an orbit, rendered with hf::synth (exact ground truth; optional Kinect noise).

#include <cmath>
#include <vector>

#include "hf/core/Intrinsics.h"
#include "hf/fusion/FusionOptions.h"
#include "hf/io/Frame.h"
#include "hf/synth/KinectNoiseModel.h"
#include "hf/synth/ProceduralMeshes.h"
#include "hf/synth/Renderer.h"
#include "hf/synth/Trajectory.h"

namespace hf::fusion::test {

inline const Eigen::Vector3f kTarget(0.0f, 0.0f, 0.5f);

inline synth::RenderScene makeTestScene() {
  synth::RenderScene scene;
  synth::Room room;
  room.size = Eigen::Vector3f(4.0f, 4.0f, 2.6f);
  scene.setRoom(room);
  synth::Material grey, red, blue;
  red.albedo = Eigen::Vector3f(0.8f, 0.2f, 0.2f);
  blue.albedo = Eigen::Vector3f(0.2f, 0.3f, 0.8f);
  scene.addMesh(synth::makeBox({0.25f, -0.35f, 0.0f}, {0.75f, 0.15f, 0.6f}, red), Eigen::Affine3f::Identity(), 1, 1);
  scene.addMesh(synth::makeBox({-0.7f, 0.1f, 0.0f}, {-0.35f, 0.5f, 1.0f}, blue), Eigen::Affine3f::Identity(), 2, 1);
  scene.addMesh(synth::makeSphere({0.0f, 0.55f, 0.35f}, 0.3f, 32, grey), Eigen::Affine3f::Identity(), 3, 2);
  scene.addMesh(synth::makeBox({-0.3f, -0.9f, 0.0f}, {0.1f, -0.6f, 0.35f}, grey), Eigen::Affine3f::Identity(), 4, 1);
  scene.build();
  return scene;
}

/// Ground-truth poses (T_world_camera) of an orbit around the target.
inline std::vector<Pose> orbitPoses(int frames, float azimuthSpan = 60.0f, float distance = 1.8f) {
  synth::OrbitTrajectory orbit;
  orbit.target = kTarget;
  orbit.azimuthDegrees = {20.0f, 20.0f + azimuthSpan};
  orbit.distanceMetres = {distance, distance * 0.8f};
  orbit.heightMetres = {1.4f, 1.1f};
  orbit.jitter.positionMetres = 0.005f;
  orbit.jitter.rotationDegrees = 0.5f;
  return synth::generateTrajectory(orbit, frames, frames / 30.0, 7, "test orbit");
}

/// Renders frame `index` at `pose`; with a noise model the depth is Kinect-like.
inline io::Frame renderFrame(const synth::RenderScene& scene, const Intrinsics& k, const Pose& pose, std::int64_t index,
                             const synth::KinectNoiseModel* noise = nullptr) {
  const synth::RenderResult clean = synth::render(scene, k, pose);
  io::Frame frame;
  frame.index = index;
  frame.timestamp = double(index) / 30.0;
  frame.groundTruthPose = pose;
  if (noise) {
    noise->applyDepth(clean, k, index, frame.depth);
  } else {
    frame.depth = clean.depth;
  }
  synth::encodeSrgb(clean.radiance, frame.color);
  return frame;
}

/// Options for a volume of `size` metres centred on the target, axis-aligned with the world.
inline FusionOptions testOptions(int voxels = 128, float size = 2.5f) {
  FusionOptions options;
  options.volumeSize = size;
  options.voxelsPerSide = voxels;
  Pose volume = Pose::Identity();
  volume.translation() = kTarget - Eigen::Vector3f::Constant(0.5f * size);
  options.volumePose = volume;
  return options;
}

inline float translationError(const Pose& a, const Pose& b) { return (a.translation() - b.translation()).norm(); }
inline float rotationErrorDegrees(const Pose& a, const Pose& b) {
  return Eigen::AngleAxisf((a.linear().transpose() * b.linear()).eval()).angle() * 180.0f / float(M_PI);
}

}  // namespace hf::fusion::test
