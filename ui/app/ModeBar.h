#pragma once
// The mode bar: Annotate · Train · Detect · Evaluate, one checked at a time. The bar
// only offers the choice; ui/app/Modes switches the docks and pages.

#include <QToolBar>

class QAction;

namespace hf::ui {

class ModeBar : public QToolBar {
  Q_OBJECT

 public:
  explicit ModeBar(QWidget* parent = nullptr);
  QAction* annotate() const { return annotate_; }
  QAction* train() const { return train_; }
  QAction* detect() const { return detect_; }
  QAction* evaluate() const { return evaluate_; }

 private:
  QAction *annotate_, *train_, *detect_, *evaluate_;
};

}  // namespace hf::ui
