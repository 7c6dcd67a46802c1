#pragma once
// Per-frame object poses (thesis §3.4): a box placed once in the world frame gives the
// object's pose in every frame from the camera pose,
//   T_camera_object = T_world_camera^-1 * T_world_object.

#include <vector>

#include "hf/annotate/BoxesFile.h"
#include "hf/core/Pose.h"
#include "hf/io/DatasetFrame.h"

namespace hf::annotate {

/// T_camera_object from T_world_camera and T_world_object (metres).
Pose cameraFromObject(const Pose& worldFromCamera, const Pose& worldFromObject);

/// The frame-JSON entry of a box seen from T_world_camera: id, class, T_camera_object
/// (base centre, as boxes.json) and the box size; the visible fraction is left unknown.
io::ObjectAnnotation annotateObject(const WorldBox& box, const Pose& worldFromCamera);

/// The eight corners of a box (world frame, metres).
std::vector<Eigen::Vector3f> boxCornersWorld(const WorldBox& box);

}  // namespace hf::annotate
