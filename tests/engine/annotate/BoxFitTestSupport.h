#pragma once
// Helpers for the box-fit tests (Placement, Refine): model points of the tiny scene seen
// from several sides, the pixel of a box's object nearest its centre, and yaw/size
// comparisons modulo a box's symmetry.

#include <cmath>
#include <vector>

#include "AnnotateTestScene.h"
#include "hf/annotate/BoxesFile.h"

namespace hf::annotate::test {

/// World points of the scene's exact surface seen from azimuths a0, a0 + step, ...
inline std::vector<Eigen::Vector3f> scenePoints(const TinyScene& scene, float firstAzimuth, int views, float step) {
  std::vector<Eigen::Vector3f> points;
  for (int i = 0; i < views; ++i) {
    const Pose pose = TinyScene::viewFrom(firstAzimuth + float(i) * step);
    const auto vertices = backProjectToWorld(scene.render(pose).depth, scene.camera(), pose);
    for (std::int64_t p = 0; p < vertices.pixelCount(); ++p)
      if (vertices.data()[p].valid()) points.push_back(vertices.data()[p].toEigen());
  }
  return points;
}

/// The pixel of object `id` in `instanceId` nearest the projection of the box's centre.
inline Eigen::Vector2i pixelOnObject(const Image<std::uint16_t>& instanceId, const WorldBox& box, const Pose& pose,
                                     const Intrinsics& k) {
  const Eigen::Vector3f c = pose.inverse() * boxCentreWorld(box);
  float cu = 0, cv = 0;
  k.project(c.x(), c.y(), c.z(), cu, cv);
  Eigen::Vector2i best(-1, -1);
  float nearest = 1e30f;
  for (int v = 0; v < instanceId.height(); ++v)
    for (int u = 0; u < instanceId.width(); ++u)
      if (instanceId(u, v) == box.id) {
        const float d = (float(u) - cu) * (float(u) - cu) + (float(v) - cv) * (float(v) - cv);
        if (d < nearest) nearest = d, best = Eigen::Vector2i(u, v);
      }
  return best;
}

/// Yaw (degrees) of a box's x axis about world z.
inline float yawDegrees(const WorldBox& box) {
  const Eigen::Vector3f x = box.worldFromObject.linear().col(0);
  return std::atan2(x.y(), x.x()) * 180.0f / 3.14159265f;
}

/// The smallest yaw difference (degrees) between two boxes modulo `symmetry` degrees.
inline float yawDifference(const WorldBox& a, const WorldBox& b, float symmetry) {
  const float d = std::fmod(std::abs(yawDegrees(a) - yawDegrees(b)), symmetry);
  return std::min(d, symmetry - d);
}

/// The yaw period of the same solid box: a quarter turn with x and y sizes swapped is the
/// same box (only which face is called the front differs, and a fit picks the front by
/// the camera).
inline constexpr float kBoxYawSymmetry = 90.0f;

}  // namespace hf::annotate::test
