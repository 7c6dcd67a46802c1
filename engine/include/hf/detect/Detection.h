#pragma once
// What the detector finds in a frame, as plain values: objects (class, centre,
// orientation, score, box) and, on request, the normalised Hough space.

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
