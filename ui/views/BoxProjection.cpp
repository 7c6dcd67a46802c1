#include "ui/views/BoxProjection.h"

namespace hf::ui {

std::array<Eigen::Vector3f, 8> boxCorners(const annotate::WorldBox& box) {
  std::array<Eigen::Vector3f, 8> corners;
  for (int i = 0; i < 8; ++i) {
    const Eigen::Vector3f local((i & 1 ? 0.5f : -0.5f) * box.size.x(), (i & 2 ? 0.5f : -0.5f) * box.size.y(),
                                i & 4 ? box.size.z() : 0.0f);
    corners[i] = box.worldFromObject * local;
  }
  return corners;
}

const std::array<std::array<int, 2>, 12>& boxEdges() {
  static const std::array<std::array<int, 2>, 12> edges{
      {{0, 1}, {1, 3}, {3, 2}, {2, 0}, {4, 5}, {5, 7}, {7, 6}, {6, 4}, {0, 4}, {1, 5}, {2, 6}, {3, 7}}};
  return edges;
}

std::vector<ProjectedEdge> projectBoxEdges(const annotate::WorldBox& box, const Pose& worldFromCamera,
                                           const Intrinsics& intrinsics, float near) {
  const Pose cameraFromWorld = worldFromCamera.inverse();
  const std::array<Eigen::Vector3f, 8> corners = boxCorners(box);
  std::array<Eigen::Vector3f, 8> inCamera;
  for (int i = 0; i < 8; ++i) inCamera[i] = cameraFromWorld * corners[i];
  std::vector<ProjectedEdge> result;
  const auto& edges = boxEdges();
  for (int e = 0; e < 12; ++e) {
    Eigen::Vector3f p = inCamera[edges[e][0]], q = inCamera[edges[e][1]];
    if (p.z() < near && q.z() < near) continue;
    // Cut the part behind the near plane, where the pinhole projection flips.
    if (p.z() < near) p = q + (p - q) * ((q.z() - near) / (q.z() - p.z()));
    if (q.z() < near) q = p + (q - p) * ((p.z() - near) / (p.z() - q.z()));
    ProjectedEdge edge;
    edge.edge = e;
    intrinsics.project(p.x(), p.y(), p.z(), edge.a.x(), edge.a.y());
    intrinsics.project(q.x(), q.y(), q.z(), edge.b.x(), edge.b.y());
    result.push_back(edge);
  }
  return result;
}

}  // namespace hf::ui
