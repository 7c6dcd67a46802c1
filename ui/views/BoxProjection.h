#pragma once
// A box's twelve edges projected into a pinhole image (pure maths, no Qt), clipped at a
// near plane so that a box partly behind the camera still draws its visible part.

#include <Eigen/Core>
#include <array>
#include <vector>

#include "hf/annotate/BoxesFile.h"
#include "hf/core/Intrinsics.h"
#include "hf/core/Pose.h"

namespace hf::ui {

/// One projected edge: pixel end points; `edge` indexes boxEdges().
struct ProjectedEdge {
  Eigen::Vector2f a, b;
  int edge = 0;
};

/// The eight corners of a box in the world (metres): bit 0 of the index is +x, bit 1 +y,
/// bit 2 the top (z = sz); the base's centre is the object's origin.
std::array<Eigen::Vector3f, 8> boxCorners(const annotate::WorldBox& box);
/// Corner index pairs of the twelve edges: 0-3 the base, 4-7 the top, 8-11 the uprights.
const std::array<std::array<int, 2>, 12>& boxEdges();
/// The edges seen from T_world_camera with `intrinsics`, clipped at z = `near` (metres);
/// edges wholly behind it are left out. Pixels may fall outside the image.
std::vector<ProjectedEdge> projectBoxEdges(const annotate::WorldBox& box, const Pose& worldFromCamera,
                                           const Intrinsics& intrinsics, float near = 0.05f);

}  // namespace hf::ui
