#pragma once
// Where a detection lies in its image (pure maths, no Qt): its box's twelve edges
// projected with the frame's intrinsics and clipped at a near plane, the label anchor,
// and the object mask of a frame (each box's silhouette limited to the pixels whose
// depth lies inside the box). A detection is T_camera_object-like: centre and
// orientation in the camera frame, edge lengths in metres, corners as
// detect::boxCorners numbers them (bit 0: +x, bit 1: +y, bit 2: +z).

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include "hf/core/Image.h"
#include "hf/core/Intrinsics.h"
#include "hf/detect/Detection.h"

namespace hf::ui {

/// One projected edge: pixel end points (pixel centres at integers); `edge` indexes detectionBoxEdges().
struct DetectionEdge {
  Eigen::Vector2f a, b;
  int edge = 0;
};

/// Corner index pairs of the box's twelve edges: corners that differ in one bit.
const std::array<std::array<int, 2>, 12>& detectionBoxEdges();
/// The pixel of a camera-frame point (metres); nullopt when z <= `near`.
std::optional<Eigen::Vector2f> projectPoint(const Eigen::Vector3f& point, const Intrinsics& intrinsics,
                                            float near = 0.05f);
/// The edges of the detection's box, clipped at z = `near` (metres); edges wholly behind
/// it are left out. Pixels may fall outside the image.
std::vector<DetectionEdge> projectDetectionBox(const detect::Detection& detection, const Intrinsics& intrinsics,
                                               float near = 0.05f);
/// Where the label goes: the projected corner highest in the image (smallest v), or the
/// centre's pixel; nullopt when the box is behind the camera.
std::optional<Eigen::Vector2f> labelAnchor(const detect::Detection& detection, const Intrinsics& intrinsics);
/// True when the camera-frame point (metres) lies inside the detection's box.
bool insideBox(const detect::Detection& detection, const Eigen::Vector3f& point);
/// Per pixel, 1 + the index of the first (strongest) detection whose box holds the
/// pixel's back-projected depth point, 0 for none or no depth. `depth` (metres) has the
/// intrinsics' size.
Image<std::uint16_t> detectionMask(const std::vector<detect::Detection>& detections, const Image<float>& depth,
                                   const Intrinsics& intrinsics);

}  // namespace hf::ui
