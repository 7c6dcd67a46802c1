#include "ui/annotation/BoxGizmo.h"

#include <cmath>
#include <limits>

namespace hf::ui {

namespace {
constexpr float kPi = 3.14159265358979f;
// An axis whose arrow is shorter than this on screen points (nearly) at the camera: a
// drag along it would jump.
constexpr float kMinProjectedAxisPixels = 6.0f;

Eigen::Vector3f ringPoint(const BoxShape& shape, int axis, float radius, float angle) {
  const Eigen::Vector3f u = shapeAxis(shape, (axis + 1) % 3), v = shapeAxis(shape, (axis + 2) % 3);
  return shapeCentre(shape) + radius * (std::cos(angle) * u + std::sin(angle) * v);
}

float wrapAngle(float a) {
  while (a > kPi) a -= 2 * kPi;
  while (a <= -kPi) a += 2 * kPi;
  return a;
}
}  // namespace

std::vector<GizmoHandle> allGizmoHandles() {
  std::vector<GizmoHandle> handles;
  for (int axis = 0; axis < 3; ++axis) handles.push_back({HandleKind::Translate, axis, +1});
  for (int axis = 0; axis < 3; ++axis) handles.push_back({HandleKind::Rotate, axis, +1});
  for (int axis = 0; axis < 3; ++axis)
    for (int side : {+1, -1}) handles.push_back({HandleKind::Resize, axis, side});
  return handles;
}

float BoxGizmo::worldLength(const PinholeCamera& camera, float pixels) const {
  if (!shape_) return 0.0f;
  const float z = std::max(camera.toCamera(shapeCentre(*shape_)).z(), camera.nearPlane);
  return pixels * camera.metresPerPixelAt(z);
}

std::vector<Eigen::Vector3f> BoxGizmo::handlePolyline(const PinholeCamera& camera, const GizmoHandle& handle) const {
  if (!shape_ || !handle.valid()) return {};
  const BoxShape& shape = *shape_;
  switch (handle.kind) {
    case HandleKind::Translate: {
      const Eigen::Vector3f base = faceCentre(shape, handle.axis, +1);
      return {base, base + shapeAxis(shape, handle.axis) * worldLength(camera, style_.arrowPixels)};
    }
    case HandleKind::Rotate: {
      const float radius = worldLength(camera, style_.ringPixels);
      std::vector<Eigen::Vector3f> loop;
      for (int i = 0; i < style_.ringSegments; ++i)
        loop.push_back(ringPoint(shape, handle.axis, radius, 2 * kPi * float(i) / float(style_.ringSegments)));
      return loop;
    }
    case HandleKind::Resize: return {faceCentre(shape, handle.axis, handle.side)};
    case HandleKind::None: break;
  }
  return {};
}

std::vector<ProjectedHandle> BoxGizmo::project(const PinholeCamera& camera) const {
  std::vector<ProjectedHandle> result;
  for (const GizmoHandle& handle : allGizmoHandles()) {
    const std::vector<Eigen::Vector3f> world = handlePolyline(camera, handle);
    ProjectedHandle projected{handle, {}, handle.kind == HandleKind::Rotate};
    if (world.size() == 1) {
      if (auto pixel = camera.project(world[0])) projected.points.push_back(*pixel);
    } else if (world.size() == 2) {
      if (auto segment = camera.projectSegment(world[0], world[1]))
        projected.points = {segment->first, segment->second};
    } else {
      // A ring is drawn only when all of it is in front of the camera.
      for (const Eigen::Vector3f& point : world)
        if (auto pixel = camera.project(point)) projected.points.push_back(*pixel);
      if (projected.points.size() != world.size()) projected.points.clear();
    }
    if (!projected.points.empty()) result.push_back(std::move(projected));
  }
  return result;
}

std::optional<Eigen::Vector2f> BoxGizmo::anchorPixel(const PinholeCamera& camera, const GizmoHandle& handle) const {
  if (!shape_ || !handle.valid()) return std::nullopt;
  switch (handle.kind) {
    case HandleKind::Translate: {
      const std::vector<Eigen::Vector3f> arrow = handlePolyline(camera, handle);
      return camera.project(arrow[0] + 0.75f * (arrow[1] - arrow[0]));
    }
    case HandleKind::Rotate:
      return camera.project(ringPoint(*shape_, handle.axis, worldLength(camera, style_.ringPixels), kPi / 4));
    case HandleKind::Resize: return camera.project(faceCentre(*shape_, handle.axis, handle.side));
    case HandleKind::None: break;
  }
  return std::nullopt;
}

GizmoHandle BoxGizmo::hitTest(const PinholeCamera& camera, const Eigen::Vector2f& pixel) const {
  GizmoHandle best;
  float bestScore = std::numeric_limits<float>::max();
  for (const ProjectedHandle& projected : project(camera)) {
    float distance = std::numeric_limits<float>::max();
    const auto& p = projected.points;
    if (p.size() == 1) distance = (p[0] - pixel).norm();
    for (std::size_t i = 0; i + 1 < p.size(); ++i) distance = std::min(distance, distanceToSegment(pixel, p[i], p[i + 1]));
    if (projected.closed && p.size() > 2) distance = std::min(distance, distanceToSegment(pixel, p.back(), p.front()));
    const bool face = projected.handle.kind == HandleKind::Resize;
    if (distance > (face ? style_.facePickPixels : style_.pickPixels)) continue;
    // Face handles are small targets over the arrows' bases: they win a tie.
    const float score = face ? distance - 0.5f : distance;
    if (score < bestScore) {
      bestScore = score;
      best = projected.handle;
    }
  }
  return best;
}

bool BoxGizmo::beginDrag(const PinholeCamera& camera, const GizmoHandle& handle, const Eigen::Vector2f& pixel) {
  drag_.reset();
  if (!shape_ || !handle.valid()) return false;
  Drag drag;
  drag.camera = camera;
  drag.handle = handle;
  drag.start = *shape_;
  const Eigen::Vector3f centre = shapeCentre(*shape_);
  const Eigen::Vector3f axis = shapeAxis(*shape_, handle.axis);
  if (handle.kind == HandleKind::Rotate) {
    const auto pivot = camera.project(centre);
    if (!pivot) return false;
    drag.pivot = *pivot;
    const Eigen::Vector2f offset = pixel - drag.pivot;
    drag.lastAngle = std::atan2(offset.y(), offset.x());
    // A turn that is positive about an axis facing the viewer runs counterclockwise on
    // the screen, which is a decreasing angle in image coordinates (v points down).
    drag.rotationSign = axis.dot(camera.centre() - centre) > 0.0f ? -1.0f : 1.0f;
  } else {
    const Eigen::Vector3f origin = handle.kind == HandleKind::Translate ? centre : faceCentre(*shape_, handle.axis, handle.side);
    const auto a = camera.project(origin), b = camera.project(origin + axis * worldLength(camera, style_.arrowPixels));
    if (!a || !b || (*b - *a).norm() < kMinProjectedAxisPixels) return false;
    const auto t = closestOnLineToRay(origin, axis, camera.ray(pixel));
    if (!t) return false;
    drag.startParameter = *t;
  }
  drag_ = drag;
  return true;
}

const GizmoHandle& BoxGizmo::dragHandle() const {
  static const GizmoHandle none;
  return drag_ ? drag_->handle : none;
}

std::optional<BoxShape> BoxGizmo::dragTo(const Eigen::Vector2f& pixel) {
  if (!drag_) return std::nullopt;
  Drag& drag = *drag_;
  const BoxShape& start = drag.start;
  const int axis = drag.handle.axis;
  const Eigen::Vector3f direction = shapeAxis(start, axis);
  switch (drag.handle.kind) {
    case HandleKind::Translate: {
      const auto t = closestOnLineToRay(shapeCentre(start), direction, drag.camera.ray(pixel));
      if (!t) return std::nullopt;
      BoxShape moved = start;
      moved.worldFromObject.translation() += direction * (*t - drag.startParameter);
      return moved;
    }
    case HandleKind::Resize: {
      const Eigen::Vector3f face = faceCentre(start, axis, drag.handle.side);
      const auto t = closestOnLineToRay(face, direction, drag.camera.ray(pixel));
      if (!t) return std::nullopt;
      // t runs along +axis; the face's outward normal is side * axis.
      const float outward = float(drag.handle.side) * (*t - drag.startParameter);
      return resizedKeepingFace(start, axis, drag.handle.side, start.size(axis) + outward);
    }
    case HandleKind::Rotate: {
      const Eigen::Vector2f offset = pixel - drag.pivot;
      const float angle = std::atan2(offset.y(), offset.x());
      drag.swept += wrapAngle(angle - drag.lastAngle);
      drag.lastAngle = angle;
      return rotatedAboutCentre(start, axis, drag.rotationSign * drag.swept);
    }
    case HandleKind::None: break;
  }
  return std::nullopt;
}

}  // namespace hf::ui
