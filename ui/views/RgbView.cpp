#include "ui/views/RgbView.h"

#include <QPainter>

#include "ui/views/BoxProjection.h"
#include "ui/views/ImageConversion.h"

namespace hf::ui {

RgbView::RgbView(QWidget* parent) : ImageCanvas(parent) { setPlaceholder(tr("no source open")); }

void RgbView::showSnapshot(const SnapshotPtr& snapshot) {
  boxes_ = snapshot->boxes;
  worldFromCamera_ = snapshot->worldFromCamera;
  intrinsics_ = snapshot->intrinsics;
  setCamera(PinholeCamera{snapshot->intrinsics, snapshot->worldFromCamera});
  setImage(toQImage(snapshot->color));
}

void RgbView::paintOverlay(QPainter& painter) {
  if (tool()) return;  // the annotation tool draws the boxes it edits
  paintBoxWireframes(painter, boxes_, worldFromCamera_, intrinsics_, painter.transform().m11());
}

void paintBoxWireframes(QPainter& painter, const std::vector<annotate::WorldBox>& boxes, const Pose& worldFromCamera,
                        const Intrinsics& intrinsics, double pixelScale) {
  const double penScale = pixelScale > 0 ? 1.0 / pixelScale : 1.0;  // pens in screen pixels
  for (const annotate::WorldBox& box : boxes) {
    const QColor colour = objectColour(box.id);
    const auto edges = projectBoxEdges(box, worldFromCamera, intrinsics);
    for (const ProjectedEdge& edge : edges) {
      const bool top = edge.edge >= 4 && edge.edge < 8;
      painter.setPen(QPen(colour, (top ? 2.5 : 1.5) * penScale));
      painter.drawLine(QPointF(edge.a.x(), edge.a.y()), QPointF(edge.b.x(), edge.b.y()));
    }
    if (!edges.empty()) {
      const ProjectedEdge& first = edges.front();
      painter.setPen(QPen(colour, penScale));
      QFont font = painter.font();
      font.setPointSizeF(9.0 * penScale);
      painter.setFont(font);
      painter.drawText(QPointF(first.a.x(), first.a.y() - 3 * penScale),
                       QStringLiteral("%1 · class %2").arg(box.id).arg(box.classId));
    }
  }
}

}  // namespace hf::ui
