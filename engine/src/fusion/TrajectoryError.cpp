#include "hf/fusion/TrajectoryError.h"

#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <optional>
#include <string>

#include "hf/core/Error.h"
#include "hf/core/NumberedName.h"
#include "hf/io/AtomicFile.h"
#include "hf/io/SevenScenesSource.h"

namespace hf::fusion {

TrajectoryError absoluteTrajectoryError(const io::TumTrajectory& estimate, const io::TumTrajectory& groundTruth,
                                        double maxDifference) {
  // Association (TUM associate.py): candidate pairs within maxDifference, closest first.
  std::vector<std::size_t> gtOrder(groundTruth.size());
  for (std::size_t i = 0; i < gtOrder.size(); ++i) gtOrder[i] = i;
  std::sort(gtOrder.begin(), gtOrder.end(),
            [&](std::size_t a, std::size_t b) { return groundTruth[a].timestamp < groundTruth[b].timestamp; });
  struct Candidate {
    double difference;
    std::size_t est, gt;
  };
  std::vector<Candidate> candidates;
  for (std::size_t e = 0; e < estimate.size(); ++e) {
    const double t = estimate[e].timestamp;
    auto it = std::lower_bound(gtOrder.begin(), gtOrder.end(), t - maxDifference,
                               [&](std::size_t g, double value) { return groundTruth[g].timestamp < value; });
    for (; it != gtOrder.end() && groundTruth[*it].timestamp < t + maxDifference; ++it) {
      const double d = std::abs(groundTruth[*it].timestamp - t);
      if (d < maxDifference) candidates.push_back({d, e, *it});
    }
  }
  std::stable_sort(candidates.begin(), candidates.end(),
                   [](const Candidate& a, const Candidate& b) { return a.difference < b.difference; });
  std::vector<char> estUsed(estimate.size(), 0), gtUsed(groundTruth.size(), 0);
  std::vector<std::pair<std::size_t, std::size_t>> pairs;
  for (const Candidate& c : candidates) {
    if (estUsed[c.est] || gtUsed[c.gt]) continue;
    estUsed[c.est] = gtUsed[c.gt] = 1;
    pairs.emplace_back(c.est, c.gt);
  }
  std::sort(pairs.begin(), pairs.end());
  if (pairs.size() < 3)
    throw Error("ATE: only " + std::to_string(pairs.size()) + " of " + std::to_string(estimate.size()) +
                " estimated poses have a ground-truth pose within " + std::to_string(maxDifference) +
                " s; need at least 3 (do the timestamps use the same clock?)");

  // Horn / Umeyama without scale.
  const std::size_t n = pairs.size();
  Eigen::Matrix3Xd est(3, n), gt(3, n);
  for (std::size_t i = 0; i < n; ++i) {
    est.col(Eigen::Index(i)) = estimate[pairs[i].first].pose.translation().cast<double>();
    gt.col(Eigen::Index(i)) = groundTruth[pairs[i].second].pose.translation().cast<double>();
  }
  const Eigen::Vector3d estMean = est.rowwise().mean(), gtMean = gt.rowwise().mean();
  const Eigen::Matrix3Xd estCentred = est.colwise() - estMean, gtCentred = gt.colwise() - gtMean;
  const Eigen::Matrix3d covariance = gtCentred * estCentred.transpose();
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(covariance, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d S = Eigen::Matrix3d::Identity();
  if (svd.matrixU().determinant() * svd.matrixV().determinant() < 0.0) S(2, 2) = -1.0;
  const Eigen::Matrix3d R = svd.matrixU() * S * svd.matrixV().transpose();
  TrajectoryError result;
  result.alignment.linear() = R;
  result.alignment.translation() = gtMean - R * estMean;
  result.pairs = int(n);
  result.errors.resize(n);
  double sum = 0.0, sum2 = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const double e = (result.alignment * est.col(Eigen::Index(i)) - gt.col(Eigen::Index(i))).norm();
    result.errors[i] = e;
    sum += e;
    sum2 += e * e;
    result.max = std::max(result.max, e);
  }
  result.rmse = std::sqrt(sum2 / double(n));
  result.mean = sum / double(n);
  std::vector<double> sorted = result.errors;
  std::sort(sorted.begin(), sorted.end());
  result.median = n % 2 ? sorted[n / 2] : 0.5 * (sorted[n / 2 - 1] + sorted[n / 2]);
  return result;
}

io::TumTrajectory readTrajectory(const std::filesystem::path& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw Error("trajectory " + path.string() + " does not exist");
  if (!std::filesystem::is_directory(path, ec)) return io::readTumTrajectory(path);
  io::TumTrajectory trajectory;
  for (const auto& entry : std::filesystem::directory_iterator(path)) {
    const std::string name = entry.path().filename().string();
    const std::optional<long long> index = numberInName(name, "frame-", ".pose.txt");
    if (!index) continue;
    io::TimedPose timed;
    timed.timestamp = double(*index) / 30.0;
    timed.pose = io::parseSevenScenesPose(io::readFileText(entry.path()), entry.path().string());
    trajectory.push_back(timed);
  }
  if (trajectory.empty())
    throw Error(path.string() + " is a folder without frame-*.pose.txt files; give a TUM trajectory file or a "
                                "7-Scenes folder");
  std::sort(trajectory.begin(), trajectory.end(),
            [](const io::TimedPose& a, const io::TimedPose& b) { return a.timestamp < b.timestamp; });
  return trajectory;
}

}  // namespace hf::fusion
