#pragma once
// Banner: a strip across the top of the window for what the user must see without being
// interrupted by a dialog: an engine error (with its kind), or lost tracking with a
// Reset button. Never modal, so a scripted run without a display never blocks on it.

#include <QFrame>

#include "hf/core/Error.h"

class QLabel;
class QPushButton;

namespace hf::ui {

class Banner : public QFrame {
  Q_OBJECT

 public:
  explicit Banner(QWidget* parent = nullptr);
  /// Shows an engine error, e.g. "i/o error: cannot read .../rgb/1.png".
  void showError(hf::ErrorKind kind, const QString& message);
  /// Shows "tracking lost" with the tracker's reason and the Reset button.
  void showTrackingLost(const QString& message);
  /// Hides the tracking banner (tracking is back); an error banner stays until dismissed.
  void clearTrackingLost();
  QString text() const;
  bool showsTrackingLost() const { return trackingLost_; }

 signals:
  void resetRequested();

 private:
  void showMessage(const QString& text, const QString& colour, bool withReset);

  QLabel* label_;
  QPushButton* reset_;
  QPushButton* dismiss_;
  bool trackingLost_ = false;
};

}  // namespace hf::ui
