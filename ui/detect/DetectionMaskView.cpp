#include "ui/detect/DetectionMaskView.h"

#include <QListWidget>
#include <QPixmap>
#include <QVBoxLayout>

#include "ui/detect/DetectionGeometry.h"
#include "ui/detect/DetectionView.h"
#include "ui/views/ImageCanvas.h"
#include "ui/views/ImageConversion.h"

namespace hf::ui {

namespace {
constexpr float kMaskOpacity = 0.6f;
}

DetectionMaskView::DetectionMaskView(QWidget* parent)
    : QWidget(parent), canvas_(new ImageCanvas(this)), objects_(new QListWidget(this)) {
  canvas_->setPlaceholder(tr("no detection running"));
  objects_->setMaximumHeight(110);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(2, 2, 2, 2);
  layout->addWidget(canvas_, 1);
  layout->addWidget(objects_);
}

QStringList DetectionMaskView::objectLines() const {
  QStringList lines;
  for (int i = 0; i < objects_->count(); ++i) lines << objects_->item(i)->text();
  return lines;
}

void DetectionMaskView::showFrame(const DetectionFramePtr& frame) {
  const session::DetectionSnapshot& s = frame->snapshot;
  const std::vector<detect::Detection>& detections = s.found.detections;
  objects_->clear();
  if (frame->depth.empty() || !frame->depth.sameSize(s.color)) {
    canvas_->setImage(toQImage(s.color));
    objects_->addItem(tr("no depth for this frame: no masks"));
    return;
  }
  const Image<std::uint16_t> mask = detectionMask(detections, frame->depth, s.intrinsics);
  canvas_->setImage(detectionMaskOverlay(s.color, mask, detections, kMaskOpacity));
  std::vector<std::int64_t> pixels(detections.size(), 0);
  for (std::int64_t i = 0; i < mask.pixelCount(); ++i)
    if (const int label = mask.data()[i]) ++pixels[std::size_t(label - 1)];
  for (std::size_t i = 0; i < detections.size(); ++i) {
    QPixmap swatch(12, 12);
    swatch.fill(detectionClassColour(detections[i].classId));
    objects_->addItem(new QListWidgetItem(
        QIcon(swatch), tr("detection %1 · %2 · %3 px").arg(i + 1).arg(detectionLabel(detections[i])).arg(pixels[i])));
  }
  if (detections.empty()) objects_->addItem(tr("no detections in this frame"));
}

void DetectionMaskView::clear() {
  canvas_->setImage(QImage());
  objects_->clear();
}

QImage detectionMaskOverlay(const Image<Rgb8>& color, const Image<std::uint16_t>& mask,
                            const std::vector<detect::Detection>& detections, float opacity) {
  QImage image = color.empty() ? QImage(mask.width(), mask.height(), QImage::Format_RGB888) : toQImage(color);
  if (color.empty()) image.fill(Qt::black);
  for (int y = 0; y < mask.height(); ++y) {
    uchar* line = image.scanLine(y);
    for (int x = 0; x < mask.width(); ++x) {
      const int label = mask(x, y);
      if (label == 0 || label > int(detections.size())) continue;
      const QColor c = detectionClassColour(detections[std::size_t(label - 1)].classId);
      uchar* p = line + 3 * x;
      p[0] = uchar(float(p[0]) * (1.0f - opacity) + float(c.red()) * opacity);
      p[1] = uchar(float(p[1]) * (1.0f - opacity) + float(c.green()) * opacity);
      p[2] = uchar(float(p[2]) * (1.0f - opacity) + float(c.blue()) * opacity);
    }
  }
  return image;
}

}  // namespace hf::ui
