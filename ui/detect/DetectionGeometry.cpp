#include "ui/detect/DetectionGeometry.h"

#include <Eigen/Geometry>

#include "hf/detect/Overlay.h"

namespace hf::ui {

const std::array<std::array<int, 2>, 12>& detectionBoxEdges() {
  static const std::array<std::array<int, 2>, 12> edges = {{
      {0, 1}, {2, 3}, {4, 5}, {6, 7},  // along x
      {0, 2}, {1, 3}, {4, 6}, {5, 7},  // along y
      {0, 4}, {1, 5}, {2, 6}, {3, 7},  // along z
  }};
  return edges;
}

std::optional<Eigen::Vector2f> projectPoint(const Eigen::Vector3f& point, const Intrinsics& intrinsics, float near) {
  if (!(point.z() > near)) return std::nullopt;
  float u = 0.0f, v = 0.0f;
  intrinsics.project(point.x(), point.y(), point.z(), u, v);
  return Eigen::Vector2f(u, v);
}

std::vector<DetectionEdge> projectDetectionBox(const detect::Detection& detection, const Intrinsics& intrinsics,
                                               float near) {
  const std::vector<Eigen::Vector3f> corners = detect::boxCorners(detection);
  std::vector<DetectionEdge> out;
  const auto& edges = detectionBoxEdges();
  for (int e = 0; e < int(edges.size()); ++e) {
    Eigen::Vector3f a = corners[std::size_t(edges[std::size_t(e)][0])];
    Eigen::Vector3f b = corners[std::size_t(edges[std::size_t(e)][1])];
    if (a.z() <= near && b.z() <= near) continue;
    // Clip the end behind the near plane to where the edge crosses it.
    if (a.z() <= near) a = a + (b - a) * ((near - a.z()) / (b.z() - a.z()));
    if (b.z() <= near) b = b + (a - b) * ((near - b.z()) / (a.z() - b.z()));
    float ua, va, ub, vb;
    intrinsics.project(a.x(), a.y(), std::max(a.z(), near), ua, va);
    intrinsics.project(b.x(), b.y(), std::max(b.z(), near), ub, vb);
    out.push_back({Eigen::Vector2f(ua, va), Eigen::Vector2f(ub, vb), e});
  }
  return out;
}

std::optional<Eigen::Vector2f> labelAnchor(const detect::Detection& detection, const Intrinsics& intrinsics) {
  std::optional<Eigen::Vector2f> best;
  for (const Eigen::Vector3f& corner : detect::boxCorners(detection))
    if (const auto pixel = projectPoint(corner, intrinsics))
      if (!best || pixel->y() < best->y()) best = pixel;
  return best ? best : projectPoint(detection.centre, intrinsics);
}

bool insideBox(const detect::Detection& detection, const Eigen::Vector3f& point) {
  const Eigen::Vector3f local = detection.orientation.conjugate() * (point - detection.centre);
  const Eigen::Vector3f half = 0.5f * detection.size;
  return std::abs(local.x()) <= half.x() && std::abs(local.y()) <= half.y() && std::abs(local.z()) <= half.z();
}

Image<std::uint16_t> detectionMask(const std::vector<detect::Detection>& detections, const Image<float>& depth,
                                   const Intrinsics& intrinsics) {
  Image<std::uint16_t> mask(depth.width(), depth.height(), 0);
  if (detections.empty()) return mask;
  for (int y = 0; y < depth.height(); ++y)
    for (int x = 0; x < depth.width(); ++x) {
      const float z = depth(x, y);
      if (!(z > 0.0f)) continue;
      float px = 0.0f, py = 0.0f;
      intrinsics.backProject(float(x), float(y), z, px, py);
      const Eigen::Vector3f point(px, py, z);
      for (std::size_t i = 0; i < detections.size(); ++i)
        if (insideBox(detections[i], point)) {
          mask(x, y) = std::uint16_t(i + 1);
          break;
        }
    }
  return mask;
}

}  // namespace hf::ui
