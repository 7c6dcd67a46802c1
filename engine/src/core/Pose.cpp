#include "hf/core/Pose.h"

#include <cmath>

#include "hf/core/Error.h"

namespace hf {

Pose poseFromTum(float tx, float ty, float tz, float qx, float qy, float qz, float qw,
                 const std::string& context) {
  const float values[7] = {tx, ty, tz, qx, qy, qz, qw};
  for (float v : values)
    if (!std::isfinite(v)) throw Error(context + ": pose has a non-finite value (NaN or inf)");
  Eigen::Quaternionf q(qw, qx, qy, qz);
  const float norm = q.norm();
  if (!(norm > 1e-6f)) throw Error(context + ": pose quaternion is zero");
  q.coeffs() /= norm;
  Pose pose = Pose::Identity();
  pose.linear() = q.toRotationMatrix();
  pose.translation() = Eigen::Vector3f(tx, ty, tz);
  return pose;
}

std::array<float, 7> poseToTum(const Pose& pose) {
  Eigen::Quaternionf q(pose.linear());
  q.normalize();
  if (q.w() < 0) q.coeffs() = -q.coeffs();
  const Eigen::Vector3f t = pose.translation();
  return {t.x(), t.y(), t.z(), q.x(), q.y(), q.z(), q.w()};
}

Pose poseFromMatrix(const std::array<double, 16>& m, const std::string& context) {
  for (double v : m)
    if (!std::isfinite(v)) throw Error(context + ": pose matrix has a non-finite value (NaN or inf)");
  if (std::abs(m[12]) > 1e-6 || std::abs(m[13]) > 1e-6 || std::abs(m[14]) > 1e-6 || std::abs(m[15] - 1) > 1e-6)
    throw Error(context + ": pose matrix's last row is not 0 0 0 1");
  Eigen::Matrix3d r;
  r << m[0], m[1], m[2], m[4], m[5], m[6], m[8], m[9], m[10];
  const double error = (r.transpose() * r - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
  if (error > 1e-3 || r.determinant() < 0)
    throw Error(context + ": pose matrix's rotation is not a rotation (orthonormality error " +
                std::to_string(error) + ")");
  Eigen::Quaterniond q(r);
  q.normalize();
  Pose pose = Pose::Identity();
  pose.linear() = q.toRotationMatrix().cast<float>();
  pose.translation() = Eigen::Vector3f(float(m[3]), float(m[7]), float(m[11]));
  return pose;
}

bool isFinite(const Pose& pose) { return pose.matrix().allFinite(); }

std::array<float, 4> quaternionXyzwPositive(const Eigen::Matrix3f& rotation) {
  Eigen::Quaternionf q(rotation);
  q.normalize();
  if (q.w() < 0) q.coeffs() = -q.coeffs();
  return {q.x(), q.y(), q.z(), q.w()};
}

float rotationAngle(const Eigen::Quaternionf& a, const Eigen::Quaternionf& b) {
  const float dot = std::abs(a.normalized().dot(b.normalized()));
  return 2.0f * std::acos(std::min(1.0f, dot));
}

}  // namespace hf
