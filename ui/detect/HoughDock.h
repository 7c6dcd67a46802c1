#pragma once
// The Hough-space dock: the frame's vote grid as the QPainter projections
// (HoughProjectionView, always) and, where OpenGL exists, the 3D cells (HoughGlView) on
// a second tab, with the threshold the 3D view's cells are taken at and a line of
// figures (votes, cells shown). What it needs from the worker follows what is visible:
// wantsProjections / wantsCells say so, and the Detect mode passes it on.

#include <QWidget>

#include "ui/detect/DetectionTypes.h"

class QDoubleSpinBox;
class QLabel;
class QTabWidget;

namespace hf::ui {

class HoughGlView;
class HoughProjectionView;

class HoughDock : public QWidget {
  Q_OBJECT

 public:
  /// `withGl`: make the 3D tab (only where a GL context can exist).
  explicit HoughDock(bool withGl, QWidget* parent = nullptr);
  HoughProjectionView* projections() const { return projections_; }
  HoughGlView* glView() const { return gl_; }  ///< nullptr without OpenGL
  /// Shows the 3D tab (true) or the projections (false); no-op without OpenGL.
  void showThreeD(bool on);
  bool threeDShown() const;
  /// The cells the 3D view asks for (on when it is the tab shown).
  HoughCellRequest cellRequest() const;
  QString readout() const;

 public slots:
  void showFrame(const hf::ui::DetectionFramePtr& frame);
  void clear();

 signals:
  void cellRequestChanged(const hf::ui::HoughCellRequest& request);

 private:
  HoughProjectionView* projections_;
  HoughGlView* gl_ = nullptr;
  QTabWidget* tabs_ = nullptr;
  QDoubleSpinBox* cellThreshold_ = nullptr;
  QLabel* readout_;
};

}  // namespace hf::ui
