#include "ui/views/ImageCanvas.h"

#include <QContextMenuEvent>
#include <QMouseEvent>
#include <QPainter>
#include <algorithm>

#include "ui/views/CanvasTool.h"

namespace hf::ui {

ImageCanvas::ImageCanvas(QWidget* parent) : QWidget(parent), placeholder_(tr("no frame")) {
  setMouseTracking(true);
  setMinimumSize(80, 60);
  setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Expanding);
}

void ImageCanvas::setImage(const QImage& image) {
  image_ = image;
  update();
}

void ImageCanvas::setTool(CanvasTool* tool) {
  tool_ = tool;
  toolDragging_ = false;
  update();
}

void ImageCanvas::setPlaceholder(const QString& text) {
  placeholder_ = text;
  update();
}

QTransform ImageCanvas::imageToWidget() const {
  if (image_.isNull()) return {};
  const double scale = std::min(double(width()) / image_.width(), double(height()) / image_.height());
  const double left = 0.5 * (width() - scale * image_.width());
  const double top = 0.5 * (height() - scale * image_.height());
  // Pixel centres sit at integers: pixel (0, 0) covers [-0.5, 0.5]^2.
  return QTransform(scale, 0, 0, scale, left + 0.5 * scale, top + 0.5 * scale);
}

std::optional<QPointF> ImageCanvas::widgetToImage(const QPointF& p) const {
  if (image_.isNull()) return std::nullopt;
  const QPointF q = imageToWidget().inverted().map(p);
  if (q.x() < -0.5 || q.y() < -0.5 || q.x() >= image_.width() - 0.5 || q.y() >= image_.height() - 0.5)
    return std::nullopt;
  return q;
}

void ImageCanvas::paintEvent(QPaintEvent*) {
  QPainter painter(this);
  painter.fillRect(rect(), QColor(24, 24, 24));
  if (image_.isNull()) {
    painter.setPen(QColor(160, 160, 160));
    painter.drawText(rect(), Qt::AlignCenter, placeholder_);
    return;
  }
  painter.setRenderHint(QPainter::SmoothPixmapTransform, true);
  const QTransform toWidget = imageToWidget();
  const QRectF target = toWidget.mapRect(QRectF(-0.5, -0.5, image_.width(), image_.height()));
  painter.drawImage(target, image_);
  painter.setTransform(toWidget);
  painter.setRenderHint(QPainter::Antialiasing, true);
  paintOverlay(painter);
  if (tool_) tool_->paint(*this, painter);
}

void ImageCanvas::paintOverlay(QPainter&) {}

void ImageCanvas::mouseMoveEvent(QMouseEvent* event) {
  const std::optional<QPointF> pixel = widgetToImage(event->position());
  emit hovered(pixel);
  if (tool_ && !image_.isNull()) {
    // A drag keeps going outside the image: map the position without clipping.
    const QPointF unclipped = imageToWidget().inverted().map(event->position());
    if (toolDragging_ || pixel) tool_->move(*this, unclipped, event->buttons());
  }
  QWidget::mouseMoveEvent(event);
}

void ImageCanvas::mousePressEvent(QMouseEvent* event) {
  const std::optional<QPointF> pixel = widgetToImage(event->position());
  if (tool_ && pixel && tool_->press(*this, *pixel, event->button(), event->modifiers())) {
    toolDragging_ = true;
    return;
  }
  if (event->button() == Qt::LeftButton && pixel) emit clicked(*pixel, event->modifiers());
  QWidget::mousePressEvent(event);
}

void ImageCanvas::mouseReleaseEvent(QMouseEvent* event) {
  if (tool_ && toolDragging_) {
    toolDragging_ = event->buttons() != Qt::NoButton;
    if (!image_.isNull()) tool_->release(*this, imageToWidget().inverted().map(event->position()), event->button());
    return;
  }
  QWidget::mouseReleaseEvent(event);
}

void ImageCanvas::contextMenuEvent(QContextMenuEvent* event) { emit contextMenuRequested(event->globalPos()); }

void ImageCanvas::leaveEvent(QEvent* event) {
  emit hovered(std::nullopt);
  QWidget::leaveEvent(event);
}

}  // namespace hf::ui
