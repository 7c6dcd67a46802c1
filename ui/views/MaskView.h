#pragma once
// The object mask dock: each object's pixels in its colour over the frame, and a list of
// the objects with their visible fraction (how much of each box the camera sees) and
// whether the frame keeps them.

#include <QWidget>

#include "ui/engine/EngineTypes.h"

class QListWidget;

namespace hf::ui {

class ImageCanvas;

class MaskView : public QWidget {
  Q_OBJECT

 public:
  explicit MaskView(QWidget* parent = nullptr);
  ImageCanvas* canvas() const { return canvas_; }
  /// The object list's lines, top to bottom.
  QStringList objectLines() const;

 public slots:
  void showSnapshot(const hf::ui::SnapshotPtr& snapshot);

 private:
  ImageCanvas* canvas_;
  QListWidget* objects_;
};

}  // namespace hf::ui
