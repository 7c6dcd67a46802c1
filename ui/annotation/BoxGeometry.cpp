#include "ui/annotation/BoxGeometry.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace hf::ui {

namespace {
constexpr float kDegree = 3.14159265358979f / 180.0f;

// A point of the box in object coordinates from its position relative to the centre,
// in half edges (-1..1 per axis).
Eigen::Vector3f objectPoint(const BoxShape& shape, const Eigen::Vector3f& halfEdges) {
  return Eigen::Vector3f(halfEdges.x() * shape.size.x() / 2, halfEdges.y() * shape.size.y() / 2,
                         (halfEdges.z() + 1.0f) * shape.size.z() / 2);
}
}  // namespace

Eigen::Vector3f shapeCentre(const BoxShape& shape) {
  return shape.worldFromObject * Eigen::Vector3f(0, 0, shape.size.z() / 2);
}

Eigen::Vector3f shapeAxis(const BoxShape& shape, int axis) { return shape.worldFromObject.linear().col(axis); }

Eigen::Vector3f faceCentre(const BoxShape& shape, int axis, int side) {
  Eigen::Vector3f half = Eigen::Vector3f::Zero();
  half(axis) = float(side);
  return shape.worldFromObject * objectPoint(shape, half);
}

std::array<Eigen::Vector3f, 4> faceCorners(const BoxShape& shape, int axis, int side) {
  const int u = (axis + 1) % 3, v = (axis + 2) % 3;
  const float signs[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
  std::array<Eigen::Vector3f, 4> corners;
  for (int i = 0; i < 4; ++i) {
    Eigen::Vector3f half = Eigen::Vector3f::Zero();
    half(axis) = float(side);
    half(u) = signs[i][0];
    half(v) = signs[i][1];
    corners[i] = shape.worldFromObject * objectPoint(shape, half);
  }
  return corners;
}

std::array<Eigen::Vector3f, 4> frontFaceCorners(const BoxShape& shape) {
  return faceCorners(shape, kFrontAxis, kFrontSide);
}

std::vector<std::pair<Eigen::Vector3f, Eigen::Vector3f>> boxEdges(const BoxShape& shape) {
  std::vector<std::pair<Eigen::Vector3f, Eigen::Vector3f>> edges;
  // Each edge joins two corners that differ in one coordinate.
  for (int i = 0; i < 8; ++i)
    for (int bit = 0; bit < 3; ++bit) {
      const int j = i | (1 << bit);
      if (j == i) continue;
      auto corner = [&](int k) {
        const Eigen::Vector3f half(k & 1 ? 1.f : -1.f, k & 2 ? 1.f : -1.f, k & 4 ? 1.f : -1.f);
        return Eigen::Vector3f(shape.worldFromObject * objectPoint(shape, half));
      };
      edges.emplace_back(corner(i), corner(j));
    }
  return edges;
}

BoxShape rotatedAboutCentre(const BoxShape& shape, int axis, float radians) {
  const Eigen::Vector3f centre = shapeCentre(shape);
  const Eigen::Matrix3f turn = Eigen::AngleAxisf(radians, shapeAxis(shape, axis)).toRotationMatrix();
  BoxShape result = shape;
  result.worldFromObject.linear() = turn * shape.worldFromObject.linear();
  result.worldFromObject.translation() = centre + turn * (shape.worldFromObject.translation() - centre);
  return result;
}

BoxShape resizedKeepingFace(const BoxShape& shape, int axis, int side, float length) {
  length = std::max(length, kMinBoxEdge);
  const float delta = length - shape.size(axis);
  // The centre moves half the growth towards the moving face; the origin stays at the
  // base centre of the new box.
  const Eigen::Vector3f centre = shapeCentre(shape) + shapeAxis(shape, axis) * (float(side) * delta / 2);
  BoxShape result = shape;
  result.size(axis) = length;
  result.worldFromObject.translation() = centre - shapeAxis(result, 2) * (result.size.z() / 2);
  return result;
}

Eigen::Vector3f yawPitchRollDegrees(const Eigen::Matrix3f& r) {
  // R = Rz(yaw) Ry(pitch) Rx(roll): r20 = -sin(pitch), r21 = cos(pitch) sin(roll), ...
  const float pitch = std::asin(std::clamp(-r(2, 0), -1.0f, 1.0f));
  float yaw = 0.0f, roll = 0.0f;
  if (std::abs(r(2, 0)) < 0.99999f) {
    yaw = std::atan2(r(1, 0), r(0, 0));
    roll = std::atan2(r(2, 1), r(2, 2));
  } else {
    // Gimbal lock: only yaw - roll (or yaw + roll) is defined; put it all in yaw.
    yaw = std::atan2(-r(0, 1), r(1, 1));
  }
  return Eigen::Vector3f(yaw, pitch, roll) / kDegree;
}

Eigen::Matrix3f rotationFromYawPitchRoll(float yawDegrees, float pitchDegrees, float rollDegrees) {
  return (Eigen::AngleAxisf(yawDegrees * kDegree, Eigen::Vector3f::UnitZ()) *
          Eigen::AngleAxisf(pitchDegrees * kDegree, Eigen::Vector3f::UnitY()) *
          Eigen::AngleAxisf(rollDegrees * kDegree, Eigen::Vector3f::UnitX()))
      .toRotationMatrix();
}

}  // namespace hf::ui
