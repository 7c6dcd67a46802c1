#pragma once
// The Detect mode's object-mask view: each detection's mask (its box's silhouette
// limited to the pixels whose depth lies inside the box, ui/detect/DetectionGeometry.h)
// in its class colour over the frame, and a line per detection with its pixel count.

#include <QImage>
#include <QWidget>

#include "ui/detect/DetectionTypes.h"

class QListWidget;

namespace hf::ui {

class ImageCanvas;

class DetectionMaskView : public QWidget {
  Q_OBJECT

 public:
  explicit DetectionMaskView(QWidget* parent = nullptr);
  ImageCanvas* canvas() const { return canvas_; }
  QStringList objectLines() const;

 public slots:
  void showFrame(const hf::ui::DetectionFramePtr& frame);
  void clear();

 private:
  ImageCanvas* canvas_;
  QListWidget* objects_;
};

/// `color` with each labelled pixel of `mask` (1 + detection index) blended towards its
/// detection's class colour by `opacity`.
QImage detectionMaskOverlay(const Image<Rgb8>& color, const Image<std::uint16_t>& mask,
                            const std::vector<detect::Detection>& detections, float opacity);

}  // namespace hf::ui
