#pragma once
// The Hough-space view without OpenGL: the frame's vote grid summed along z (as the
// image: x right, y down) and along y (seen from above: x right, near at the top), as
// the engine's heat maps (detect::renderHoughProjection of the device-reduced
// projections, one pixel per cell), with each detection's centre marked in its class
// colour. Painted with QPainter, so it works on every platform (offscreen included).

#include <QImage>
#include <QWidget>
#include <vector>

#include "hf/detect/Detection.h"
#include "ui/detect/DetectionTypes.h"

namespace hf::ui {

class HoughProjectionView : public QWidget {
  Q_OBJECT

 public:
  explicit HoughProjectionView(QWidget* parent = nullptr);

  /// The heat map painted for `view` (one pixel per cell); null before a frame with projections.
  const QImage& projectionImage(detect::HoughView view) const;
  /// Where detection `index`'s centre is marked in the `view` heat map (cell units:
  /// heat-map pixels, pixel centres at +0.5); nullopt when outside the grid.
  std::optional<QPointF> markerAt(std::size_t index, detect::HoughView view) const;
  /// The widget rectangle each heat map is painted into (for tests and picking).
  QRectF panelRect(detect::HoughView view) const;
  QSize sizeHint() const override { return {480, 300}; }

 public slots:
  void showFrame(const hf::ui::DetectionFramePtr& frame);
  void clear();

 protected:
  void paintEvent(QPaintEvent* event) override;

 private:
  void paintPanel(QPainter& painter, detect::HoughView view) const;

  QImage alongZ_, alongY_;
  std::optional<detect::HoughProjection> projectionZ_, projectionY_;
  std::vector<detect::Detection> detections_;
  double totalVotes_ = 0.0;
};

/// The continuous cell coordinates (x, y for AlongZ; x, z for AlongY) of a camera-frame
/// point in a projection's grid; nullopt when behind the camera or outside the grid.
std::optional<QPointF> houghCellOf(const detect::HoughProjection& projection, const Eigen::Vector3f& point);

}  // namespace hf::ui
