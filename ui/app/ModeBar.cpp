#include "ui/app/ModeBar.h"

#include <QAction>
#include <QActionGroup>

namespace hf::ui {

ModeBar::ModeBar(QWidget* parent) : QToolBar(tr("Modes"), parent) {
  setObjectName(QStringLiteral("toolbar-modes"));
  auto* group = new QActionGroup(this);
  group->setExclusive(true);
  annotate_ = addAction(tr("Annotate"));
  annotate_->setToolTip(tr("Reconstruct the video and annotate its objects with boxes (Ctrl+F1)"));
  annotate_->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_F1));
  train_ = addAction(tr("Train"));
  train_->setToolTip(tr("Train a Hough forest on the written dataset (Ctrl+F2)"));
  train_->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_F2));
  detect_ = addAction(tr("Detect"));
  detect_->setToolTip(tr("Detect objects live with a forest, and look at its Hough space (Ctrl+F3)"));
  detect_->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_F3));
  evaluate_ = addAction(tr("Evaluate"));
  evaluate_->setToolTip(tr("Evaluate a forest on a dataset with ground truth: AP, precision-recall, confusion, "
                           "orientation error (Ctrl+F4)"));
  evaluate_->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_F4));
  for (QAction* action : {annotate_, train_, detect_, evaluate_}) {
    action->setCheckable(true);
    group->addAction(action);
  }
  annotate_->setChecked(true);
}

}  // namespace hf::ui
