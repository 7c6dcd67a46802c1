#pragma once
// Orientation error of the thesis (Eq. 14): d = arccos(2 (g·q)^2 - 1), the rotation angle
// between ground truth g and prediction q (both unit quaternions; q and -q are the same).

#include <Eigen/Geometry>

namespace hf::eval {

/// The angle in radians, [0, pi]; the quaternions are normalised first (a zero one gives pi).
double orientationErrorRadians(const Eigen::Quaternionf& truth, const Eigen::Quaternionf& predicted);

/// A running mean of orientation errors.
class OrientationErrorMean {
 public:
  void add(double radians) {
    sum_ += radians;
    ++count_;
  }
  long count() const { return count_; }
  /// Mean in degrees; 0 when nothing was added (never NaN).
  double meanDegrees() const;

 private:
  double sum_ = 0.0;
  long count_ = 0;
};

}  // namespace hf::eval
