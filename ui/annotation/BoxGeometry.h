#pragma once
// The geometry of an annotation box (annotate::WorldBox, boxes.json's convention): the
// object frame has z up and its origin at the centre of the box's base, so the box spans
// [-sx/2, sx/2] x [-sy/2, sy/2] x [0, sz] in it. The box's FRONT is its +x face, the
// convention of the synthetic scenes (synth/Scene.h: a model's front faces +x), so a
// box drawn with its front marker over an object's front labels the object's heading.
// Everything here is metres, world frame, and free of Qt.

#include <Eigen/Core>
#include <array>
#include <utility>
#include <vector>

#include "hf/annotate/BoxesFile.h"
#include "hf/core/Pose.h"

namespace hf::ui {

/// The part of a box that drags and typed edits change: T_world_object and edge lengths.
struct BoxShape {
  Pose worldFromObject = Pose::Identity();         ///< T_world_object, metres
  Eigen::Vector3f size = Eigen::Vector3f::Ones();  ///< edge lengths x y z, metres

  static BoxShape of(const annotate::WorldBox& box) { return {box.worldFromObject, box.size}; }
};

/// The object axis that the front face looks along (0 = x) and its side (+1).
inline constexpr int kFrontAxis = 0;
inline constexpr int kFrontSide = +1;
/// The smallest edge length a drag or resize leaves, metres.
inline constexpr float kMinBoxEdge = 0.01f;

/// The box's centre in the world frame (metres): T_world_object * (0, 0, sz/2).
Eigen::Vector3f shapeCentre(const BoxShape& shape);
/// The world direction (unit) of object axis `axis` (0 x, 1 y, 2 z).
Eigen::Vector3f shapeAxis(const BoxShape& shape, int axis);
/// The centre of the face on side `side` (+1 or -1) of axis `axis`, world frame.
Eigen::Vector3f faceCentre(const BoxShape& shape, int axis, int side);
/// The face's four corners in order around it (world frame).
std::array<Eigen::Vector3f, 4> faceCorners(const BoxShape& shape, int axis, int side);
/// The front face's four corners (the +x face), for the front-face marker.
std::array<Eigen::Vector3f, 4> frontFaceCorners(const BoxShape& shape);
/// The box's 12 edges as world-frame segments.
std::vector<std::pair<Eigen::Vector3f, Eigen::Vector3f>> boxEdges(const BoxShape& shape);

/// The shape turned by `radians` about object axis `axis` through the box's centre
/// (right-hand rule: positive is counterclockwise looking from +axis towards the centre).
BoxShape rotatedAboutCentre(const BoxShape& shape, int axis, float radians);
/// The shape with edge `axis` set to `length` (clamped to kMinBoxEdge) and the face on
/// side -`side` kept where it was (the face on `side` moves).
BoxShape resizedKeepingFace(const BoxShape& shape, int axis, int side, float length);

/// Yaw, pitch, roll (degrees) of a rotation: R = Rz(yaw) * Ry(pitch) * Rx(roll), the
/// intrinsic z-y'-x'' angles of the box frame in the world; pitch in [-90, 90].
Eigen::Vector3f yawPitchRollDegrees(const Eigen::Matrix3f& rotation);
/// The rotation Rz(yaw) * Ry(pitch) * Rx(roll) of angles in degrees.
Eigen::Matrix3f rotationFromYawPitchRoll(float yawDegrees, float pitchDegrees, float rollDegrees);

}  // namespace hf::ui
