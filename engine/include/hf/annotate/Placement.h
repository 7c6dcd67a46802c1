#pragma once
// One-click box placement (the thesis's "single click per video"): a pixel of a model
// render (a world-frame vertex map) and a class give a box that stands on the supporting
// plane, its z axis along the plane's normal. The plane is fitted with RANSAC to the
// model points around the click, among planes facing "up" for a roughly upright camera
// (the image's up direction).
//
//   given a size  the box is centred under the clicked surface point, its x axis along
//                 the camera's x axis projected onto the plane (the thesis's tool);
//   no size       the box is fitted to the clicked object: the model points above the
//                 plane connected to the clicked point (region growing), their footprint's
//                 minimum-area rectangle (yaw, x-y size, centre) and height, plus a margin;
//                 of the four yaws that fit, the one whose +x face (the front) faces the
//                 camera most.

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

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
  // Fitting a box to the clicked object (no size given):
  float floorMargin = 0.015f;      ///< metres above the plane that still belong to the supporting surface
  float objectRadius = 0.8f;       ///< metres (along the plane) from the clicked point the object may reach
  float connectDistance = 0.03f;   ///< object points closer than this are connected (region growing)
  float fitMargin = 0.01f;         ///< metres added to each side of the fitted box (and to its top)
  float trimFraction = 0.005f;     ///< of the points ignored at either end of an extent (stray points)
  int minObjectPoints = 20;        ///< fewer connected points above the plane: no object to fit
};

/// A supporting plane n . x + offset = 0, n unit and pointing up.
struct SupportPlane {
  Eigen::Vector3f normal = Eigen::Vector3f::UnitZ();
  float offset = 0.0f;
  int inliers = 0;
  float height(const Eigen::Vector3f& p) const { return normal.dot(p) + offset; }
};

struct PlacementResult {
  WorldBox box;
  Eigen::Vector3f surfacePoint = Eigen::Vector3f::Zero();  ///< the clicked model point (world, metres)
  Eigen::Vector3f planeNormal = Eigen::Vector3f::UnitZ();  ///< unit, pointing up (world)
  float planeOffset = 0.0f;  ///< the plane is n . x + offset = 0
  int inliers = 0;           ///< model points on the plane
  bool fitted = false;       ///< the box was fitted to the object (no size given)
  int objectPoints = 0;      ///< model points of the object the box was fitted to
};

/// Places a box with `id` and `classId` under pixel (u, v) of a model render seen from
/// T_world_camera: of `size` (metres) when given, else fitted to the clicked object (see
/// above). `moreModelPoints` (world, metres; e.g. renders of the model from other sides)
/// join the render's points in the object fit, which then sees the object's far side too.
/// Throws hf::Error when there is no model surface near the pixel, no supporting plane,
/// or (fitting) no object above the plane at the click.
PlacementResult placeBoxAtClick(const Image<fusion::Float3>& worldVertices, const Pose& worldFromCamera, int u, int v,
                                int id, int classId, const std::optional<Eigen::Vector3f>& size,
                                const PlacementOptions& options = {},
                                std::span<const Eigen::Vector3f> moreModelPoints = {});

/// The plane that supports `above` (a point on an object): RANSAC over `points` (world)
/// within options.searchRadius of it, among planes within options.maxTiltDegrees of `up`
/// and not above the point, then least squares on the inliers. Throws hf::Error
/// (starting with `where`) when none is found.
SupportPlane findSupportPlane(std::span<const Eigen::Vector3f> points, const Eigen::Vector3f& above,
                              const Eigen::Vector3f& up, const PlacementOptions& options, const std::string& where);

/// The points of `points` higher than options.floorMargin above `plane`, within
/// options.objectRadius (along the plane) of `seed`, connected to the point nearest
/// `seed` through steps shorter than options.connectDistance. Empty when none is there.
std::vector<Eigen::Vector3f> connectedObjectPoints(std::span<const Eigen::Vector3f> points, const Eigen::Vector3f& seed,
                                                   const SupportPlane& plane, const PlacementOptions& options);

/// The indices of the largest set of `points` connected through steps shorter than
/// `connectDistance`.
std::vector<int> largestConnectedSet(std::span<const Eigen::Vector3f> points, float connectDistance);

/// The box standing on `plane` that holds `objectPoints`: yaw and footprint from the
/// minimum-area rectangle of their projection onto the plane, height from the highest,
/// both trimmed by options.trimFraction and grown by options.fitMargin. Of the four yaws,
/// the one whose +x axis points most along `front` (a direction; its part along the
/// plane counts). Throws hf::Error with fewer than 3 points.
WorldBox fitBoxOnPlane(std::span<const Eigen::Vector3f> objectPoints, const SupportPlane& plane,
                       const Eigen::Vector3f& front, int id, int classId, const PlacementOptions& options);

/// The default box size (metres, edge lengths x y z) of a class: 0.5 x 0.5 x 0.9 m, a
/// chair, for every class unless the caller has better knowledge.
Eigen::Vector3f defaultBoxSize(int classId);

}  // namespace hf::annotate
