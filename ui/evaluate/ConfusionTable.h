#pragma once
// ConfusionTable: one depth's confusion matrix as a table, the rows and columns of
// `hf predict`'s confusion_matrix.data: a row per true object class (1 ..), a column
// per predicted class, column 0 "no votes" (no vote reached the object). Counts are
// objects; the diagonal (correct) is tinted, and each row's share correct is shown last.

#include <QTableWidget>

#include "hf/eval/ConfusionMatrix.h"

namespace hf::ui {

class ConfusionTable : public QTableWidget {
  Q_OBJECT

 public:
  explicit ConfusionTable(QWidget* parent = nullptr);
  /// Shows `matrix` (at least classes 0 and 1, as confusion_matrix.data does).
  void setMatrix(const eval::ConfusionMatrix& matrix);
  /// Clears the table.
  void clearMatrix();
  /// The count shown for true class `truth` (>= 1) predicted as `predicted`; -1 when absent.
  long shownCount(int truth, int predicted) const;
};

}  // namespace hf::ui
