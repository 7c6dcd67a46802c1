#include "ui/evaluate/PrecisionRecallChart.h"

#include <QPainter>
#include <QVBoxLayout>
#include <iterator>

#ifdef HF_UI_HAVE_CHARTS
#include <QtCharts/QChart>
#include <QtCharts/QChartView>
#include <QtCharts/QLineSeries>
#include <QtCharts/QValueAxis>
#endif

namespace hf::ui {
namespace {

// The colours of hf predict's plot family, distinct on white.
const QColor kCurveColours[] = {QColor(31, 119, 180), QColor(214, 39, 40), QColor(44, 160, 44),
                                QColor(148, 103, 189), QColor(255, 127, 14), QColor(23, 190, 207)};

QColor colourOf(std::size_t i) { return kCurveColours[i % std::size(kCurveColours)]; }

}  // namespace

QString curveName(const eval::DepthEvaluation& depth) {
  return QStringLiteral("depth %1 (AP %2)").arg(depth.depth).arg(depth.curve.averagePrecision, 0, 'f', 3);
}

PrecisionRecallChart::PrecisionRecallChart(QWidget* parent) : QWidget(parent) {
  setMinimumSize(320, 240);
#ifdef HF_UI_HAVE_CHARTS
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  auto* view = new QChartView(new QChart, this);
  view->setRenderHint(QPainter::Antialiasing);
  view->chart()->setTitle(tr("Precision-recall"));
  layout->addWidget(view);
  chartView_ = view;
  setResult(nullptr);
#endif
}

bool PrecisionRecallChart::usesQtCharts() {
#ifdef HF_UI_HAVE_CHARTS
  return true;
#else
  return false;
#endif
}

void PrecisionRecallChart::setResult(const EvaluationResultPtr& result) {
  curves_.clear();
  if (result)
    for (const eval::DepthEvaluation& d : result->outcome.depths) {
      Curve curve{curveName(d), {}};
      for (const eval::PrecisionRecallPoint& p : d.curve.points) curve.points.emplace_back(p.recall, p.precision);
      curves_.push_back(std::move(curve));
    }
#ifdef HF_UI_HAVE_CHARTS
  QChart* chart = static_cast<QChartView*>(chartView_)->chart();
  chart->removeAllSeries();
  for (QAbstractAxis* axis : chart->axes()) {
    chart->removeAxis(axis);
    delete axis;
  }
  auto* x = new QValueAxis;
  x->setRange(0.0, 1.0);
  x->setTitleText(tr("Recall"));
  x->setLabelFormat(QStringLiteral("%.1f"));
  x->setTickCount(6);  // 0, 0.2, ... 1, as hf predict's plot
  auto* y = new QValueAxis;
  y->setRange(0.0, 1.0);
  y->setTitleText(tr("Precision"));
  y->setLabelFormat(QStringLiteral("%.1f"));
  y->setTickCount(6);
  chart->addAxis(x, Qt::AlignBottom);
  chart->addAxis(y, Qt::AlignLeft);
  for (std::size_t i = 0; i < curves_.size(); ++i) {
    auto* series = new QLineSeries;
    series->setName(curves_[i].name);
    series->setColor(colourOf(i));
    QList<QPointF> points(curves_[i].points.begin(), curves_[i].points.end());
    series->replace(points);
    chart->addSeries(series);
    series->attachAxis(x);
    series->attachAxis(y);
  }
  chart->legend()->setVisible(!curves_.empty());
  chart->legend()->setAlignment(Qt::AlignBottom);
#endif
  update();
}

int PrecisionRecallChart::seriesCount() const {
#ifdef HF_UI_HAVE_CHARTS
  return int(static_cast<QChartView*>(chartView_)->chart()->series().size());
#else
  return int(curves_.size());
#endif
}

int PrecisionRecallChart::pointCount(int series) const {
  if (series < 0 || series >= seriesCount()) return 0;
#ifdef HF_UI_HAVE_CHARTS
  const auto* line = static_cast<QLineSeries*>(static_cast<QChartView*>(chartView_)->chart()->series().at(series));
  return int(line->count());
#else
  return int(curves_[std::size_t(series)].points.size());
#endif
}

void PrecisionRecallChart::paintEvent(QPaintEvent* event) {
  QWidget::paintEvent(event);
  if (chartView_) return;  // Qt Charts draws
  // The QPainter fallback: axes 0..1 with ticks every 0.2, the curves, a legend.
  QPainter painter(this);
  painter.setRenderHint(QPainter::Antialiasing);
  painter.fillRect(rect(), Qt::white);
  const int left = 48, right = 16, top = 24, bottom = 40 + 16 * int(curves_.size());
  const QRectF plot(left, top, std::max(10, width() - left - right), std::max(10, height() - top - bottom));
  const auto at = [&](QPointF p) {
    return QPointF(plot.left() + p.x() * plot.width(), plot.bottom() - p.y() * plot.height());
  };
  painter.setPen(Qt::black);
  painter.drawText(QRectF(0, 0, width(), top), Qt::AlignCenter, tr("Precision-recall"));
  painter.drawRect(plot);
  for (int i = 0; i <= 5; ++i) {
    const double v = 0.2 * i;
    const QPointF xTick = at({v, 0.0}), yTick = at({0.0, v});
    painter.setPen(QColor(220, 220, 220));
    painter.drawLine(QPointF(xTick.x(), plot.top()), QPointF(xTick.x(), plot.bottom()));
    painter.drawLine(QPointF(plot.left(), yTick.y()), QPointF(plot.right(), yTick.y()));
    painter.setPen(Qt::black);
    const QString label = QString::number(v, 'f', 1);
    painter.drawText(QRectF(xTick.x() - 20, plot.bottom() + 2, 40, 16), Qt::AlignCenter, label);
    painter.drawText(QRectF(0, yTick.y() - 8, left - 4, 16), Qt::AlignRight | Qt::AlignVCenter, label);
  }
  painter.drawText(QRectF(plot.left(), plot.bottom() + 18, plot.width(), 16), Qt::AlignCenter, tr("Recall"));
  for (std::size_t i = 0; i < curves_.size(); ++i) {
    painter.setPen(QPen(colourOf(i), 2));
    QPolygonF line;
    for (const QPointF& p : curves_[i].points) line << at(p);
    painter.drawPolyline(line);
    const double y = plot.bottom() + 38 + 16 * double(i);
    painter.drawLine(QPointF(plot.left(), y), QPointF(plot.left() + 24, y));
    painter.setPen(Qt::black);
    painter.drawText(QPointF(plot.left() + 30, y + 5), curves_[i].name);
  }
}

}  // namespace hf::ui
