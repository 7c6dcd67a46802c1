#include "ui/evaluate/OrientationHistogram.h"

#include <QPainter>
#include <algorithm>
#include <cmath>

namespace hf::ui {

std::vector<long> orientationHistogram(const eval::OrientationErrors& errors, double binDegrees) {
  const int bins = std::max(1, int(std::ceil(180.0 / binDegrees - 1e-9)));
  std::vector<long> counts(std::size_t(bins), 0);
  const double n = double(errors.count());
  long below = 0;  // objects within the previous bin's upper edge
  for (int i = 0; i < bins; ++i) {
    // The last edge is 180 exactly (an error is at most pi); others are whole multiples.
    const double edge = i + 1 == bins ? 180.0 : binDegrees * (i + 1);
    const long within = std::lround(n * errors.shareWithinDegrees(edge));
    counts[std::size_t(i)] = within - below;
    below = within;
  }
  // Rounding to degrees can leave an error of exactly pi a hair above 180.
  if (below < errors.count()) counts.back() += errors.count() - below;
  return counts;
}

OrientationHistogram::OrientationHistogram(QWidget* parent) : QWidget(parent) {
  setMinimumSize(240, 140);
  setToolTip(tr("Orientation error of each object with votes: the angle between its true rotation\n"
                "and the rotation its votes chose (thesis Eq. 14), in 10 degree bins."));
}

void OrientationHistogram::setErrors(const eval::OrientationErrors& errors) {
  counts_ = orientationHistogram(errors);
  mean_ = errors.meanDegrees();
  median_ = errors.percentileDegrees(50.0);
  total_ = errors.count();
  update();
}

void OrientationHistogram::clearErrors() {
  counts_.clear();
  total_ = 0;
  update();
}

void OrientationHistogram::paintEvent(QPaintEvent*) {
  QPainter painter(this);
  painter.fillRect(rect(), palette().base());
  const int left = 40, right = 12, top = 22, bottom = 34;
  const QRectF plot(left, top, std::max(10, width() - left - right), std::max(10, height() - top - bottom));
  painter.setPen(palette().text().color());
  const QString title = total_ > 0 ? tr("Orientation error: %1 objects, mean %2° (red), median %3° (green)")
                                         .arg(total_)
                                         .arg(mean_, 0, 'f', 1)
                                         .arg(median_, 0, 'f', 1)
                                   : tr("Orientation error: no objects with votes");
  painter.drawText(QRectF(0, 2, width(), top - 4), Qt::AlignCenter, title);
  painter.drawRect(plot);
  const auto xOf = [&](double degrees) { return plot.left() + plot.width() * degrees / 180.0; };
  for (int d = 0; d <= 180; d += 30)
    painter.drawText(QRectF(xOf(d) - 20, plot.bottom() + 2, 40, 14), Qt::AlignCenter, QString::number(d));
  painter.drawText(QRectF(plot.left(), plot.bottom() + 16, plot.width(), 16), Qt::AlignCenter, tr("degrees"));
  if (counts_.empty() || total_ == 0) return;
  const long most = *std::max_element(counts_.begin(), counts_.end());
  painter.drawText(QRectF(0, plot.top() - 7, left - 4, 14), Qt::AlignRight | Qt::AlignVCenter, QString::number(most));
  painter.drawText(QRectF(0, plot.bottom() - 7, left - 4, 14), Qt::AlignRight | Qt::AlignVCenter, "0");
  const double bin = plot.width() / double(counts_.size());
  for (std::size_t i = 0; i < counts_.size(); ++i) {
    const double h = plot.height() * double(counts_[i]) / double(std::max(1L, most));
    painter.fillRect(QRectF(plot.left() + bin * double(i) + 1, plot.bottom() - h, bin - 2, h), QColor(70, 130, 180));
  }
  painter.setPen(QPen(QColor(214, 39, 40), 2));
  painter.drawLine(QPointF(xOf(mean_), plot.top()), QPointF(xOf(mean_), plot.bottom()));
  painter.setPen(QPen(QColor(44, 160, 44), 2, Qt::DashLine));
  painter.drawLine(QPointF(xOf(median_), plot.top()), QPointF(xOf(median_), plot.bottom()));
}

}  // namespace hf::ui
