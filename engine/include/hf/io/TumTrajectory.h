#pragma once
// TUM trajectory files (groundtruth.txt, estimates): one pose per line,
// `timestamp tx ty tz qx qy qz qw`, timestamp in seconds, translation in metres,
// quaternion scalar last, T_world_camera (camera-to-world). '#' starts a comment line.

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "hf/core/Pose.h"

namespace hf::io {

struct TimedPose {
  double timestamp = 0.0;  ///< seconds
  Pose pose = Pose::Identity();
};

using TumTrajectory = std::vector<TimedPose>;

/// Parses trajectory text; `name` starts every error, which also gives the line.
/// Poses are returned in file order.
TumTrajectory parseTumTrajectory(std::string_view text, const std::string& name);
/// Reads a trajectory file; errors name the file and line.
TumTrajectory readTumTrajectory(const std::filesystem::path& path);
/// Trajectory text: timestamps with 6 decimals, translations and quaternions with 9
/// significant digits (qw >= 0).
std::string tumTrajectoryText(const TumTrajectory& trajectory);
/// Writes a trajectory file atomically.
void writeTumTrajectory(const std::filesystem::path& path, const TumTrajectory& trajectory);

/// The pose at time `t` (seconds) of a trajectory sorted by time: interpolated
/// (translation linearly, rotation by slerp) between the samples around t when they are
/// at most 2 * maxDifference apart, else the nearest sample when it is within
/// maxDifference seconds, else nullopt.
std::optional<Pose> poseAtTime(const TumTrajectory& sortedTrajectory, double t, double maxDifference = 0.02);

}  // namespace hf::io
