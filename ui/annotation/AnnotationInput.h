#pragma once
// AnnotationInput: the keys and mouse of Appendix A (AnnotationKeyMap.h) and the gizmo
// (BoxGizmo.h) applied to a BoxDocument. A view forwards its key and mouse events here
// with its camera and mouse positions in the camera image's pixels; the view repaints on
// gizmoChanged() and the document's changed(), and sets the cursor from cursorChanged().
// A press on a gizmo handle drags the handle; elsewhere the thesis's drags apply (left:
// x & y, Ctrl-left: z, middle: scale x & y, Ctrl-middle: scale z). Every drag and every
// run of one held rotation key is one undo command.

#include <QObject>
#include <QPointF>
#include <optional>

#include "ui/annotation/AnnotationKeyMap.h"
#include "ui/annotation/BoxDocument.h"
#include "ui/annotation/BoxGizmo.h"
#include "ui/annotation/PinholeCamera.h"

namespace hf::ui {

/// The thesis's mouse drags: the box shape after dragging `deltaPixels` (u right, v down)
/// from `start` in `mode`, seen through `camera`. TranslateXY moves in the box's base
/// plane (right on screen: right; up on screen: away from the camera), TranslateZ along
/// its z (up on screen: up); ScaleXY grows x with right and y with up, about the base
/// centre; ScaleZ grows z with up, the base fixed. Rates are kTranslateMetresPerPixel and
/// kScaleMetresPerPixel; edges stay >= kMinBoxEdge.
BoxShape applyMouseDrag(MouseMode mode, const BoxShape& start, const PinholeCamera& camera,
                        const Eigen::Vector2f& deltaPixels);

class AnnotationInput : public QObject {
  Q_OBJECT
 public:
  explicit AnnotationInput(BoxDocument* document, QObject* parent = nullptr);

  BoxDocument* document() const { return document_; }
  const BoxGizmo& gizmo() const { return gizmo_; }
  /// The mode a drag or the next click is in (PlaceObject after NewObject).
  MouseMode mode() const { return mode_; }
  Qt::CursorShape cursor() const { return cursorFor(mode_); }

  /// Runs the action (as its key would), e.g. from a context menu.
  void trigger(AnnotationAction action, bool autoRepeat = false);
  /// A key press; true when it is one of the tool's keys (the event is then used).
  bool keyPress(int key, Qt::KeyboardModifiers modifiers, bool autoRepeat);
  /// A key release; ends the merging of a held rotation key.
  void keyRelease(int key, bool autoRepeat);

  /// A mouse press at `pixel` of a view seen through `camera`; true when used.
  bool mousePress(const PinholeCamera& camera, const Eigen::Vector2f& pixel, Qt::MouseButton button,
                  Qt::KeyboardModifiers modifiers);
  /// A mouse move: drags, or hover highlighting when no button is down.
  bool mouseMove(const PinholeCamera& camera, const Eigen::Vector2f& pixel, Qt::MouseButtons buttons);
  bool mouseRelease(const PinholeCamera& camera, const Eigen::Vector2f& pixel, Qt::MouseButton button);

 signals:
  /// NewObject then a click at `pixel` (the model render's pixels): the worker places a
  /// box of class `classId` there (annotate::placeBoxAtClick on the current model) and
  /// adds it with document->addBox(box, false).
  void placeRequested(QPointF pixel, int classId);
  /// Arrow keys: turn the model view's viewpoint by these angles (degrees).
  void viewRotateRequested(float yawDegrees, float pitchDegrees);
  void cursorChanged(Qt::CursorShape shape);
  /// The gizmo's hover or drag state changed: repaint.
  void gizmoChanged();

 private:
  void setMode(MouseMode mode);
  void syncGizmo();
  void finishDrag();

  BoxDocument* document_;
  BoxGizmo gizmo_;
  MouseMode mode_ = MouseMode::None;
  // The drag in progress (gizmo or thesis mode), one undo command.
  int dragId_ = 0;
  int dragBox_ = 0;
  MouseMode dragMode_ = MouseMode::None;
  BoxShape dragStart_;
  Eigen::Vector2f pressPixel_ = Eigen::Vector2f::Zero();
  PinholeCamera dragCamera_;
  // A held rotation key: its repeats merge.
  int heldKey_ = 0;
  int heldDragId_ = 0;
};

}  // namespace hf::ui
