#pragma once
// The RGB feed: the live colour frame with every box that holds at it drawn as a
// wireframe in its object's colour (projected with the frame's pose and intrinsics);
// with the annotation tool attached, the tool draws and edits them instead.

#include <vector>

#include "hf/annotate/BoxesFile.h"
#include "hf/core/Intrinsics.h"
#include "hf/core/Pose.h"
#include "ui/engine/EngineTypes.h"
#include "ui/views/ImageCanvas.h"

namespace hf::ui {

class RgbView : public ImageCanvas {
  Q_OBJECT

 public:
  explicit RgbView(QWidget* parent = nullptr);

 public slots:
  void showSnapshot(const hf::ui::SnapshotPtr& snapshot);

 protected:
  void paintOverlay(QPainter& painter) override;

 private:
  std::vector<annotate::WorldBox> boxes_;
  Pose worldFromCamera_ = Pose::Identity();
  Intrinsics intrinsics_;
};

/// Draws the boxes' wireframes (image pixels of a camera at T_world_camera) with an id
/// label; the top face is drawn heavier so the box's up is readable.
void paintBoxWireframes(QPainter& painter, const std::vector<annotate::WorldBox>& boxes, const Pose& worldFromCamera,
                        const Intrinsics& intrinsics, double pixelScale);

}  // namespace hf::ui
