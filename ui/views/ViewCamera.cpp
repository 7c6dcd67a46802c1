#include "ui/views/ViewCamera.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace hf::ui {

namespace {

constexpr float kPi = 3.14159265358979f;

float radians(float degrees) { return degrees * kPi / 180.0f; }

Eigen::Vector3f volumeCentre(const Pose& worldFromVolume, float size) {
  return worldFromVolume * Eigen::Vector3f::Constant(0.5f * size);
}

// A unit vector orthogonal to `axis`, for when a direction is parallel to up.
Eigen::Vector3f anyOrthogonal(const Eigen::Vector3f& axis) {
  const Eigen::Vector3f other = std::abs(axis.x()) < 0.9f ? Eigen::Vector3f::UnitX() : Eigen::Vector3f::UnitY();
  return axis.cross(other).normalized();
}

}  // namespace

Intrinsics viewIntrinsics(const ViewCamera& camera, int width, int height) {
  Intrinsics intrinsics;
  intrinsics.width = std::max(width, 1);
  intrinsics.height = std::max(height, 1);
  const float focal = 0.5f * float(intrinsics.height) / std::tan(0.5f * radians(camera.fovYDegrees));
  intrinsics.fx = intrinsics.fy = focal;
  intrinsics.cx = 0.5f * float(intrinsics.width - 1);
  intrinsics.cy = 0.5f * float(intrinsics.height - 1);
  return intrinsics;
}

Pose lookAt(const Eigen::Vector3f& eye, const Eigen::Vector3f& target, const Eigen::Vector3f& up) {
  const Eigen::Vector3f forward = (target - eye).normalized();
  Eigen::Vector3f right = forward.cross(up);
  right = right.squaredNorm() < 1e-10f ? anyOrthogonal(forward) : right.normalized();
  const Eigen::Vector3f down = forward.cross(right);
  Pose pose = Pose::Identity();
  pose.linear().col(0) = right;
  pose.linear().col(1) = down;
  pose.linear().col(2) = forward;
  pose.translation() = eye;
  return pose;
}

ViewCamera orbit(const ViewCamera& camera, float yaw, float pitch) {
  const Eigen::Matrix3f rotation = camera.worldFromCamera.linear();
  // Rotating the camera's position and orientation together about the pivot leaves the
  // pivot's camera-frame coordinates, hence its pixel, unchanged.
  const Eigen::Matrix3f turn =
      (Eigen::AngleAxisf(yaw, camera.up.normalized()) * Eigen::AngleAxisf(pitch, Eigen::Vector3f(rotation.col(0))))
          .toRotationMatrix();
  ViewCamera result = camera;
  result.worldFromCamera.linear() = turn * rotation;
  result.worldFromCamera.translation() = camera.pivot + turn * (camera.worldFromCamera.translation() - camera.pivot);
  return result;
}

ViewCamera pan(const ViewCamera& camera, const Intrinsics& intrinsics, float dx, float dy) {
  const Eigen::Vector3f pivotInCamera = camera.worldFromCamera.inverse() * camera.pivot;
  const float depth = std::max(pivotInCamera.z(), 0.05f);
  const Eigen::Matrix3f rotation = camera.worldFromCamera.linear();
  // The scene follows the mouse: the camera moves against it.
  const Eigen::Vector3f shift =
      -(dx * depth / intrinsics.fx) * rotation.col(0) - (dy * depth / intrinsics.fy) * rotation.col(1);
  ViewCamera result = camera;
  result.worldFromCamera.translation() += shift;
  result.pivot += shift;
  return result;
}

ViewCamera zoom(const ViewCamera& camera, float factor, float minDistance) {
  const Eigen::Vector3f offset = camera.worldFromCamera.translation() - camera.pivot;
  const float distance = offset.norm();
  ViewCamera result = camera;
  if (distance < 1e-6f) return result;
  const float wanted = std::max(distance * factor, minDistance);
  result.worldFromCamera.translation() = camera.pivot + offset * (wanted / distance);
  return result;
}

ViewCamera withPivot(const ViewCamera& camera, const Eigen::Vector3f& point) {
  ViewCamera result = camera;
  result.pivot = point;
  return result;
}

ViewCamera fitToVolume(const ViewCamera& camera, const Pose& worldFromVolume, float size, int width, int height) {
  const Eigen::Vector3f centre = volumeCentre(worldFromVolume, size);
  const float radius = 0.5f * std::sqrt(3.0f) * size;  // the cube's bounding sphere
  const Intrinsics intrinsics = viewIntrinsics(camera, width, height);
  const float halfFovY = std::atan(0.5f * float(intrinsics.height) / intrinsics.fy);
  const float halfFovX = std::atan(0.5f * float(intrinsics.width) / intrinsics.fx);
  const float distance = radius / std::sin(std::min(halfFovX, halfFovY));
  ViewCamera result = camera;
  result.pivot = centre;
  result.worldFromCamera.translation() = centre - distance * camera.worldFromCamera.linear().col(2);
  return result;
}

ViewCamera standardView(StandardView view, const ViewCamera& camera, const Pose& worldFromVolume, float size,
                        const Eigen::Vector3f& forward, int width, int height) {
  const Eigen::Vector3f up = camera.up.normalized();
  Eigen::Vector3f horizontal = forward - forward.dot(up) * up;
  horizontal = horizontal.squaredNorm() < 1e-10f ? anyOrthogonal(up) : horizontal.normalized();
  Eigen::Vector3f direction = horizontal;  // where the camera looks
  Eigen::Vector3f imageTop = up;
  if (view == StandardView::Top) {
    direction = -up;
    imageTop = horizontal;  // the front's direction points to the top of the image
  } else if (view == StandardView::Side) {
    direction = up.cross(horizontal).normalized();  // looking from the front view's right
  }
  ViewCamera result = camera;
  result.fovYDegrees = kStandardViewFovDegrees;
  const Eigen::Vector3f centre = volumeCentre(worldFromVolume, size);
  result.worldFromCamera = lookAt(centre - direction, centre, imageTop);
  return fitToVolume(result, worldFromVolume, size, width, height);
}

Eigen::Vector3f imageUp(const Pose& worldFromCamera) { return -Eigen::Vector3f(worldFromCamera.linear().col(1)); }

bool projectToView(const ViewCamera& camera, const Intrinsics& intrinsics, const Eigen::Vector3f& point, float& u,
                   float& v) {
  const Eigen::Vector3f p = camera.worldFromCamera.inverse() * point;
  if (p.z() <= 1e-6f) return false;
  intrinsics.project(p.x(), p.y(), p.z(), u, v);
  return true;
}

}  // namespace hf::ui
