#pragma once
// AnnotationController: the annotation editing (ui/annotation/) wired to the window and
// the engine. It owns the box document (boxes, selection, class, undo stack), the input
// (Appendix A keys and drags, the gizmo), the box side panel and the project store
// (autosave), and attaches itself as the tool of the RGB view and the model view, so
// both draw and edit the same boxes, each through its own camera.
//
//   document edits of ready boxes  -> engine setBox / removeBox (from the current frame on)
//                                     and the project's edit list (autosaved)
//   N, then a click on a view      -> the engine places a box there (a draft)
//   r                              -> the draft is ready: the session annotates with it
//   engine snapshots               -> the document's ready boxes (after a seek, a reopen)

#include <QObject>
#include <optional>

#include "ui/annotation/AnnotationInput.h"
#include "ui/annotation/BoxDocument.h"
#include "ui/annotation/ProjectStore.h"
#include "ui/app/Docks.h"
#include "ui/engine/EngineTypes.h"
#include "ui/views/CanvasTool.h"

class QKeyEvent;
class QWidget;

namespace hf::ui {

class BoxPanel;
class EngineController;

class AnnotationController : public QObject, public CanvasTool {
  Q_OBJECT

 public:
  /// `interactive` off (scripted runs): unsaved changes are discarded without asking.
  AnnotationController(EngineController& engine, const Docks& docks, QWidget* window, bool interactive);
  ~AnnotationController() override;

  BoxDocument* document() { return &document_; }
  AnnotationInput* input() { return &input_; }
  ProjectStore* project() { return &project_; }
  /// The side panel (made here, shown in a dock by the window).
  BoxPanel* panel() const { return panel_; }
  /// Before opening another source or quitting: true when the project may close (no
  /// edits made, or saved, or discarded at the prompt); false when the user cancelled.
  bool mayClose();
  /// Hands the open source's project to the store (before a save with no edits yet).
  void startProject();
  /// Appendix A's keys: true when the event was one of them.
  bool keyPress(const QKeyEvent& event);
  void keyRelease(const QKeyEvent& event);
  /// Shows the right-click menu of Appendix A (class + -, new object, ready, cycle, delete).
  void showMenu(const QPoint& globalPosition);

  // CanvasTool: the views' mouse and overlay.
  bool press(const ImageCanvas& canvas, QPointF pixel, Qt::MouseButton button,
             Qt::KeyboardModifiers modifiers) override;
  bool move(const ImageCanvas& canvas, QPointF pixel, Qt::MouseButtons buttons) override;
  bool release(const ImageCanvas& canvas, QPointF pixel, Qt::MouseButton button) override;
  void paint(const ImageCanvas& canvas, QPainter& painter) override;

 private:
  void onOpened(const SourceInfo& info);
  void onSnapshot(const SnapshotPtr& snapshot);
  void onSessionEdit(const SessionEdit& edit, bool interim);
  void onPlaceRequested(QPointF pixel, int classId);
  void repaintViews();
  void setViewCursors(Qt::CursorShape shape);

  EngineController& engine_;
  Docks docks_;
  QWidget* window_;
  BoxDocument document_;
  AnnotationInput input_;
  ProjectStore project_;
  BoxPanel* panel_;
  SnapshotPtr current_;
  // The project of the source open now; it goes to the store (and can be unsaved) only
  // with the first edit, so looking at a source never asks to save anything.
  annotate::AnnotationProject pendingProject_;
  bool projectStarted_ = false;
  std::optional<PinholeCamera> pressCamera_;  // the camera of the view last pressed on
  int editsInFlight_ = 0;                     // box edits sent to the worker and not yet applied there
  bool interimPending_ = false;               // a drag of a ready box is in progress
};

}  // namespace hf::ui
