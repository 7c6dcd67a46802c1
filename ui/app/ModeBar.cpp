#include "ui/app/ModeBar.h"

#include <QAction>
#include <QActionGroup>

namespace hf::ui {

ModeBar::ModeBar(QWidget* parent) : QToolBar(tr("Modes"), parent) {
  setObjectName(QStringLiteral("toolbar-modes"));
  auto* group = new QActionGroup(this);
  group->setExclusive(true);
  annotate_ = addAction(tr("Annotate"));
  annotate_->setToolTip(tr("Reconstruct the video and annotate its objects with boxes"));
  train_ = addAction(tr("Train"));
  train_->setToolTip(tr("Training comes with the window's training and detection part; use `hf train` meanwhile"));
  detect_ = addAction(tr("Detect"));
  detect_->setToolTip(tr("Detection comes with the window's training and detection part; use `hf detect` meanwhile"));
  for (QAction* action : {annotate_, train_, detect_}) {
    action->setCheckable(true);
    group->addAction(action);
  }
  annotate_->setChecked(true);
  train_->setEnabled(false);
  detect_->setEnabled(false);
}

}  // namespace hf::ui
