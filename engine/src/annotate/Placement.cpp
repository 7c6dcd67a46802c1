#include "hf/annotate/Placement.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <unordered_map>
#include <vector>

#include "hf/core/Error.h"
#include "hf/core/Random.h"

namespace hf::annotate {

namespace {

constexpr float kPi = 3.14159265f;

// Least-squares plane through points (smallest eigenvector of the covariance).
SupportPlane fitPlane(const std::vector<Eigen::Vector3f>& points) {
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const auto& p : points) mean += p.cast<double>();
  mean /= double(points.size());
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  for (const auto& p : points) {
    const Eigen::Vector3d d = p.cast<double>() - mean;
    covariance += d * d.transpose();
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(covariance);
  SupportPlane plane;
  plane.normal = solver.eigenvectors().col(0).cast<float>().normalized();
  plane.offset = -plane.normal.dot(mean.cast<float>());
  return plane;
}

// A spatial hash of cubic cells: neighbours within one cell edge are in the 27 cells
// around a point's, so region growing costs O(points) rather than O(points^2).
class PointGrid {
 public:
  PointGrid(std::span<const Eigen::Vector3f> points, float cell) : points_(points), inverse_(1.0f / cell) {
    for (int i = 0; i < int(points.size()); ++i) cells_[key(cellOf(points[std::size_t(i)]))].push_back(i);
  }
  template <class F>
  void forNeighbours(const Eigen::Vector3f& p, float distance, F&& f) const {
    const Eigen::Vector3i c = cellOf(p);
    const float d2 = distance * distance;
    for (int dz = -1; dz <= 1; ++dz)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          const auto it = cells_.find(key(c + Eigen::Vector3i(dx, dy, dz)));
          if (it == cells_.end()) continue;
          for (int j : it->second)
            if ((points_[std::size_t(j)] - p).squaredNorm() <= d2) f(j);
        }
  }

 private:
  Eigen::Vector3i cellOf(const Eigen::Vector3f& p) const {
    return Eigen::Vector3i(int(std::floor(p.x() * inverse_)), int(std::floor(p.y() * inverse_)),
                           int(std::floor(p.z() * inverse_)));
  }
  static std::int64_t key(const Eigen::Vector3i& c) {
    return (std::int64_t(c.x() & 0x1FFFFF) << 42) | (std::int64_t(c.y() & 0x1FFFFF) << 21) | std::int64_t(c.z() & 0x1FFFFF);
  }
  std::span<const Eigen::Vector3f> points_;
  float inverse_;
  std::unordered_map<std::int64_t, std::vector<int>> cells_;
};

// The points reachable from `start` through steps no longer than `distance`.
std::vector<int> growRegion(const PointGrid& grid, std::span<const Eigen::Vector3f> points, int start, float distance,
                            std::vector<char>& visited) {
  std::vector<int> region{start};
  visited[std::size_t(start)] = 1;
  for (std::size_t next = 0; next < region.size(); ++next)
    grid.forNeighbours(points[std::size_t(region[next])], distance, [&](int j) {
      if (!visited[std::size_t(j)]) {
        visited[std::size_t(j)] = 1;
        region.push_back(j);
      }
    });
  return region;
}

// Lower and upper values of `values` with `trim` of them left out at each end.
std::pair<float, float> trimmedRange(std::vector<float>& values, float trim) {
  const std::size_t n = values.size();
  const std::size_t k = std::min(n - 1, std::size_t(std::floor(double(trim) * double(n))));
  std::nth_element(values.begin(), values.begin() + std::ptrdiff_t(k), values.end());
  const float low = values[k];
  std::nth_element(values.begin(), values.begin() + std::ptrdiff_t(n - 1 - k), values.end());
  return {low, values[n - 1 - k]};
}

struct Rectangle {
  float angle = 0.0f;  // radians, of the rectangle's first axis in the plane basis
  Eigen::Vector2f low = Eigen::Vector2f::Zero(), high = Eigen::Vector2f::Zero();
  float area() const { return (high - low).prod(); }
};

Rectangle trimmedRectangle(const std::vector<Eigen::Vector2f>& footprint, float angle, float trim,
                           std::vector<float>& scratch) {
  const Eigen::Vector2f a(std::cos(angle), std::sin(angle)), b(-a.y(), a.x());
  Rectangle r;
  r.angle = angle;
  for (int axis = 0; axis < 2; ++axis) {
    const Eigen::Vector2f& d = axis == 0 ? a : b;
    scratch.resize(footprint.size());
    for (std::size_t i = 0; i < footprint.size(); ++i) scratch[i] = d.dot(footprint[i]);
    const auto [low, high] = trimmedRange(scratch, trim);
    r.low[axis] = low;
    r.high[axis] = high;
  }
  return r;
}

// The minimum-area rectangle over yaw (trimmed extents, so stray points do not widen it):
// 1-degree steps over a quarter turn, then 0.1-degree steps around the best.
Rectangle minimumAreaRectangle(const std::vector<Eigen::Vector2f>& footprint, float trim) {
  std::vector<float> scratch;
  Rectangle best;
  float bestArea = std::numeric_limits<float>::max();
  auto consider = [&](float angle) {
    const Rectangle r = trimmedRectangle(footprint, angle, trim, scratch);
    if (r.area() < bestArea) bestArea = r.area(), best = r;
  };
  for (int degrees = 0; degrees < 90; ++degrees) consider(float(degrees) * kPi / 180.0f);
  const float coarse = best.angle;
  for (int tenth = -10; tenth <= 10; ++tenth) consider(coarse + float(tenth) * kPi / 1800.0f);
  return best;
}

// The median distance (metres) between horizontally adjacent model points around pixel
// (u, v): the render's pixel spacing on the surface there (0 when unknown).
float pixelSpacing(const Image<fusion::Float3>& vertices, int u, int v) {
  constexpr int kWindow = 8;
  std::vector<float> gaps;
  for (int y = std::max(0, v - kWindow); y <= std::min(vertices.height() - 1, v + kWindow); ++y)
    for (int x = std::max(0, u - kWindow); x < std::min(vertices.width() - 1, u + kWindow); ++x)
      if (vertices(x, y).valid() && vertices(x + 1, y).valid()) {
        const float d = (vertices(x + 1, y).toEigen() - vertices(x, y).toEigen()).norm();
        if (d < 0.1f) gaps.push_back(d);  // not across a depth edge
      }
  if (gaps.empty()) return 0.0f;
  std::nth_element(gaps.begin(), gaps.begin() + std::ptrdiff_t(gaps.size() / 2), gaps.end());
  return gaps[gaps.size() / 2];
}

}  // namespace

Eigen::Vector3f defaultBoxSize(int /*classId*/) { return Eigen::Vector3f(0.5f, 0.5f, 0.9f); }

SupportPlane findSupportPlane(std::span<const Eigen::Vector3f> candidates, const Eigen::Vector3f& point,
                              const Eigen::Vector3f& upDirection, const PlacementOptions& options,
                              const std::string& where) {
  // Candidate plane points: every step-th model point, those near the point.
  const float radius2 = options.searchRadius * options.searchRadius;
  const std::int64_t step = std::max<std::int64_t>(1, std::int64_t(candidates.size()) / std::max(1, options.maxPoints));
  std::vector<Eigen::Vector3f> points;
  for (std::size_t i = 0; i < candidates.size(); i += std::size_t(step))
    if ((candidates[i] - point).squaredNorm() <= radius2) points.push_back(candidates[i]);
  if (points.size() < 3) throw Error(where + ": too few model points around the click to find a supporting plane");

  const Eigen::Vector3f up = upDirection.normalized();
  const float minCos = std::cos(options.maxTiltDegrees * kPi / 180.0f);
  SupportPlane best;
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
    // The support is below the point.
    if (normal.dot(point) + offset < -options.inlierDistance) continue;
    std::int64_t inliers = 0;
    for (const auto& p : points) inliers += std::abs(normal.dot(p) + offset) <= options.inlierDistance;
    if (inliers > bestInliers) {
      bestInliers = inliers;
      best.normal = normal;
      best.offset = offset;
    }
  }
  if (bestInliers < 3)
    throw Error(where + ": no supporting plane (floor or table) facing up was found around the click");
  // Refine on the inliers.
  std::vector<Eigen::Vector3f> inlierPoints;
  for (const auto& p : points)
    if (std::abs(best.height(p)) <= options.inlierDistance) inlierPoints.push_back(p);
  SupportPlane plane = fitPlane(inlierPoints);
  if (plane.normal.dot(up) < 0.0f) {
    plane.normal = -plane.normal;
    plane.offset = -plane.offset;
  }
  plane.inliers = int(inlierPoints.size());
  return plane;
}

std::vector<int> largestConnectedSet(std::span<const Eigen::Vector3f> points, float connectDistance) {
  HF_REQUIRE(connectDistance > 0.0f, "box fit: the connection distance must be > 0");
  const PointGrid grid(points, connectDistance);
  std::vector<char> visited(points.size(), 0);
  std::vector<int> best;
  for (int i = 0; i < int(points.size()); ++i)
    if (!visited[std::size_t(i)]) {
      std::vector<int> region = growRegion(grid, points, i, connectDistance, visited);
      if (region.size() > best.size()) best = std::move(region);
    }
  return best;
}

std::vector<Eigen::Vector3f> connectedObjectPoints(std::span<const Eigen::Vector3f> points, const Eigen::Vector3f& seed,
                                                   const SupportPlane& plane, const PlacementOptions& options) {
  HF_REQUIRE(options.connectDistance > 0.0f, "box fit: the connection distance must be > 0");
  const Eigen::Vector3f seedFoot = seed - plane.height(seed) * plane.normal;
  const float radius2 = options.objectRadius * options.objectRadius;
  std::vector<Eigen::Vector3f> above;
  for (const auto& p : points) {
    const float h = plane.height(p);
    if (h <= options.floorMargin) continue;
    const Eigen::Vector3f foot = p - h * plane.normal;
    if ((foot - seedFoot).squaredNorm() <= radius2) above.push_back(p);
  }
  if (above.empty()) return {};
  int start = 0;
  float nearest = std::numeric_limits<float>::max();
  for (int i = 0; i < int(above.size()); ++i) {
    const float d = (above[std::size_t(i)] - seed).squaredNorm();
    if (d < nearest) nearest = d, start = i;
  }
  // A click on the supporting surface itself has no object point next to it.
  if (nearest > 4.0f * options.connectDistance * options.connectDistance) return {};
  const PointGrid grid(above, options.connectDistance);
  std::vector<char> visited(above.size(), 0);
  std::vector<Eigen::Vector3f> region;
  for (int i : growRegion(grid, above, start, options.connectDistance, visited)) region.push_back(above[std::size_t(i)]);
  return region;
}

WorldBox fitBoxOnPlane(std::span<const Eigen::Vector3f> objectPoints, const SupportPlane& plane,
                       const Eigen::Vector3f& front, int id, int classId, const PlacementOptions& options) {
  HF_REQUIRE(objectPoints.size() >= 3, "box fit: fewer than 3 object points");
  const Eigen::Vector3f z = plane.normal.normalized();
  const Eigen::Vector3f e1 = z.unitOrthogonal(), e2 = z.cross(e1);
  std::vector<Eigen::Vector2f> footprint;
  std::vector<float> heights;
  footprint.reserve(objectPoints.size());
  heights.reserve(objectPoints.size());
  for (const auto& p : objectPoints) {
    footprint.emplace_back(e1.dot(p), e2.dot(p));
    heights.push_back(plane.height(p));
  }
  const Rectangle r = minimumAreaRectangle(footprint, options.trimFraction);
  const float top = trimmedRange(heights, options.trimFraction).second;

  // The rectangle's axes in the world, and the four yaws it allows: pick the one whose +x
  // (the front face, BoxesFile.h) points most along `front`.
  const Eigen::Vector3f a = std::cos(r.angle) * e1 + std::sin(r.angle) * e2;
  const Eigen::Vector3f b = z.cross(a);
  const Eigen::Vector2f extent = r.high - r.low;
  const Eigen::Vector3f choices[4] = {a, b, -a, -b};
  int pick = 0;
  for (int i = 1; i < 4; ++i)
    if (choices[i].dot(front) > choices[pick].dot(front)) pick = i;
  const Eigen::Vector3f x = choices[pick];
  const float sx = pick % 2 == 0 ? extent.x() : extent.y();
  const float sy = pick % 2 == 0 ? extent.y() : extent.x();

  const Eigen::Vector2f centre = 0.5f * (r.low + r.high);
  const Eigen::Vector3f inPlane = centre.x() * (std::cos(r.angle) * e1 + std::sin(r.angle) * e2) +
                                  centre.y() * (-std::sin(r.angle) * e1 + std::cos(r.angle) * e2);
  Pose pose = Pose::Identity();
  pose.linear().col(0) = x;
  pose.linear().col(1) = z.cross(x);
  pose.linear().col(2) = z;
  pose.translation() = inPlane - plane.offset * z;  // inPlane is along the plane; lift it onto it
  const float m = options.fitMargin;
  WorldBox box{id, classId, "", pose, Eigen::Vector3f(sx + 2.0f * m, sy + 2.0f * m, std::max(top, 0.0f) + m)};
  validateWorldBox(box, "box fit");
  return box;
}

PlacementResult placeBoxAtClick(const Image<fusion::Float3>& vertices, const Pose& worldFromCamera, int u, int v,
                                int id, int classId, const std::optional<Eigen::Vector3f>& size,
                                const PlacementOptions& options, std::span<const Eigen::Vector3f> moreModelPoints) {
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

  std::vector<Eigen::Vector3f> modelPoints;
  modelPoints.reserve(std::size_t(vertices.pixelCount()) + moreModelPoints.size());
  for (std::int64_t i = 0; i < vertices.pixelCount(); ++i)
    if (vertices.data()[i].valid()) modelPoints.push_back(vertices.data()[i].toEigen());

  // Up in the image: the camera's -y axis in the world.
  const Eigen::Vector3f up = -(worldFromCamera.linear() * Eigen::Vector3f::UnitY());
  const SupportPlane plane = findSupportPlane(modelPoints, point, up, options, where);

  PlacementResult result;
  result.surfacePoint = point;
  result.planeNormal = plane.normal;
  result.planeOffset = plane.offset;
  result.inliers = plane.inliers;
  const Eigen::Vector3f z = plane.normal;
  if (size) {
    Eigen::Vector3f x = worldFromCamera.linear() * Eigen::Vector3f::UnitX();
    x = (x - x.dot(z) * z);
    if (x.norm() < 1e-4f) x = z.unitOrthogonal();
    x.normalize();
    Pose pose = Pose::Identity();
    pose.linear().col(0) = x;
    pose.linear().col(1) = z.cross(x);
    pose.linear().col(2) = z;
    pose.translation() = point - plane.height(point) * z;
    result.box = WorldBox{id, classId, "", pose, *size};
  } else {
    modelPoints.insert(modelPoints.end(), moreModelPoints.begin(), moreModelPoints.end());
    // Neighbouring pixels of a low-resolution or distant render lie further apart than
    // the connection distance: connect at least three pixel spacings.
    PlacementOptions growing = options;
    growing.connectDistance = std::max(options.connectDistance, 3.0f * pixelSpacing(vertices, u, v));
    const std::vector<Eigen::Vector3f> object = connectedObjectPoints(modelPoints, point, plane, growing);
    if (int(object.size()) < std::max(3, options.minObjectPoints))
      throw Error(where + ": no object stands on the supporting plane there (" + std::to_string(object.size()) +
                  " model points above it); click on the object, or give the box's size");
    // The front faces the camera: toward it from the clicked point.
    const Eigen::Vector3f front = worldFromCamera.translation() - point;
    result.box = fitBoxOnPlane(object, plane, front, id, classId, options);
    result.fitted = true;
    result.objectPoints = int(object.size());
  }
  validateWorldBox(result.box, where);
  return result;
}

}  // namespace hf::annotate
