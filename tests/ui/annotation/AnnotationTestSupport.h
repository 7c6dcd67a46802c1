#pragma once
// Shared set-up of the annotation tests: boxes and cameras with known geometry.

#include <Eigen/Geometry>
#include <QtTest>

#include "hf/annotate/BoxesFile.h"
#include "ui/annotation/PinholeCamera.h"

namespace hf::ui::test {

/// A box with its base centre at `origin`, axis-aligned, edges 0.4 x 0.6 x 0.8 m.
inline annotate::WorldBox makeBox(int id = 0, Eigen::Vector3f origin = Eigen::Vector3f::Zero()) {
  annotate::WorldBox box;
  box.id = id;
  box.classId = 2;
  box.model = "chair";
  box.worldFromObject = Pose::Identity();
  box.worldFromObject.translation() = origin;
  box.size = Eigen::Vector3f(0.4f, 0.6f, 0.8f);
  return box;
}

/// A Kinect-like camera at `eye` looking at `target`, image up along `up` (OpenCV frame).
inline PinholeCamera lookAt(const Eigen::Vector3f& eye, const Eigen::Vector3f& target, const Eigen::Vector3f& up) {
  const Eigen::Vector3f z = (target - eye).normalized();
  const Eigen::Vector3f x = z.cross(up).normalized();
  const Eigen::Vector3f y = z.cross(x);
  PinholeCamera camera;
  camera.intrinsics = Intrinsics::kinectV1();
  camera.worldFromCamera.linear().col(0) = x;
  camera.worldFromCamera.linear().col(1) = y;
  camera.worldFromCamera.linear().col(2) = z;
  camera.worldFromCamera.translation() = eye;
  return camera;
}

inline bool sameBox(const annotate::WorldBox& a, const annotate::WorldBox& b) {
  return a.id == b.id && a.classId == b.classId && a.model == b.model && a.size == b.size &&
         a.worldFromObject.matrix() == b.worldFromObject.matrix();
}

}  // namespace hf::ui::test
