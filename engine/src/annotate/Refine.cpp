#include "hf/annotate/Refine.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "hf/core/Error.h"

namespace hf::annotate {
namespace {

// The box frame's point for a world point (the box spans [-sx/2, sx/2] x [-sy/2, sy/2] x [0, sz]).
Eigen::Vector3f inBox(const WorldBox& box, const Eigen::Vector3f& p) { return box.worldFromObject.inverse() * p; }

// The model points in `box` grown by the crop, above the plane's floor margin.
std::vector<Eigen::Vector3f> crop(std::span<const Eigen::Vector3f> points, const WorldBox& box,
                                  const SupportPlane& plane, const RefineOptions& options) {
  const Eigen::Vector3f margin =
      (0.5f * options.cropGrowth * box.size).cwiseMax(Eigen::Vector3f::Constant(options.minCropMargin));
  const Eigen::Vector3f half = 0.5f * box.size + margin;
  const Pose objectFromWorld = box.worldFromObject.inverse();
  std::vector<Eigen::Vector3f> inside;
  for (const auto& p : points) {
    const Eigen::Vector3f q = objectFromWorld * p;
    if (std::abs(q.x()) > half.x() || std::abs(q.y()) > half.y() || q.z() > box.size.z() + margin.z()) continue;
    if (plane.height(p) <= options.fit.floorMargin) continue;
    inside.push_back(p);
  }
  return inside;
}

float angleBetween(const Pose& a, const Pose& b) {
  const Eigen::AngleAxisf d(a.linear().transpose() * b.linear());
  return std::abs(d.angle()) * 180.0f / 3.14159265f;
}

}  // namespace

float distanceToBoxSurface(const WorldBox& box, const Eigen::Vector3f& point) {
  const Eigen::Vector3f q = inBox(box, point) - Eigen::Vector3f(0.0f, 0.0f, 0.5f * box.size.z());
  const Eigen::Vector3f half = 0.5f * box.size;
  const Eigen::Vector3f outside = (q.cwiseAbs() - half).cwiseMax(0.0f);
  if (outside.squaredNorm() > 0.0f) return outside.norm();
  return (half - q.cwiseAbs()).minCoeff();
}

RefineResult refineBox(std::span<const Eigen::Vector3f> modelPoints, const WorldBox& rough,
                       const RefineOptions& options) {
  const std::string where = "refining box " + std::to_string(rough.id);
  validateWorldBox(rough, where);
  HF_REQUIRE(options.cropGrowth >= 0.0f && options.minCropMargin >= 0.0f && options.maxIterations >= 1,
             where + ": the crop growth and margin must be >= 0 and the iterations >= 1");
  const Eigen::Vector3f up = rough.worldFromObject.linear().col(2);
  RefineResult result;
  // The plane under the box: searched from the box's centre, so that a box placed a little
  // above or below its support still finds it.
  result.plane = findSupportPlane(modelPoints, boxCentreWorld(rough), up, options.fit, where);

  WorldBox box = rough;
  // Each fit stands on the plane and keeps the previous box's front (+x) side.
  for (result.iterations = 1; result.iterations <= options.maxIterations; ++result.iterations) {
    const std::vector<Eigen::Vector3f> cropped = crop(modelPoints, box, result.plane, options);
    if (cropped.size() < 3)
      throw Error(where + ": no model points above the supporting plane in or around the box (" +
                  std::to_string(cropped.size()) + "); move the box onto its object first");
    // The largest connected part: bits of neighbours reaching into the crop are left out.
    std::vector<Eigen::Vector3f> object;
    for (int i : largestConnectedSet(cropped, options.fit.connectDistance)) object.push_back(cropped[std::size_t(i)]);
    if (object.size() < 3) object = cropped;
    WorldBox next = fitBoxOnPlane(object, result.plane, box.worldFromObject.linear().col(0), rough.id, rough.classId,
                                  options.fit);
    next.model = rough.model;
    result.objectPoints = int(object.size());
    const float moved = std::max((next.worldFromObject.translation() - box.worldFromObject.translation()).norm(),
                                 (next.size - box.size).cwiseAbs().maxCoeff());
    const float turned = angleBetween(next.worldFromObject, box.worldFromObject);
    box = next;
    if (moved < options.convergedDistance && turned < options.convergedDegrees) {
      result.converged = true;
      break;
    }
  }
  result.iterations = std::min(result.iterations, options.maxIterations);
  result.box = box;

  // Fitness and RMSE over the points cropped around the refined box.
  const std::vector<Eigen::Vector3f> around = crop(modelPoints, box, result.plane, options);
  std::int64_t inside = 0, near = 0;
  double squared = 0.0;
  for (const auto& p : around) {
    const Eigen::Vector3f q = inBox(box, p);
    const bool in = std::abs(q.x()) <= 0.5f * box.size.x() && std::abs(q.y()) <= 0.5f * box.size.y() &&
                    q.z() >= 0.0f && q.z() <= box.size.z();
    inside += in;
    const float d = distanceToBoxSurface(box, p);
    if (d <= options.nearSurface) {
      ++near;
      squared += double(d) * double(d);
    }
  }
  result.fitness = around.empty() ? 0.0f : float(double(inside) / double(around.size()));
  result.rmse = near == 0 ? 0.0f : float(std::sqrt(squared / double(near)));
  return result;
}

}  // namespace hf::annotate
