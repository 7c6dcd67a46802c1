#include "hf/annotate/Placement.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "hf/core/Error.h"
#include "hf/core/Random.h"

namespace hf::annotate {

namespace {

struct Plane {
  Eigen::Vector3f normal = Eigen::Vector3f::UnitZ();
  float offset = 0.0f;
};

// Least-squares plane through points (smallest eigenvector of the covariance).
Plane fitPlane(const std::vector<Eigen::Vector3f>& points) {
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const auto& p : points) mean += p.cast<double>();
  mean /= double(points.size());
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  for (const auto& p : points) {
    const Eigen::Vector3d d = p.cast<double>() - mean;
    covariance += d * d.transpose();
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(covariance);
  Plane plane;
  plane.normal = solver.eigenvectors().col(0).cast<float>().normalized();
  plane.offset = -plane.normal.dot(mean.cast<float>());
  return plane;
}

}  // namespace

Eigen::Vector3f defaultBoxSize(int /*classId*/) { return Eigen::Vector3f(0.5f, 0.5f, 0.9f); }

PlacementResult placeBoxAtClick(const Image<fusion::Float3>& vertices, const Pose& worldFromCamera, int u, int v,
                                int id, int classId, const Eigen::Vector3f& size, const PlacementOptions& options) {
  const std::string where = "box placement at pixel " + std::to_string(u) + "," + std::to_string(v);
  HF_REQUIRE(!vertices.empty(), where + ": the model render is empty");
  if (u < 0 || v < 0 || u >= vertices.width() || v >= vertices.height())
    throw Error(where + ": outside the " + std::to_string(vertices.width()) + "x" + std::to_string(vertices.height()) +
                " image");
  // The clicked surface point, or the nearest model hit around it.
  int bestDistance = std::numeric_limits<int>::max();
  Eigen::Vector3f point = Eigen::Vector3f::Zero();
  const int r = options.clickSearchPixels;
  for (int y = std::max(0, v - r); y <= std::min(vertices.height() - 1, v + r); ++y)
    for (int x = std::max(0, u - r); x <= std::min(vertices.width() - 1, u + r); ++x) {
      const int d = (x - u) * (x - u) + (y - v) * (y - v);
      if (vertices(x, y).valid() && d < bestDistance) {
        bestDistance = d;
        point = vertices(x, y).toEigen();
      }
    }
  if (bestDistance == std::numeric_limits<int>::max())
    throw Error(where + ": the model has no surface there (click on the reconstruction)");

  // Candidate plane points: model points near the click, subsampled evenly.
  std::vector<Eigen::Vector3f> points;
  const float radius2 = options.searchRadius * options.searchRadius;
  std::int64_t valid = 0;
  for (std::int64_t i = 0; i < vertices.pixelCount(); ++i) valid += vertices.data()[i].valid();
  const std::int64_t step = std::max<std::int64_t>(1, valid / std::max(1, options.maxPoints));
  std::int64_t seen = 0;
  for (std::int64_t i = 0; i < vertices.pixelCount(); ++i) {
    const fusion::Float3 p = vertices.data()[i];
    if (!p.valid() || (seen++ % step) != 0) continue;
    const Eigen::Vector3f e = p.toEigen();
    if ((e - point).squaredNorm() <= radius2) points.push_back(e);
  }
  if (points.size() < 3) throw Error(where + ": too few model points around the click to find a supporting plane");

  // Up in the image: the camera's -y axis in the world.
  const Eigen::Vector3f up = -(worldFromCamera.linear() * Eigen::Vector3f::UnitY()).normalized();
  const float minCos = std::cos(options.maxTiltDegrees * 3.14159265f / 180.0f);
  Plane best;
  std::int64_t bestInliers = 0;
  CounterRng rng(options.seed, 0x504C414E, 0);
  const std::uint32_t n = std::uint32_t(points.size());
  for (int it = 0; it < options.iterations; ++it) {
    const Eigen::Vector3f& a = points[rng.below(n)];
    const Eigen::Vector3f& b = points[rng.below(n)];
    const Eigen::Vector3f& c = points[rng.below(n)];
    Eigen::Vector3f normal = (b - a).cross(c - a);
    if (normal.norm() < 1e-6f) continue;
    normal.normalize();
    if (normal.dot(up) < 0.0f) normal = -normal;
    if (normal.dot(up) < minCos) continue;
    const float offset = -normal.dot(a);
    // The support is below the clicked point.
    if (normal.dot(point) + offset < -options.inlierDistance) continue;
    std::int64_t inliers = 0;
    for (const auto& p : points) inliers += std::abs(normal.dot(p) + offset) <= options.inlierDistance;
    if (inliers > bestInliers) {
      bestInliers = inliers;
      best = Plane{normal, offset};
    }
  }
  if (bestInliers < 3)
    throw Error(where + ": no supporting plane (floor or table) facing up was found around the click");
  // Refine on the inliers.
  std::vector<Eigen::Vector3f> inlierPoints;
  for (const auto& p : points)
    if (std::abs(best.normal.dot(p) + best.offset) <= options.inlierDistance) inlierPoints.push_back(p);
  Plane plane = fitPlane(inlierPoints);
  if (plane.normal.dot(up) < 0.0f) {
    plane.normal = -plane.normal;
    plane.offset = -plane.offset;
  }

  PlacementResult result;
  result.surfacePoint = point;
  result.planeNormal = plane.normal;
  result.planeOffset = plane.offset;
  result.inliers = int(inlierPoints.size());
  const Eigen::Vector3f z = plane.normal;
  Eigen::Vector3f x = worldFromCamera.linear() * Eigen::Vector3f::UnitX();
  x = (x - x.dot(z) * z);
  if (x.norm() < 1e-4f) x = z.unitOrthogonal();
  x.normalize();
  const Eigen::Vector3f y = z.cross(x);
  Pose pose = Pose::Identity();
  pose.linear().col(0) = x;
  pose.linear().col(1) = y;
  pose.linear().col(2) = z;
  pose.translation() = point - (z.dot(point) + plane.offset) * z;
  result.box = WorldBox{id, classId, "", pose, size};
  validateWorldBox(result.box, where);
  return result;
}

}  // namespace hf::annotate
