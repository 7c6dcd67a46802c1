#pragma once
// BoxDocument: the boxes being annotated at the current frame, the selected box, the
// class new boxes get (+ and -) and the undo stack. Every edit is a QUndoCommand
// (BoxCommands.h) pushed here; consecutive edits of one box with one drag id merge into
// one command (a mouse drag, a held rotation key), as Tiled's ChangeValue does.
//
// A box is a draft until it is marked ready (the thesis's "object ready", key r): drafts
// are drawn and edited but not annotated. Ready boxes are the annotation session's
// boxes: every change to one is announced with sessionEdit(), which the window's engine
// worker turns into AnnotationSession::setBox / removeBox (holding from the current
// frame on) and ProjectStore::recordEdit. When the session's boxes change under the
// document (a seek, a reopened project), syncReadyBoxes() takes them without an undo step.

#include <QObject>
#include <QUndoStack>
#include <optional>
#include <string>
#include <vector>

#include "ui/annotation/BoxGeometry.h"
#include "hf/annotate/AnnotationProject.h"
#include "hf/annotate/BoxesFile.h"

namespace hf::ui {

/// One box of the document.
struct DocumentBox {
  annotate::WorldBox box;
  bool ready = false;  ///< annotated (in the session); false: a draft being placed

  friend bool operator==(const DocumentBox& a, const DocumentBox& b);
};

/// What an edit changes, for its undo text and its merging.
enum class BoxField { Exists, Ready, Shape, Class, Name };

/// A change for the annotation session: set (add or replace) `box`, or remove `box.id`.
struct SessionEdit {
  enum class Kind { Set, Remove };
  Kind kind = Kind::Set;
  annotate::WorldBox box;  ///< for Remove only box.id counts
};

/// The project edit (holding from `frame` on) that records a session edit.
annotate::BoxEdit toProjectEdit(const SessionEdit& edit, std::int64_t frame);
/// The ready boxes of a project at source frame `frame` (AnnotationProject::boxesAt).
std::vector<DocumentBox> documentBoxesAt(const annotate::AnnotationProject& project, std::int64_t frame);

class BoxDocument : public QObject {
  Q_OBJECT
 public:
  explicit BoxDocument(QObject* parent = nullptr);

  // --- reading -------------------------------------------------------------------------
  /// The boxes in id order.
  const std::vector<DocumentBox>& boxes() const { return boxes_; }
  /// The box with `id`, or nullptr.
  const DocumentBox* find(int id) const;
  /// The selected box's id; 0 when none.
  int selectedId() const { return selectedId_; }
  /// The selected box, or nullptr.
  const DocumentBox* selected() const { return find(selectedId_); }
  /// The class (1..65535) that new boxes get.
  int currentClass() const { return currentClass_; }
  QUndoStack* undoStack() { return &undo_; }
  /// The id addBox gives a box with id 0: one above every id this document has seen.
  int nextFreeId() const;

  // --- tool state (not undoable) -------------------------------------------------------
  /// Selects box `id` (0: none); unknown ids select none.
  void select(int id);
  /// Selects the box after (o) / before (O) the selected one in id order, wrapping.
  void selectNext();
  void selectPrevious();
  /// Class + and - (kept in 1..65535).
  void incrementClass();
  void decrementClass();
  void setCurrentClass(int classId);
  /// New boxes never get an id below `id` (the session's nextFreeId: ids of boxes
  /// removed at other frames stay unused).
  void reserveIdsBelow(int id);

  // --- edits (each one undo command) ---------------------------------------------------
  /// Adds a box (id 0: nextFreeId(); class 0: currentClass()) and selects it; returns its id.
  int addBox(annotate::WorldBox box, bool ready);
  /// Removes box `id` (x); false when there is none.
  bool removeBox(int id);
  /// Marks box `id` ready (r); false when there is none or it already is.
  bool markReady(int id);
  /// Sets the pose and size; edits with the same box and dragId != 0 merge.
  bool setShape(int id, const BoxShape& shape, int dragId = 0);
  bool setPose(int id, const Pose& worldFromObject, int dragId = 0);
  bool setSize(int id, const Eigen::Vector3f& size, int dragId = 0);
  bool setClass(int id, int classId);
  bool rename(int id, const std::string& name);
  /// Turns box `id` by `radians` about its own axis `axis` through its centre.
  bool rotate(int id, int axis, float radians, int dragId = 0);

  /// A fresh id for a drag (or a key held down): its edits merge into one command.
  int beginDrag();
  /// Ends the drag: its command stops merging; sessionEdit() announces the final box.
  void endDrag(int dragId);

  // --- the session's side ----------------------------------------------------------------
  /// Replaces the ready boxes with the session's (drafts and the undo stack are kept).
  void syncReadyBoxes(const std::vector<annotate::WorldBox>& boxes);

  /// Used by the undo commands: puts `box` in place of the box with its id (or adds it),
  /// or removes it (nullopt with `id`). Emits changed() and, for ready boxes, sessionEdit().
  void applyBox(int id, const std::optional<DocumentBox>& box, bool interim);

 signals:
  /// Box `id` was added, changed or removed.
  void changed(int id);
  /// The selected box is now `id` (0: none).
  void selectionChanged(int id);
  void currentClassChanged(int classId);
  /// A ready box changed. `interim` is true while a drag is in progress (the worker may
  /// skip those); the drag's last state comes again with interim false from endDrag().
  void sessionEdit(const hf::ui::SessionEdit& edit, bool interim);

 private:
  bool push(int id, std::optional<DocumentBox> after, BoxField field, int dragId);

  std::vector<DocumentBox> boxes_;
  int selectedId_ = 0;
  int currentClass_ = 1;
  int idFloor_ = 1;
  int nextDragId_ = 1;
  int activeDragId_ = 0;
  QUndoStack undo_;
};

}  // namespace hf::ui

Q_DECLARE_METATYPE(hf::ui::SessionEdit)
