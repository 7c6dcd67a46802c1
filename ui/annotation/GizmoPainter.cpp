#include "ui/annotation/GizmoPainter.h"

#include <QPainterPath>
#include <QPen>

namespace hf::ui {

namespace {
QPointF toPoint(const Eigen::Vector2f& p) { return QPointF(p.x(), p.y()); }

void drawSegment(QPainter& painter, const PinholeCamera& camera, const Eigen::Vector3f& a, const Eigen::Vector3f& b) {
  if (auto segment = camera.projectSegment(a, b)) painter.drawLine(toPoint(segment->first), toPoint(segment->second));
}

QColor axisColour(int axis, bool highlighted) {
  static const QColor normal[3] = {QColor(200, 60, 60), QColor(60, 170, 60), QColor(60, 90, 210)};
  return highlighted ? QColor(255, 220, 40) : normal[axis];
}
}  // namespace

QColor classColour(int classId) {
  // Golden-angle hues: neighbouring classes get clearly different colours.
  const int hue = int(std::lround(double(classId) * 137.508)) % 360;
  return QColor::fromHsv(hue, 200, 235);
}

void paintBox(QPainter& painter, const PinholeCamera& camera, const DocumentBox& box, bool selected) {
  const BoxShape shape = BoxShape::of(box.box);
  QPen pen(classColour(box.box.classId), selected ? 2.5 : 1.5);
  if (!box.ready) pen.setStyle(Qt::DashLine);
  painter.setPen(pen);
  for (const auto& [a, b] : boxEdges(shape)) drawSegment(painter, camera, a, b);
  // Front-face marker: the +x face's diagonals.
  const auto front = frontFaceCorners(shape);
  pen.setStyle(Qt::SolidLine);
  pen.setWidthF(selected ? 2.0 : 1.0);
  painter.setPen(pen);
  drawSegment(painter, camera, front[0], front[2]);
  drawSegment(painter, camera, front[1], front[3]);
}

void paintBoxes(QPainter& painter, const PinholeCamera& camera, const BoxDocument& document) {
  for (const DocumentBox& box : document.boxes())
    if (box.box.id != document.selectedId()) paintBox(painter, camera, box, false);
  if (const DocumentBox* selected = document.selected()) paintBox(painter, camera, *selected, true);
}

void paintGizmo(QPainter& painter, const PinholeCamera& camera, const BoxGizmo& gizmo) {
  const GizmoHandle active = gizmo.dragging() ? gizmo.dragHandle() : gizmo.hover();
  for (const ProjectedHandle& projected : gizmo.project(camera)) {
    const bool lit = projected.handle == active;
    const QColor colour = axisColour(projected.handle.axis, lit);
    const auto& p = projected.points;
    painter.setPen(QPen(colour, lit ? 3.0 : 2.0));
    if (projected.handle.kind == HandleKind::Resize) {
      painter.setBrush(colour);
      painter.drawRect(QRectF(toPoint(p[0]) - QPointF(4, 4), QSizeF(8, 8)));
      painter.setBrush(Qt::NoBrush);
    } else if (projected.handle.kind == HandleKind::Translate) {
      painter.drawLine(toPoint(p[0]), toPoint(p[1]));
      // Arrow head: two short strokes back from the tip.
      const Eigen::Vector2f along = (p[1] - p[0]).normalized(), across(-along.y(), along.x());
      painter.drawLine(toPoint(p[1]), toPoint(p[1] - 10 * along + 5 * across));
      painter.drawLine(toPoint(p[1]), toPoint(p[1] - 10 * along - 5 * across));
    } else {
      QPainterPath path(toPoint(p[0]));
      for (std::size_t i = 1; i < p.size(); ++i) path.lineTo(toPoint(p[i]));
      path.closeSubpath();
      painter.drawPath(path);
    }
  }
}

}  // namespace hf::ui
