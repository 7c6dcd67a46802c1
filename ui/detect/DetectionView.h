#pragma once
// The Detect mode's RGB view: the frame with each detection's 3D box projected on it
// (the frame's intrinsics) in its class colour, labelled with class and score.

#include <QColor>
#include <vector>

#include "hf/core/Intrinsics.h"
#include "hf/detect/Detection.h"
#include "ui/detect/DetectionTypes.h"
#include "ui/views/ImageCanvas.h"

namespace hf::ui {

class DetectionView : public ImageCanvas {
  Q_OBJECT

 public:
  explicit DetectionView(QWidget* parent = nullptr);
  const std::vector<detect::Detection>& detections() const { return detections_; }

 public slots:
  void showFrame(const hf::ui::DetectionFramePtr& frame);
  void clear();

 protected:
  void paintOverlay(QPainter& painter) override;

 private:
  std::vector<detect::Detection> detections_;
  Intrinsics intrinsics_;
};

/// The overlay colour of class `classId` (detect::classColour, as `hf detect` draws it).
QColor detectionClassColour(int classId);
/// "class 2 · 0.41": a detection's label.
QString detectionLabel(const detect::Detection& detection);
/// Draws the detections' boxes (image pixels of `intrinsics`) with their labels; pens and
/// text in screen pixels when the painter scales by `pixelScale`.
void paintDetectionBoxes(QPainter& painter, const std::vector<detect::Detection>& detections,
                         const Intrinsics& intrinsics, double pixelScale);

}  // namespace hf::ui
