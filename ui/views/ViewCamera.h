#pragma once
// The model view's camera as pure functions (no Qt, no display): a pose T_world_camera
// in the engine's camera convention (x right, y down, z forward) moved about a pivot.
//
//   orbit   turns the camera about the pivot (yaw about the world's up, pitch about the
//           camera's x axis): the pivot stays at the same pixel
//   pan     moves camera and pivot together in the image plane
//   zoom    moves the camera towards or away from the pivot
//   fit     frames the whole TSDF volume
//   standard views  top / front / side: a far camera with a narrow field of view, which
//           looks nearly orthographic (the engine's raycast is a pinhole camera)

#include <Eigen/Core>

#include "hf/core/Intrinsics.h"
#include "hf/core/Pose.h"

namespace hf::ui {

struct ViewCamera {
  Pose worldFromCamera = Pose::Identity();
  Eigen::Vector3f pivot = Eigen::Vector3f(0, 0, 1);  ///< world point the camera turns about, metres
  Eigen::Vector3f up = Eigen::Vector3f(0, -1, 0);    ///< the world's up direction (unit)
  float fovYDegrees = 50.0f;                         ///< vertical field of view
};

enum class StandardView { Top, Front, Side };

/// Field of view of the standard views, degrees: narrow enough to look orthographic.
inline constexpr float kStandardViewFovDegrees = 8.0f;
/// Field of view of the free perspective camera, degrees.
inline constexpr float kPerspectiveFovDegrees = 50.0f;

/// Pinhole intrinsics of a width x height view with the camera's vertical field of view.
Intrinsics viewIntrinsics(const ViewCamera& camera, int width, int height);
/// A pose at `eye` looking at `target` (world, metres) with `up` towards the image top.
Pose lookAt(const Eigen::Vector3f& eye, const Eigen::Vector3f& target, const Eigen::Vector3f& up);
/// Turns the camera about its pivot: `yaw` about the world's up, `pitch` about the
/// camera's x axis, radians.
ViewCamera orbit(const ViewCamera& camera, float yaw, float pitch);
/// Moves camera and pivot by (dx, dy) pixels of a view with `intrinsics`, so that the
/// plane through the pivot follows the mouse.
ViewCamera pan(const ViewCamera& camera, const Intrinsics& intrinsics, float dx, float dy);
/// Scales the distance to the pivot by `factor` (< 1 comes closer), at least `minDistance` metres.
ViewCamera zoom(const ViewCamera& camera, float factor, float minDistance = 0.05f);
/// The pivot moved to `point` (world, metres); the camera stays where it is.
ViewCamera withPivot(const ViewCamera& camera, const Eigen::Vector3f& point);
/// The camera, keeping its direction, backed off until a cube of edge `size` (metres)
/// at T_world_volume (corner at the origin) fits a width x height view; pivot at its centre.
ViewCamera fitToVolume(const ViewCamera& camera, const Pose& worldFromVolume, float size, int width, int height);
/// A top, front or side camera on the volume: top looks down along -up, front along
/// `forward` (made horizontal), side from the right of front; narrow field of view.
ViewCamera standardView(StandardView view, const ViewCamera& camera, const Pose& worldFromVolume, float size,
                        const Eigen::Vector3f& forward, int width, int height);
/// The world's up as a camera at T_world_camera sees it: the image's up (-y).
Eigen::Vector3f imageUp(const Pose& worldFromCamera);
/// Pixel (u, v) of world point `point` in a view; false when behind the camera.
bool projectToView(const ViewCamera& camera, const Intrinsics& intrinsics, const Eigen::Vector3f& point, float& u,
                   float& v);

}  // namespace hf::ui
