#pragma once
// Absolute trajectory error as the TUM RGB-D benchmark defines it (Sturm et al. 2012,
// evaluate_ate.py): estimated and ground-truth poses are associated by timestamp
// (greedily, closest pairs first, each pose used once, |dt| < maxDifference), the
// estimate's positions are rigidly aligned to the ground truth's (Horn's closed form,
// no scale), and the error of each pair is the distance between the aligned positions.

#include <filesystem>
#include <vector>

#include "hf/core/Pose.h"
#include "hf/io/TumTrajectory.h"

namespace hf::fusion {

struct TrajectoryError {
  int pairs = 0;         ///< associated pose pairs
  double rmse = 0.0;     ///< metres
  double mean = 0.0;     ///< metres
  double median = 0.0;   ///< metres
  double max = 0.0;      ///< metres
  Eigen::Isometry3d alignment = Eigen::Isometry3d::Identity();  ///< maps estimate positions onto ground truth
  std::vector<double> errors;  ///< metres, per pair in estimate order
};

/// ATE of `estimate` against `groundTruth`; throws hf::Error when fewer than 3 poses associate.
TrajectoryError absoluteTrajectoryError(const io::TumTrajectory& estimate, const io::TumTrajectory& groundTruth,
                                        double maxDifference = 0.02);

/// A trajectory from a TUM file (groundtruth.txt, an estimate) or a 7-Scenes folder
/// (frame-NNNNNN.pose.txt, timestamp NNNNNN / 30 s as the 7-Scenes source gives frames).
io::TumTrajectory readTrajectory(const std::filesystem::path& path);

}  // namespace hf::fusion
