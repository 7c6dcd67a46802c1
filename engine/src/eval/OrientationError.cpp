#include "hf/eval/OrientationError.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>

namespace hf::eval {

double orientationErrorRadians(const Eigen::Quaternionf& truth, const Eigen::Quaternionf& predicted) {
  const Eigen::Vector4d g = truth.coeffs().cast<double>();
  const Eigen::Vector4d q = predicted.coeffs().cast<double>();
  const double gn = g.norm(), qn = q.norm();
  if (!(gn > 0.0) || !(qn > 0.0)) return std::numbers::pi;
  const double dot = g.dot(q) / (gn * qn);
  return std::acos(std::clamp(2.0 * dot * dot - 1.0, -1.0, 1.0));
}

namespace {
constexpr double kDegreesPerRadian = 180.0 / std::numbers::pi;
}

double OrientationErrors::meanDegrees() const {
  if (errors_.empty()) return 0.0;
  // Summed in the order added, as the running sum it replaced.
  return std::accumulate(errors_.begin(), errors_.end(), 0.0) / double(errors_.size()) * kDegreesPerRadian;
}

double OrientationErrors::percentileDegrees(double p) const {
  if (errors_.empty()) return 0.0;
  std::vector<double> sorted = errors_;
  std::sort(sorted.begin(), sorted.end());
  const double rank = std::clamp(p, 0.0, 100.0) / 100.0 * double(sorted.size() - 1);
  const std::size_t below = std::size_t(rank);
  const std::size_t above = std::min(below + 1, sorted.size() - 1);
  const double t = rank - double(below);
  return (sorted[below] + t * (sorted[above] - sorted[below])) * kDegreesPerRadian;
}

double OrientationErrors::shareWithinDegrees(double degrees) const {
  if (errors_.empty()) return 0.0;
  const double bound = degrees / kDegreesPerRadian;
  const auto within = std::count_if(errors_.begin(), errors_.end(), [&](double e) { return e <= bound; });
  return double(within) / double(errors_.size());
}

}  // namespace hf::eval
