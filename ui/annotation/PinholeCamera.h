#pragma once
// A pinhole camera for drawing and picking on any view of the world: the model view
// (a free viewpoint) and the RGB view (the tracked camera) alike. Pixel coordinates are
// the intrinsics' (OpenCV frame, pixel centres at integers); a widget showing the image
// at another size scales its painter and its mouse positions to them.

#include <Eigen/Core>
#include <optional>

#include "hf/core/Intrinsics.h"
#include "hf/core/Pose.h"

namespace hf::ui {

/// A world-frame ray: origin (metres) and unit direction.
struct Ray {
  Eigen::Vector3f origin = Eigen::Vector3f::Zero();
  Eigen::Vector3f direction = Eigen::Vector3f::UnitZ();
};

struct PinholeCamera {
  Intrinsics intrinsics;
  Pose worldFromCamera = Pose::Identity();  ///< T_world_camera
  /// Points nearer than this (camera z, metres) are behind the image plane for drawing.
  float nearPlane = 0.01f;

  /// The world point in the camera frame (metres).
  Eigen::Vector3f toCamera(const Eigen::Vector3f& world) const;
  /// The pixel of a world point; nullopt when it is nearer than nearPlane.
  std::optional<Eigen::Vector2f> project(const Eigen::Vector3f& world) const;
  /// The ray through pixel (u, v), world frame.
  Ray ray(const Eigen::Vector2f& pixel) const;
  /// The camera's centre in the world (metres).
  Eigen::Vector3f centre() const;
  /// Metres per pixel at camera depth z (metres): what one pixel spans there.
  float metresPerPixelAt(float z) const;
  /// The world segment a-b clipped to the part in front of nearPlane, projected; nullopt
  /// when the whole segment is behind.
  std::optional<std::pair<Eigen::Vector2f, Eigen::Vector2f>> projectSegment(const Eigen::Vector3f& a,
                                                                             const Eigen::Vector3f& b) const;
};

/// The parameter t of the point on line (p + t d), d unit, closest to the ray; nullopt
/// when the ray is (nearly) parallel to the line.
std::optional<float> closestOnLineToRay(const Eigen::Vector3f& p, const Eigen::Vector3f& d, const Ray& ray);
/// Distance (pixels) from q to the segment a-b.
float distanceToSegment(const Eigen::Vector2f& q, const Eigen::Vector2f& a, const Eigen::Vector2f& b);

}  // namespace hf::ui
