#pragma once
// The mode bar: Annotate · Train · Detect. Training and detection come with the window's
// training and detection part; until then their modes are shown disabled, saying so.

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

 private:
  QAction *annotate_, *train_, *detect_;
};

}  // namespace hf::ui
