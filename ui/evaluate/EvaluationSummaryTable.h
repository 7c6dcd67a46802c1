#pragma once
// EvaluationSummaryTable: one row per tested depth with the figures `hf predict` prints:
// AP (the curve's: class-aware when the test set has several classes), class-agnostic
// and class-aware AP, classification accuracy, orientation error (mean, median),
// objects, frames, mean-shift detections (correct / all) and detection time.

#include <QTableWidget>

#include "ui/evaluate/EvaluationTypes.h"

namespace hf::ui {

class EvaluationSummaryTable : public QTableWidget {
  Q_OBJECT

 public:
  enum Column { Depth, AveragePrecision, ClassAgnostic, ClassAware, Accuracy, OrientationMean, OrientationMedian,
                Objects, Frames, Detections, MsPerFrame, ColumnCount };

  explicit EvaluationSummaryTable(QWidget* parent = nullptr);
  /// One row per depth of `result`; null clears the table.
  void setResult(const EvaluationResultPtr& result);
  /// The value behind a cell (the unrounded double, or the count), for tests.
  double value(int row, Column column) const;
};

}  // namespace hf::ui
