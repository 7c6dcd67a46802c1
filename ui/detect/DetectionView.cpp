#include "ui/detect/DetectionView.h"

#include <QPainter>

#include "hf/detect/Overlay.h"
#include "ui/detect/DetectionGeometry.h"
#include "ui/views/ImageConversion.h"

namespace hf::ui {

DetectionView::DetectionView(QWidget* parent) : ImageCanvas(parent) {
  setPlaceholder(tr("no detection running: choose a forest and a source"));
}

void DetectionView::showFrame(const DetectionFramePtr& frame) {
  detections_ = frame->snapshot.found.detections;
  intrinsics_ = frame->snapshot.intrinsics;
  setCamera(PinholeCamera{intrinsics_, Pose::Identity()});
  setImage(toQImage(frame->snapshot.color));
}

void DetectionView::clear() {
  detections_.clear();
  setImage(QImage());
}

void DetectionView::paintOverlay(QPainter& painter) {
  paintDetectionBoxes(painter, detections_, intrinsics_, painter.transform().m11());
}

QColor detectionClassColour(int classId) {
  const Rgb8 c = detect::classColour(classId);
  return QColor(c.r, c.g, c.b);
}

QString detectionLabel(const detect::Detection& detection) {
  return QStringLiteral("class %1 · %2").arg(detection.classId).arg(double(detection.score), 0, 'f', 2);
}

void paintDetectionBoxes(QPainter& painter, const std::vector<detect::Detection>& detections,
                         const Intrinsics& intrinsics, double pixelScale) {
  const double penScale = pixelScale > 0 ? 1.0 / pixelScale : 1.0;  // pens in screen pixels
  painter.setRenderHint(QPainter::Antialiasing, true);
  for (const detect::Detection& detection : detections) {
    const QColor colour = detectionClassColour(detection.classId);
    painter.setPen(QPen(colour, 2.0 * penScale));
    for (const DetectionEdge& edge : projectDetectionBox(detection, intrinsics))
      painter.drawLine(QPointF(edge.a.x(), edge.a.y()), QPointF(edge.b.x(), edge.b.y()));
    const auto anchor = labelAnchor(detection, intrinsics);
    if (!anchor) continue;
    QFont font = painter.font();
    font.setPointSizeF(9.0 * penScale);
    font.setBold(true);
    painter.setFont(font);
    const QString text = detectionLabel(detection);
    const QPointF at(anchor->x(), anchor->y() - 4 * penScale);
    // A dark plate under the text keeps it readable on any background.
    const QRectF plate = QFontMetricsF(font).boundingRect(text).translated(at).adjusted(-2 * penScale, -penScale,
                                                                                         2 * penScale, penScale);
    painter.fillRect(plate, QColor(0, 0, 0, 150));
    painter.drawText(at, text);
  }
}

}  // namespace hf::ui
