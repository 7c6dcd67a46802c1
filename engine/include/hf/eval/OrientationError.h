#pragma once
// Orientation error of the thesis (Eq. 14): d = arccos(2 (g·q)^2 - 1), the rotation angle
// between ground truth g and prediction q (both unit quaternions; q and -q are the same).

#include <Eigen/Geometry>
#include <vector>

namespace hf::eval {

/// The angle in radians, [0, pi]; the quaternions are normalised first (a zero one gives pi).
double orientationErrorRadians(const Eigen::Quaternionf& truth, const Eigen::Quaternionf& predicted);

/// The orientation errors of a test set: their mean (the thesis's figure) and, since a
/// few front/back or yaw confusions move the mean far more than the typical object,
/// their median, percentiles and the share within a bound.
class OrientationErrors {
 public:
  void add(double radians) { errors_.push_back(radians); }
  long count() const { return long(errors_.size()); }
  /// Mean in degrees; 0 when nothing was added (never NaN).
  double meanDegrees() const;
  /// The p-th percentile in degrees (p in [0, 100], linear between the nearest ranks; 50
  /// is the median); 0 when nothing was added.
  double percentileDegrees(double p) const;
  /// The share of errors of at most `degrees`; 0 when nothing was added.
  double shareWithinDegrees(double degrees) const;

 private:
  std::vector<double> errors_;  ///< radians, in the order added
};

}  // namespace hf::eval
