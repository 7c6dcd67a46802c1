#include "ui/detect/HoughProjectionView.h"

#include <QPainter>

#include "hf/detect/HoughGeometry.h"
#include "hf/detect/Overlay.h"
#include "ui/detect/DetectionView.h"
#include "ui/views/ImageConversion.h"

namespace hf::ui {

namespace {
constexpr int kTitleHeight = 18;  // pixels above each panel for its title
constexpr int kGap = 8;
}  // namespace

std::optional<QPointF> houghCellOf(const detect::HoughProjection& projection, const Eigen::Vector3f& point) {
  const detect::CellMap map = detect::cellMapOf(projection.geometry);
  float cx = 0, cy = 0, cz = 0;
  if (!detect::cellCoordinates(map, point.x(), point.y(), point.z(), cx, cy, cz)) return std::nullopt;
  const float second = projection.view == detect::HoughView::AlongZ ? cy : cz;
  if (cx < 0 || second < 0 || cx >= float(projection.width) || second >= float(projection.height)) return std::nullopt;
  return QPointF(cx, second);
}

HoughProjectionView::HoughProjectionView(QWidget* parent) : QWidget(parent) {
  setMinimumSize(200, 120);
  setAutoFillBackground(false);
}

const QImage& HoughProjectionView::projectionImage(detect::HoughView view) const {
  return view == detect::HoughView::AlongZ ? alongZ_ : alongY_;
}

void HoughProjectionView::showFrame(const DetectionFramePtr& frame) {
  const session::DetectionSnapshot& s = frame->snapshot;
  detections_ = s.found.detections;
  totalVotes_ = s.found.totalVotes;
  projectionZ_ = s.houghAlongZ;
  projectionY_ = s.houghAlongY;
  alongZ_ = projectionZ_ ? toQImage(detect::renderHoughProjection(*projectionZ_, 1)) : QImage();
  alongY_ = projectionY_ ? toQImage(detect::renderHoughProjection(*projectionY_, 1)) : QImage();
  update();
}

void HoughProjectionView::clear() {
  alongZ_ = alongY_ = QImage();
  projectionZ_.reset();
  projectionY_.reset();
  detections_.clear();
  update();
}

std::optional<QPointF> HoughProjectionView::markerAt(std::size_t index, detect::HoughView view) const {
  const auto& projection = view == detect::HoughView::AlongZ ? projectionZ_ : projectionY_;
  if (!projection || index >= detections_.size()) return std::nullopt;
  return houghCellOf(*projection, detections_[index].centre);
}

QRectF HoughProjectionView::panelRect(detect::HoughView view) const {
  // Two panels side by side in a wide widget, one above the other in a tall one, each
  // fitted (aspect kept) into its half with its title above it.
  const QImage& image = projectionImage(view);
  const bool stacked = height() > width();
  const bool first = view == detect::HoughView::AlongZ;
  QRectF slot;
  if (stacked) {
    const double half = (height() - kGap) / 2.0;
    slot = QRectF(0.0, (first ? 0.0 : half + kGap) + kTitleHeight, width(), half - kTitleHeight);
  } else {
    const double half = (width() - kGap) / 2.0;
    slot = QRectF(first ? 0.0 : half + kGap, kTitleHeight, half, height() - kTitleHeight);
  }
  if (image.isNull()) return slot;
  const double scale = std::min(slot.width() / image.width(), slot.height() / image.height());
  const QSizeF size(image.width() * scale, image.height() * scale);
  return QRectF(QPointF(slot.center().x() - size.width() / 2, slot.top()), size);
}

void HoughProjectionView::paintEvent(QPaintEvent*) {
  QPainter painter(this);
  painter.fillRect(rect(), QColor(24, 24, 28));
  if (alongZ_.isNull() && alongY_.isNull()) {
    painter.setPen(palette().color(QPalette::Mid));
    painter.drawText(rect(), Qt::AlignCenter,
                     tr("no Hough space yet: detection shows its votes here from the next frame on"));
    return;
  }
  paintPanel(painter, detect::HoughView::AlongZ);
  paintPanel(painter, detect::HoughView::AlongY);
}

void HoughProjectionView::paintPanel(QPainter& painter, detect::HoughView view) const {
  const QImage& image = projectionImage(view);
  const QRectF target = panelRect(view);
  painter.setPen(QColor(220, 220, 220));
  const QString title = view == detect::HoughView::AlongZ ? tr("votes along z (as the image)")
                                                          : tr("votes along y (from above, near at top)");
  painter.drawText(QRectF(target.left(), target.top() - kTitleHeight, target.width(), kTitleHeight), Qt::AlignCenter,
                   title);
  if (image.isNull()) return;
  painter.save();
  // Cells stay cells: nearest-neighbour scaling, no smoothing between them.
  painter.setRenderHint(QPainter::SmoothPixmapTransform, false);
  painter.drawImage(target, image);
  painter.setPen(QPen(QColor(90, 90, 100), 1));
  painter.drawRect(target);
  const double scale = target.width() / image.width();
  painter.setRenderHint(QPainter::Antialiasing, true);
  for (std::size_t i = 0; i < detections_.size(); ++i) {
    const auto cell = markerAt(i, view);
    if (!cell) continue;
    const QPointF at = target.topLeft() + *cell * scale;
    const QColor colour = detectionClassColour(detections_[i].classId);
    painter.setPen(QPen(colour, 2));
    painter.setBrush(Qt::NoBrush);
    painter.drawEllipse(at, 7, 7);
    painter.drawLine(at - QPointF(10, 0), at - QPointF(4, 0));
    painter.drawLine(at + QPointF(4, 0), at + QPointF(10, 0));
    painter.drawText(at + QPointF(9, -9), detectionLabel(detections_[i]));
  }
  painter.restore();
}

}  // namespace hf::ui
