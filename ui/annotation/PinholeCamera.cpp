#include "ui/annotation/PinholeCamera.h"

#include <algorithm>
#include <cmath>

namespace hf::ui {

Eigen::Vector3f PinholeCamera::toCamera(const Eigen::Vector3f& world) const { return worldFromCamera.inverse() * world; }

std::optional<Eigen::Vector2f> PinholeCamera::project(const Eigen::Vector3f& world) const {
  const Eigen::Vector3f c = toCamera(world);
  if (!(c.z() >= nearPlane)) return std::nullopt;
  Eigen::Vector2f pixel;
  intrinsics.project(c.x(), c.y(), c.z(), pixel.x(), pixel.y());
  return pixel;
}

Ray PinholeCamera::ray(const Eigen::Vector2f& pixel) const {
  Eigen::Vector3f direction;
  intrinsics.backProject(pixel.x(), pixel.y(), 1.0f, direction.x(), direction.y());
  direction.z() = 1.0f;
  return Ray{worldFromCamera.translation(), (worldFromCamera.linear() * direction).normalized()};
}

Eigen::Vector3f PinholeCamera::centre() const { return worldFromCamera.translation(); }

float PinholeCamera::metresPerPixelAt(float z) const { return z / intrinsics.fx; }

std::optional<std::pair<Eigen::Vector2f, Eigen::Vector2f>> PinholeCamera::projectSegment(
    const Eigen::Vector3f& a, const Eigen::Vector3f& b) const {
  Eigen::Vector3f ca = toCamera(a), cb = toCamera(b);
  if (ca.z() < nearPlane && cb.z() < nearPlane) return std::nullopt;
  // Cut the part behind the near plane off, so nothing behind the camera is drawn
  // mirrored in front of it.
  if (ca.z() < nearPlane) ca += (cb - ca) * ((nearPlane - ca.z()) / (cb.z() - ca.z()));
  if (cb.z() < nearPlane) cb += (ca - cb) * ((nearPlane - cb.z()) / (ca.z() - cb.z()));
  std::pair<Eigen::Vector2f, Eigen::Vector2f> pixels;
  intrinsics.project(ca.x(), ca.y(), ca.z(), pixels.first.x(), pixels.first.y());
  intrinsics.project(cb.x(), cb.y(), cb.z(), pixels.second.x(), pixels.second.y());
  return pixels;
}

std::optional<float> closestOnLineToRay(const Eigen::Vector3f& p, const Eigen::Vector3f& d, const Ray& ray) {
  // Minimise |p + t d - (o + s r)| over t, s (d and r unit).
  const Eigen::Vector3f w = p - ray.origin;
  const float b = d.dot(ray.direction);
  const float denominator = 1.0f - b * b;
  if (denominator < 1e-6f) return std::nullopt;
  return (b * w.dot(ray.direction) - w.dot(d)) / denominator;
}

float distanceToSegment(const Eigen::Vector2f& q, const Eigen::Vector2f& a, const Eigen::Vector2f& b) {
  const Eigen::Vector2f ab = b - a;
  const float length2 = ab.squaredNorm();
  const float t = length2 > 0.0f ? std::clamp((q - a).dot(ab) / length2, 0.0f, 1.0f) : 0.0f;
  return (a + t * ab - q).norm();
}

}  // namespace hf::ui
