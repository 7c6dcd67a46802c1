#include "ui/evaluate/EvaluationSummaryTable.h"

#include <QHeaderView>

namespace hf::ui {

EvaluationSummaryTable::EvaluationSummaryTable(QWidget* parent) : QTableWidget(0, ColumnCount, parent) {
  setHorizontalHeaderLabels({tr("Depth"), tr("AP"), tr("AP any class"), tr("AP class-aware"), tr("Accuracy"),
                             tr("Orient. mean °"), tr("Orient. median °"), tr("Objects"), tr("Frames"),
                             tr("Detections"), tr("ms/frame")});
  horizontalHeaderItem(AveragePrecision)
      ->setToolTip(tr("Area under the precision-recall curve (§7.1); class-aware when the test set has several "
                      "classes"));
  horizontalHeaderItem(ClassAgnostic)->setToolTip(tr("AP when any class may take any object"));
  horizontalHeaderItem(ClassAware)->setToolTip(tr("AP when the predicted class must match the object's"));
  horizontalHeaderItem(Accuracy)->setToolTip(tr("Share of objects whose votes chose their class"));
  horizontalHeaderItem(Detections)->setToolTip(tr("Mean-shift detections within 30 cm of an object / all"));
  setEditTriggers(QAbstractItemView::NoEditTriggers);
  setSelectionBehavior(QAbstractItemView::SelectRows);
  setSelectionMode(QAbstractItemView::SingleSelection);
  verticalHeader()->hide();
  horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  // As tall as its rows (a few classes or depths), so the plots get the rest.
  setSizeAdjustPolicy(QAbstractScrollArea::AdjustToContents);
  setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Maximum);
}

void EvaluationSummaryTable::setResult(const EvaluationResultPtr& result) {
  setRowCount(0);
  if (!result) return;
  const auto& depths = result->outcome.depths;
  setRowCount(int(depths.size()));
  for (int row = 0; row < int(depths.size()); ++row) {
    const eval::DepthEvaluation& d = depths[std::size_t(row)];
    const auto put = [&](Column column, double value, const QString& text) {
      auto* item = new QTableWidgetItem(text);
      item->setData(Qt::UserRole, value);
      item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
      setItem(row, column, item);
    };
    const auto number = [&](Column column, double value, int decimals) {
      put(column, value, QString::number(value, 'f', decimals));
    };
    number(Depth, d.depth, 0);
    number(AveragePrecision, d.curve.averagePrecision, 4);
    number(ClassAgnostic, d.averagePrecisionClassAgnostic, 4);
    number(ClassAware, d.averagePrecisionClassAware, 4);
    number(Accuracy, d.confusion.accuracy(), 4);
    number(OrientationMean, d.orientation.meanDegrees(), 2);
    number(OrientationMedian, d.orientation.percentileDegrees(50.0), 1);
    number(Objects, double(d.objects), 0);
    number(Frames, double(d.frames), 0);
    put(Detections, double(d.detectionsCorrect),
        QStringLiteral("%1 / %2").arg(d.detectionsCorrect).arg(d.detections));
    number(MsPerFrame, 1e3 * d.secondsPerFrame, 1);
  }
}

double EvaluationSummaryTable::value(int row, Column column) const {
  const QTableWidgetItem* cell = item(row, column);
  return cell ? cell->data(Qt::UserRole).toDouble() : 0.0;
}

}  // namespace hf::ui
