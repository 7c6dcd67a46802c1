#pragma once
// Camera trajectories (T_world_camera, world z up, metres, seconds): hand-held orbits
// around a target, linear walks through waypoints, and the thesis's recording protocol
// (§6.1: per object four quadrants x a near (1-2 m) and a far (2-3 m) video).
// Hand-held motion is smooth jitter: per degree of freedom a sum of three sinusoids
// with random phases (CounterRng), scaled to the given standard deviation.

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <variant>
#include <vector>

#include "hf/core/Pose.h"

namespace hf::synth {

/// Smooth hand-held shake added to a trajectory.
struct Jitter {
  float positionMetres = 0.01f;     ///< standard deviation per axis
  float rotationDegrees = 1.0f;     ///< standard deviation per axis (roll, pitch, yaw)
  float periodSeconds = 2.0f;       ///< of the slowest component
};

/// An orbit: the camera at `azimuth` around the target's vertical axis, at 3D
/// `distance` from the target and `height` above the floor, looking at the target.
/// Each quantity is a list of keyframes spread evenly over the video (one value:
/// constant), interpolated with Catmull-Rom splines.
struct OrbitTrajectory {
  Eigen::Vector3f target = Eigen::Vector3f(0.0f, 0.0f, 0.4f);  ///< metres
  std::vector<float> azimuthDegrees{0.0f, 90.0f};  ///< 0 = camera on the +x side, counter-clockwise from above
  std::vector<float> distanceMetres{2.0f};
  std::vector<float> heightMetres{1.3f};
  Jitter jitter;
};

/// A walk through waypoints at constant speed, looking at a fixed point.
struct WalkTrajectory {
  std::vector<Eigen::Vector3f> waypoints;  ///< metres, at least two
  Eigen::Vector3f lookAt = Eigen::Vector3f::Zero();
  Jitter jitter;
};

using Trajectory = std::variant<OrbitTrajectory, WalkTrajectory>;

/// Camera-to-world pose at `eye` looking at `target` with world +z up (OpenCV camera:
/// x right, y down, z forward); throws hf::Error when looking straight up or down.
Pose lookAt(const Eigen::Vector3f& eye, const Eigen::Vector3f& target);

/// `frames` poses T_world_camera at times i * duration / frames, i = 0 .. frames - 1.
/// Throws hf::Error naming `context` for an impossible trajectory (e.g. a distance
/// shorter than the height difference to the target).
std::vector<Pose> generateTrajectory(const Trajectory& trajectory, int frames, double durationSeconds,
                                     std::uint64_t seed, const std::string& context = "trajectory");

/// One video of the thesis protocol.
struct ProtocolVideo {
  std::string name;  ///< "q<quadrant>-near" or "q<quadrant>-far"
  OrbitTrajectory orbit;
};

/// The eight videos of the thesis protocol around `target`: quadrant q covers azimuths
/// [firstAzimuth + 90 q, firstAzimuth + 90 (q + 1)] degrees; near videos keep the
/// distance in [1, 2] m, far ones in [2, 3] m (jitter included); heights vary per video.
std::vector<ProtocolVideo> thesisProtocol(const Eigen::Vector3f& target, float firstAzimuthDegrees,
                                          std::uint64_t seed, const Jitter& jitter = {});

}  // namespace hf::synth
