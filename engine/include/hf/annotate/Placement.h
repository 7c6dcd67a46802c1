#pragma once
// One-click box placement (the thesis's "single click per video"): a pixel of a model
// render (a world-frame vertex map) and a class with its default size give a box that
// stands on the supporting plane, centred under the clicked surface point, its z axis
// along the plane's normal and its x axis along the camera's x axis projected onto the
// plane. The plane is fitted with RANSAC to the model points around the click, among
// planes facing "up" for a roughly upright camera (the image's up direction).

#include <Eigen/Core>
#include <cstdint>

#include "hf/annotate/BoxesFile.h"
#include "hf/core/Image.h"
#include "hf/core/Pose.h"
#include "hf/fusion/Float3.h"

namespace hf::annotate {

struct PlacementOptions {
  float searchRadius = 1.5f;       ///< metres around the clicked point whose model points may be the plane
  float inlierDistance = 0.01f;    ///< metres from the plane
  float maxTiltDegrees = 40.0f;    ///< largest angle between the plane normal and the image's up direction
  int iterations = 300;            ///< RANSAC hypotheses
  int maxPoints = 20000;           ///< model points sampled for the fit
  int clickSearchPixels = 6;       ///< a click on a pixel without model hit takes the nearest hit this close
  std::uint64_t seed = 1;
};

struct PlacementResult {
  WorldBox box;
  Eigen::Vector3f surfacePoint = Eigen::Vector3f::Zero();  ///< the clicked model point (world, metres)
  Eigen::Vector3f planeNormal = Eigen::Vector3f::UnitZ();  ///< unit, pointing up (world)
  float planeOffset = 0.0f;  ///< the plane is n . x + offset = 0
  int inliers = 0;           ///< model points on the plane
};

/// Places a box of `size` (metres) with `id` and `classId` under pixel (u, v) of a
/// model render seen from T_world_camera. Throws hf::Error when there is no model
/// surface near the pixel or no supporting plane is found.
PlacementResult placeBoxAtClick(const Image<fusion::Float3>& worldVertices, const Pose& worldFromCamera, int u, int v,
                                int id, int classId, const Eigen::Vector3f& size, const PlacementOptions& options = {});

/// The default box size (metres, edge lengths x y z) of a class: 0.5 x 0.5 x 0.9 m, a
/// chair, for every class unless the caller has better knowledge.
Eigen::Vector3f defaultBoxSize(int classId);

}  // namespace hf::annotate
