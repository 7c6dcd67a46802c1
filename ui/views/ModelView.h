#pragma once
// The model view dock: the TSDF model from a free viewpoint, rendered by the engine's
// raycast on the worker (AnnotationSession::render) and painted with QPainter from the
// shaded image, with the boxes over it.
//
// Mouse and keys (left and middle drags are the box editing of Appendix A):
//   right drag         orbit about the pivot         Shift + right drag   pan
//   wheel              zoom towards the pivot        double click         pivot := surface point there
//   arrow keys         orbit (Appendix A)            right click          the annotation menu
//   buttons            follow camera, fit, top, front, side
// Until the user moves it, the view follows the live camera.

#include <QWidget>
#include <optional>

#include "ui/engine/EngineTypes.h"
#include "ui/views/ImageCanvas.h"
#include "ui/views/ViewCamera.h"

class QToolButton;

namespace hf::ui {

class EngineController;

/// The canvas of the model view: paints the render, the boxes and the pivot, and turns
/// mouse and keys into camera moves.
class ModelCanvas : public ImageCanvas {
  Q_OBJECT

 public:
  explicit ModelCanvas(QWidget* parent = nullptr);
  void setOverlay(const std::vector<annotate::WorldBox>& boxes, const Pose& renderPose,
                  const Intrinsics& renderIntrinsics, const Eigen::Vector3f& pivot);

 signals:
  void orbitBy(float yawRadians, float pitchRadians);
  void panBy(float dx, float dy);  ///< image pixels of the render
  void zoomBy(float factor);
  void pickAt(QPointF pixel);  ///< image pixels of the render

 protected:
  void paintOverlay(QPainter& painter) override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void mouseDoubleClickEvent(QMouseEvent* event) override;
  void wheelEvent(QWheelEvent* event) override;
  void keyPressEvent(QKeyEvent* event) override;
  /// The menu comes from the right button's release when it did not orbit.
  void contextMenuEvent(QContextMenuEvent* event) override;

 private:
  std::vector<annotate::WorldBox> boxes_;
  Pose renderPose_ = Pose::Identity();
  Intrinsics renderIntrinsics_;
  Eigen::Vector3f pivot_ = Eigen::Vector3f::Zero();
  std::optional<QPointF> dragFrom_;
  QPointF pressedAt_;
  bool dragged_ = false;
  bool panning_ = false;
};

class ModelView : public QWidget {
  Q_OBJECT

 public:
  explicit ModelView(EngineController* engine, QWidget* parent = nullptr);
  ModelCanvas* canvas() const { return canvas_; }
  const ViewCamera& camera() const { return camera_; }
  bool following() const { return following_; }
  /// True once a render of the model has been shown.
  bool hasRender() const { return shown_ != nullptr; }
  /// The render size for a canvas of `width` x `height`: the same aspect, at most
  /// kMaxRenderPixels pixels (the CPU raycast's cost grows with them).
  static QSize renderSize(int width, int height);

 public slots:
  void showSnapshot(const hf::ui::SnapshotPtr& snapshot);
  void showRender(const hf::ui::RenderPtr& images, quint64 requestId);
  void setFollowing(bool follow);
  /// Orbits the viewpoint about the pivot (degrees; the arrow keys of Appendix A).
  void rotateView(float yawDegrees, float pitchDegrees);
  void fitToModel();
  void showStandardView(hf::ui::StandardView view);
  /// Asks the worker for a render of the current camera (merged with one in flight).
  void requestRender();

 signals:
  /// The newest render request was answered: painted, or found no model to show.
  void renderShown();

 private:
  void moveCamera(const ViewCamera& camera);
  QToolButton* addButton(const QString& text, const QString& tip);

  EngineController* engine_;
  ModelCanvas* canvas_;
  QToolButton* follow_ = nullptr;
  ViewCamera camera_;
  bool following_ = true;
  bool haveUp_ = false;
  Eigen::Vector3f forward_ = Eigen::Vector3f::UnitZ();  // the first camera's view direction
  SnapshotPtr snapshot_;
  RenderPtr shown_;
  quint64 inFlight_ = 0;  // id of the newest request sent, 0: none pending
  bool dirty_ = false;    // the camera or model changed while a render was in flight
};

}  // namespace hf::ui
