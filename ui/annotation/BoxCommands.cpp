#include "ui/annotation/BoxCommands.h"

#include <QCoreApplication>

namespace hf::ui {

namespace {
QString textFor(BoxField field, int id, bool exists) {
  const QString box = QCoreApplication::translate("BoxCommands", "box %1").arg(id);
  switch (field) {
    case BoxField::Exists:
      return exists ? QCoreApplication::translate("BoxCommands", "Add %1").arg(box)
                    : QCoreApplication::translate("BoxCommands", "Delete %1").arg(box);
    case BoxField::Ready: return QCoreApplication::translate("BoxCommands", "Mark %1 ready").arg(box);
    case BoxField::Shape: return QCoreApplication::translate("BoxCommands", "Move %1").arg(box);
    case BoxField::Class: return QCoreApplication::translate("BoxCommands", "Change the class of %1").arg(box);
    case BoxField::Name: return QCoreApplication::translate("BoxCommands", "Rename %1").arg(box);
  }
  return box;
}
}  // namespace

ChangeBoxCommand::ChangeBoxCommand(BoxDocument* document, int id, std::optional<DocumentBox> before,
                                   std::optional<DocumentBox> after, BoxField field, int dragId)
    : QUndoCommand(textFor(field, id, after.has_value())),
      document_(document),
      boxId_(id),
      before_(std::move(before)),
      after_(std::move(after)),
      field_(field),
      dragId_(dragId) {}

void ChangeBoxCommand::undo() { document_->applyBox(boxId_, before_, false); }

// A merging command's redo is its newest state: interim while the drag still runs.
void ChangeBoxCommand::redo() { document_->applyBox(boxId_, after_, dragId_ != 0); }

int ChangeBoxCommand::id() const { return 0x4246; }

bool ChangeBoxCommand::mergeWith(const QUndoCommand* other) {
  const auto* next = dynamic_cast<const ChangeBoxCommand*>(other);
  if (!next || dragId_ == 0 || next->dragId_ != dragId_ || next->boxId_ != boxId_ || next->field_ != field_)
    return false;
  after_ = next->after_;
  return true;
}

}  // namespace hf::ui
