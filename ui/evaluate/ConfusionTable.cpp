#include "ui/evaluate/ConfusionTable.h"

#include <QHeaderView>
#include <algorithm>

namespace hf::ui {

ConfusionTable::ConfusionTable(QWidget* parent) : QTableWidget(parent) {
  setEditTriggers(QAbstractItemView::NoEditTriggers);
  setSelectionMode(QAbstractItemView::NoSelection);
  horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  // As tall as its rows (a few classes or depths), so the plots get the rest.
  setSizeAdjustPolicy(QAbstractScrollArea::AdjustToContents);
  setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Maximum);
  verticalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  setToolTip(tr("Rows: true class of each test object. Columns: the class its votes chose\n"
                "(\"no votes\": no vote reached its 30 cm sphere)."));
}

void ConfusionTable::clearMatrix() {
  clear();
  setRowCount(0);
  setColumnCount(0);
}

void ConfusionTable::setMatrix(const eval::ConfusionMatrix& matrix) {
  clearMatrix();
  const int classes = std::max(matrix.classCount(), 2);  // as formatConfusionMatrixData
  setRowCount(classes - 1);
  setColumnCount(classes + 1);
  QStringList columns{tr("no votes")};
  for (int p = 1; p < classes; ++p) columns << tr("class %1").arg(p);
  columns << tr("correct");
  setHorizontalHeaderLabels(columns);
  QStringList rows;
  for (int t = 1; t < classes; ++t) rows << tr("true %1").arg(t);
  setVerticalHeaderLabels(rows);
  for (int t = 1; t < classes; ++t) {
    long rowTotal = 0;
    for (int p = 0; p < classes; ++p) {
      const long n = matrix.count(t, p);
      rowTotal += n;
      auto* item = new QTableWidgetItem(QString::number(n));
      item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
      item->setData(Qt::UserRole, qlonglong(n));
      if (p == t) item->setBackground(QColor(200, 235, 200));
      setItem(t - 1, p, item);
    }
    const QString share =
        rowTotal > 0 ? QString::number(100.0 * double(matrix.count(t, t)) / double(rowTotal), 'f', 1) + " %" : "–";
    auto* item = new QTableWidgetItem(share);
    item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
    setItem(t - 1, classes, item);
  }
}

long ConfusionTable::shownCount(int truth, int predicted) const {
  if (truth < 1 || truth - 1 >= rowCount() || predicted < 0 || predicted >= columnCount() - 1) return -1;
  const QTableWidgetItem* cell = item(truth - 1, predicted);
  return cell ? long(cell->data(Qt::UserRole).toLongLong()) : -1;
}

}  // namespace hf::ui
