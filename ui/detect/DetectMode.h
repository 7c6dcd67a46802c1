#pragma once
// DetectMode: the window's Detect mode, assembled in one place: the detection
// controller (its worker thread), the docks (RGB with the detections' boxes, their
// object masks, the Hough space, the controls) and the keys of Appendix C (Space
// toggles the Hough view, `v` the verbose readout). The Hough projections are asked of
// the engine only while the Hough dock is visible, the 3D cells only while its 3D tab is.

#include <QList>
#include <QObject>

class QAction;
class QDockWidget;
class QMainWindow;

namespace hf::ui {

class DetectionController;
class DetectionMaskView;
class DetectionView;
class DetectPanel;
class HoughDock;

class DetectMode : public QObject {
  Q_OBJECT

 public:
  /// Makes the docks in `window` (hidden until the mode is shown); `interactive` off: no dialogs.
  DetectMode(QMainWindow& window, bool interactive, QObject* parent = nullptr);
  ~DetectMode() override;

  DetectionController* controller() const { return controller_; }
  DetectPanel* panel() const { return panel_; }
  DetectionView* rgb() const { return rgb_; }
  DetectionMaskView* mask() const { return mask_; }
  HoughDock* hough() const { return hough_; }
  /// The mode's docks with their short names (detect, detect-rgb, detect-mask, hough).
  const QList<QDockWidget*>& docks() const { return docks_; }
  static QStringList dockNames();
  /// Space (Appendix C): shows or hides the Hough-space dock.
  QAction* toggleHoughAction() const { return toggleHough_; }
  /// v (Appendix C): the verbose readout.
  QAction* verboseAction() const { return verbose_; }
  /// The mode's keys work only while it is shown (Space is Play in Annotate).
  void setKeysEnabled(bool on);
  /// Takes a forest (from the Train mode) into the controls; `dataset` gives the box sizes.
  void useForest(const QString& folder, const QString& dataset = {});

 private:
  void connectViews();

  DetectionController* controller_;
  DetectPanel* panel_;
  DetectionView* rgb_;
  DetectionMaskView* mask_;
  HoughDock* hough_;
  QList<QDockWidget*> docks_;
  QAction *toggleHough_, *verbose_;
};

}  // namespace hf::ui
