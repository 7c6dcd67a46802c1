#include "hf/eval/OrientationError.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace hf::eval {

double orientationErrorRadians(const Eigen::Quaternionf& truth, const Eigen::Quaternionf& predicted) {
  const Eigen::Vector4d g = truth.coeffs().cast<double>();
  const Eigen::Vector4d q = predicted.coeffs().cast<double>();
  const double gn = g.norm(), qn = q.norm();
  if (!(gn > 0.0) || !(qn > 0.0)) return std::numbers::pi;
  const double dot = g.dot(q) / (gn * qn);
  return std::acos(std::clamp(2.0 * dot * dot - 1.0, -1.0, 1.0));
}

double OrientationErrorMean::meanDegrees() const {
  return count_ > 0 ? sum_ / double(count_) * 180.0 / std::numbers::pi : 0.0;
}

}  // namespace hf::eval
