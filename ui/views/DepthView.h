#pragma once
// The depth dock: the frame's depth colour-mapped over its own range, and under it the
// metric readout at the mouse: metres at the pixel, the camera-frame 3D point and the
// world point (the "metric preview": a wrong depth scale or focal length shows at once as
// implausible distances and sizes).

#include <QWidget>
#include <optional>

#include "ui/engine/EngineTypes.h"

class QLabel;

namespace hf::ui {

class ImageCanvas;

/// How readouts write lengths (the engine works in metres).
enum class LengthUnit { Metres, Millimetres };

/// The readout line for pixel (u, v) of a snapshot: depth and 3D points in `unit`, or why none.
QString depthReadout(const session::AnnotationSnapshot& snapshot, int u, int v, LengthUnit unit = LengthUnit::Metres);

class DepthView : public QWidget {
  Q_OBJECT

 public:
  explicit DepthView(QWidget* parent = nullptr);
  ImageCanvas* canvas() const { return canvas_; }
  /// The readout text now shown.
  QString readout() const;
  void setLengthUnit(LengthUnit unit) { unit_ = unit; }

 public slots:
  void showSnapshot(const hf::ui::SnapshotPtr& snapshot);

 private:
  void showReadout(std::optional<QPointF> pixel);

  ImageCanvas* canvas_;
  QLabel* range_;
  QLabel* readout_;
  SnapshotPtr snapshot_;
  LengthUnit unit_ = LengthUnit::Metres;
};

}  // namespace hf::ui
