#pragma once
// What the detector finds in a frame, as plain values: objects (class, centre,
// orientation, score, box) and, on request, the normalised Hough space, its projections
// and its strongest cells.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <vector>

#include "hf/detect/HoughGeometry.h"

namespace hf::detect {

struct Detection {
  int classId = 0;  ///< the object class with most votes (>= 1; 0 when no class votes reached it)
  Eigen::Vector3f centre = Eigen::Vector3f::Zero();  ///< object (box) centre, camera frame, metres
  /// Rotation of T_camera_object from the modal orientation bin (qw >= 0).
  Eigen::Quaternionf orientation = Eigen::Quaternionf::Identity();
  float score = 0.0f;  ///< normalised vote mass inside the mean-shift window, in [0, 1]
  Eigen::Vector3f size = Eigen::Vector3f::Zero();  ///< box edge lengths for the class, metres
  std::vector<double> classScores;  ///< vote mass per class 0 .. classCount-1 (class 0 = background)
};

/// The normalised Hough space of one frame: cell mass / total mass, x fastest.
struct HoughSpace {
  HoughGeometry geometry;
  std::vector<float> mass;  ///< [nz, ny, nx], sums to 1 (all 0 without votes)
  double totalVotes = 0.0;  ///< the vote mass before normalisation
};

/// Which way a Hough-space picture looks: along z (x right, y down, as the image) or
/// along y (x right, z down: near the camera at the top).
enum class HoughView { AlongZ, AlongY };

/// The normalised Hough space of one frame summed along one axis: what a 2D view of
/// the vote grid shows, without the grid (Detector::houghProjection).
struct HoughProjection {
  HoughView view = HoughView::AlongZ;
  HoughGeometry geometry;
  int width = 0;            ///< geometry.nx
  int height = 0;           ///< geometry.ny (AlongZ) or geometry.nz (AlongY)
  std::vector<float> mass;  ///< [height, width], x fastest; sums to 1 (all 0 without votes)
  double totalVotes = 0.0;  ///< the vote mass before normalisation

  float at(int x, int y) const { return mass[std::size_t(y) * std::size_t(width) + std::size_t(x)]; }
};

/// One cell of the Hough space with its normalised mass (Detector::houghCellsAbove).
struct HoughCell {
  int ix = 0, iy = 0, iz = 0;
  float mass = 0.0f;                                 ///< cell mass / frame's vote mass
  Eigen::Vector3f centre = Eigen::Vector3f::Zero();  ///< the cell centre, camera frame, metres
};

/// What the second pass found for one region of the Hough space.
struct RegionVotes {
  std::vector<double> classScores;       ///< vote mass per class (class 0 = background)
  std::vector<double> orientationVotes;  ///< vote mass per orientation bin
  double mass = 0.0;                     ///< normalised vote mass of the votes inside
  int classId = 0;                       ///< argmax over the object classes; 0 when none
  Eigen::Quaternionf orientation = Eigen::Quaternionf::Identity();  ///< modal bin; identity when none
  bool hasOrientation = false;
};

struct FrameDetections {
  std::int64_t frameIndex = 0;
  std::vector<Detection> detections;  ///< strongest first
  std::int64_t validPixels = 0;       ///< pixels with depth that voted (after the stride)
  double totalVotes = 0.0;            ///< vote mass cast into the Hough space
};

}  // namespace hf::detect
