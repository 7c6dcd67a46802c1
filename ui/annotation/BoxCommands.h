#pragma once
// The undo commands of the box document: one command replaces one box's whole state
// (DocumentBox before -> after, or its absence), so undo and redo restore it exactly.
// A command made with a drag id merges with the next one of the same box, field and
// drag id, so a mouse drag is one undo step.

#include <QUndoCommand>
#include <optional>

#include "ui/annotation/BoxDocument.h"

namespace hf::ui {

class ChangeBoxCommand : public QUndoCommand {
 public:
  /// Box `id` goes from `before` to `after` (nullopt: absent); dragId 0 never merges.
  ChangeBoxCommand(BoxDocument* document, int id, std::optional<DocumentBox> before, std::optional<DocumentBox> after,
                   BoxField field, int dragId);
  void undo() override;
  void redo() override;
  int id() const override;
  bool mergeWith(const QUndoCommand* other) override;

  int boxId() const { return boxId_; }
  int dragId() const { return dragId_; }
  BoxField field() const { return field_; }
  /// Stops merging (the drag ended).
  void close() { dragId_ = 0; }

 private:
  BoxDocument* document_;
  int boxId_;
  std::optional<DocumentBox> before_, after_;
  BoxField field_;
  int dragId_;
};

}  // namespace hf::ui
