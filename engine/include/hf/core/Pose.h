#pragma once
// Rigid poses. On the host they are Eigen::Isometry3f; `T_a_b` maps points of frame b
// into frame a (so T_world_camera is camera-to-world). Quaternions are written
// qx qy qz qw (scalar last), as TUM files do. Rigid3f is the plain 3x4 form that
// kernels take.

#include <Eigen/Geometry>
#include <array>
#include <string>

#include "hf/core/HostDevice.h"

namespace hf {

using Pose = Eigen::Isometry3f;

/// A pose from translation (metres) and a quaternion qx qy qz qw; the quaternion is
/// normalised. Throws hf::Error naming `context` for non-finite values or a zero quaternion.
Pose poseFromTum(float tx, float ty, float tz, float qx, float qy, float qz, float qw,
                 const std::string& context = "pose");
/// tx ty tz qx qy qz qw of a pose (the quaternion normalised, qw >= 0).
std::array<float, 7> poseToTum(const Pose& pose);
/// A pose from a row-major 4x4 matrix; throws hf::Error naming `context` unless the
/// matrix is finite, its last row is 0 0 0 1 and its rotation orthonormal within 1e-3
/// (the rotation is then re-orthonormalised).
Pose poseFromMatrix(const std::array<double, 16>& rowMajor, const std::string& context = "pose");
/// True when every entry is finite.
bool isFinite(const Pose& pose);
/// qx qy qz qw of a rotation with qw >= 0 (the half of quaternion space the forest uses).
std::array<float, 4> quaternionXyzwPositive(const Eigen::Matrix3f& rotation);
/// Rotation angle between two orientations, radians in [0, pi].
float rotationAngle(const Eigen::Quaternionf& a, const Eigen::Quaternionf& b);

/// A rigid transform as plain floats (row-major rotation, translation) for kernels.
struct Rigid3f {
  float r[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  float t[3] = {0, 0, 0};

  static Rigid3f fromPose(const Pose& pose) {
    Rigid3f result;
    const Eigen::Matrix3f rotation = pose.linear();
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) result.r[3 * i + j] = rotation(i, j);
      result.t[i] = pose.translation()(i);
    }
    return result;
  }
  HF_HD void apply(float x, float y, float z, float& ox, float& oy, float& oz) const {
    ox = r[0] * x + r[1] * y + r[2] * z + t[0];
    oy = r[3] * x + r[4] * y + r[5] * z + t[1];
    oz = r[6] * x + r[7] * y + r[8] * z + t[2];
  }
  HF_HD void rotate(float x, float y, float z, float& ox, float& oy, float& oz) const {
    ox = r[0] * x + r[1] * y + r[2] * z;
    oy = r[3] * x + r[4] * y + r[5] * z;
    oz = r[6] * x + r[7] * y + r[8] * z;
  }
};

}  // namespace hf
