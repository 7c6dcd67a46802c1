#include "hf/annotate/ObjectPose.h"

namespace hf::annotate {

Pose cameraFromObject(const Pose& worldFromCamera, const Pose& worldFromObject) {
  return worldFromCamera.inverse(Eigen::Isometry) * worldFromObject;
}

io::ObjectAnnotation annotateObject(const WorldBox& box, const Pose& worldFromCamera) {
  io::ObjectAnnotation object;
  object.id = box.id;
  object.classId = box.classId;
  object.cameraFromObject = cameraFromObject(worldFromCamera, box.worldFromObject);
  object.size = box.size;
  return object;
}

std::vector<Eigen::Vector3f> boxCornersWorld(const WorldBox& box) {
  std::vector<Eigen::Vector3f> corners;
  corners.reserve(8);
  for (int i = 0; i < 8; ++i) {
    const Eigen::Vector3f local((i & 1 ? 0.5f : -0.5f) * box.size.x(), (i & 2 ? 0.5f : -0.5f) * box.size.y(),
                                i & 4 ? box.size.z() : 0.0f);
    corners.push_back(box.worldFromObject * local);
  }
  return corners;
}

}  // namespace hf::annotate
