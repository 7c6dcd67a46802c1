#include "detect/OrientationEstimate.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "hf/forest/TreeModel.h"

namespace hf::detect {

namespace {

/// Bins whose kernel scores are compared: the heaviest ones (the mode of the density
/// lies among them in practice, and scoring every bin against every bin is quadratic).
constexpr std::size_t kStartCandidates = 32;
constexpr int kMeanShiftIterations = 30;

struct Bin {
  Eigen::Vector4d q;  // (w, x, y, z), unit
  double votes;
  int index;
};

Eigen::Vector4d binRotation(const forest::OrientationGeometry& geometry, int bin) {
  float qx, qy, qz;
  forest::orientationBinCentre(geometry, bin, qx, qy, qz);
  const double w = std::sqrt(std::max(0.0, 1.0 - double(qx) * qx - double(qy) * qy - double(qz) * qz));
  return Eigen::Vector4d(w, qx, qy, qz).normalized();
}

Eigen::Quaternionf canonical(Eigen::Vector4d q) {
  if (q[0] < 0.0) q = -q;
  return Eigen::Quaternionf(float(q[0]), float(q[1]), float(q[2]), float(q[3]));
}

}  // namespace

bool modalOrientation(const forest::OrientationGeometry& geometry, const unsigned long long* votes,
                      Eigen::Quaternionf& q) {
  const int n = geometry.bins * geometry.bins * geometry.bins;
  int best = -1;
  unsigned long long bestVotes = 0;
  for (int b = 0; b < n; ++b)
    if (votes[b] > bestVotes) {
      bestVotes = votes[b];
      best = b;
    }
  q = Eigen::Quaternionf::Identity();
  if (best < 0) return false;
  q = canonical(binRotation(geometry, best));
  return true;
}

bool refinedOrientation(const forest::OrientationGeometry& geometry, const unsigned long long* votes,
                        float kernelDegrees, Eigen::Quaternionf& q) {
  const int n = geometry.bins * geometry.bins * geometry.bins;
  std::vector<Bin> bins;
  for (int b = 0; b < n; ++b)
    if (votes[b] > 0) bins.push_back({binRotation(geometry, b), double(votes[b]), b});
  q = Eigen::Quaternionf::Identity();
  if (bins.empty()) return false;
  const double reach = std::cos(0.5 * double(kernelDegrees) * std::numbers::pi / 180.0);
  // Heaviest bins first (ties: lower bin index), so the candidates do not depend on order.
  std::vector<std::size_t> order(bins.size());
  for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
  const std::size_t candidates = std::min(kStartCandidates, order.size());
  std::partial_sort(order.begin(), order.begin() + std::ptrdiff_t(candidates), order.end(),
                    [&](std::size_t a, std::size_t b) {
                      return bins[a].votes != bins[b].votes ? bins[a].votes > bins[b].votes
                                                            : bins[a].index < bins[b].index;
                    });
  std::size_t start = order[0];
  double bestScore = -1.0;
  for (std::size_t c = 0; c < candidates; ++c) {
    const Bin& candidate = bins[order[c]];
    double score = 0.0;
    for (const Bin& b : bins)
      if (std::abs(candidate.q.dot(b.q)) >= reach) score += b.votes;
    if (score > bestScore) {
      bestScore = score;
      start = order[c];
    }
  }
  Eigen::Vector4d mean = bins[start].q;
  for (int iteration = 0; iteration < kMeanShiftIterations; ++iteration) {
    Eigen::Vector4d sum = Eigen::Vector4d::Zero();
    for (const Bin& b : bins) {
      const double d = mean.dot(b.q);
      if (std::abs(d) >= reach) sum += b.votes * (d < 0.0 ? -b.q : b.q);
    }
    if (!(sum.norm() > 0.0)) break;
    const Eigen::Vector4d next = sum.normalized();
    const bool still = std::abs(next.dot(mean)) > 1.0 - 1e-12;
    mean = next;
    if (still) break;
  }
  q = canonical(mean);
  return true;
}

}  // namespace hf::detect
