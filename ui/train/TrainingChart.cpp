#include "ui/train/TrainingChart.h"

#include <QPainter>
#include <QPainterPath>
#include <QVBoxLayout>
#include <algorithm>

#ifdef HF_UI_HAVE_CHARTS
#include <QtCharts/QChart>
#include <QtCharts/QChartView>
#include <QtCharts/QLineSeries>
#include <QtCharts/QValueAxis>
#endif

namespace hf::ui {

namespace {

const QColor kNodesColour(41, 128, 185);
const QColor kSecondsColour(211, 84, 0);

struct Series {
  QList<QPointF> nodes, seconds;  // x: the level's place in the run, from 1
  double maxNodes = 1.0, maxSeconds = 0.001;
};

Series seriesOf(const std::vector<LevelRecord>& levels) {
  Series s;
  for (std::size_t i = 0; i < levels.size(); ++i) {
    const double x = double(i + 1);
    s.nodes.append({x, double(levels[i].nodesOpen)});
    s.maxNodes = std::max(s.maxNodes, double(levels[i].nodesOpen));
    if (levels[i].seconds >= 0.0) {  // a running level has no time yet
      s.seconds.append({x, levels[i].seconds});
      s.maxSeconds = std::max(s.maxSeconds, levels[i].seconds);
    }
  }
  return s;
}

}  // namespace

#ifdef HF_UI_HAVE_CHARTS

struct TrainingChart::Impl {
  QChart* chart = nullptr;
  QLineSeries* nodes = nullptr;
  QLineSeries* seconds = nullptr;
  QValueAxis *x = nullptr, *nodesAxis = nullptr, *secondsAxis = nullptr;
};

TrainingChart::TrainingChart(QWidget* parent) : QWidget(parent), impl_(std::make_unique<Impl>()) {
  Impl& d = *impl_;
  d.chart = new QChart;
  d.chart->setTitle(tr("Levels split"));
  d.chart->legend()->setAlignment(Qt::AlignBottom);
  d.chart->setMargins(QMargins(4, 4, 4, 4));
  d.nodes = new QLineSeries;
  d.nodes->setName(tr("open nodes"));
  d.nodes->setColor(kNodesColour);
  d.seconds = new QLineSeries;
  d.seconds->setName(tr("seconds per level"));
  d.seconds->setColor(kSecondsColour);
  d.chart->addSeries(d.nodes);
  d.chart->addSeries(d.seconds);
  d.x = new QValueAxis;
  d.x->setTitleText(tr("level (all trees, in order)"));
  d.x->setLabelFormat(QStringLiteral("%d"));
  d.nodesAxis = new QValueAxis;
  d.nodesAxis->setTitleText(tr("open nodes"));
  d.nodesAxis->setLabelFormat(QStringLiteral("%d"));
  d.nodesAxis->setLinePenColor(kNodesColour);
  d.secondsAxis = new QValueAxis;
  d.secondsAxis->setTitleText(tr("s"));
  d.secondsAxis->setLinePenColor(kSecondsColour);
  d.chart->addAxis(d.x, Qt::AlignBottom);
  d.chart->addAxis(d.nodesAxis, Qt::AlignLeft);
  d.chart->addAxis(d.secondsAxis, Qt::AlignRight);
  d.nodes->attachAxis(d.x);
  d.nodes->attachAxis(d.nodesAxis);
  d.seconds->attachAxis(d.x);
  d.seconds->attachAxis(d.secondsAxis);
  auto* view = new QChartView(d.chart, this);
  view->setRenderHint(QPainter::Antialiasing);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(view);
  setMinimumHeight(200);
  setLevels({});
}

TrainingChart::~TrainingChart() = default;

void TrainingChart::setLevels(const std::vector<LevelRecord>& levels) {
  Impl& d = *impl_;
  const Series s = seriesOf(levels);
  d.nodes->replace(s.nodes);
  d.seconds->replace(s.seconds);
  d.x->setRange(1.0, std::max(2.0, double(levels.size())));
  d.x->setTickCount(std::clamp(int(levels.size()), 2, 9));
  d.nodesAxis->setRange(0.0, s.maxNodes * 1.1);
  d.secondsAxis->setRange(0.0, s.maxSeconds * 1.1);
}

int TrainingChart::nodePoints() const { return int(impl_->nodes->count()); }
int TrainingChart::secondPoints() const { return int(impl_->seconds->count()); }

void TrainingChart::paintEvent(QPaintEvent* event) { QWidget::paintEvent(event); }

#else  // QPainter: the same two series, without Qt Charts

struct TrainingChart::Impl {
  Series series;
  int levels = 0;
};

TrainingChart::TrainingChart(QWidget* parent) : QWidget(parent), impl_(std::make_unique<Impl>()) {
  setMinimumHeight(200);
}

TrainingChart::~TrainingChart() = default;

void TrainingChart::setLevels(const std::vector<LevelRecord>& levels) {
  impl_->series = seriesOf(levels);
  impl_->levels = int(levels.size());
  update();
}

int TrainingChart::nodePoints() const { return int(impl_->series.nodes.size()); }
int TrainingChart::secondPoints() const { return int(impl_->series.seconds.size()); }

void TrainingChart::paintEvent(QPaintEvent*) {
  QPainter painter(this);
  painter.setRenderHint(QPainter::Antialiasing);
  painter.fillRect(rect(), palette().base());
  const QRectF plot = QRectF(rect()).adjusted(48, 24, -48, -36);
  painter.setPen(palette().text().color());
  painter.drawText(QRectF(0, 0, width(), 22), Qt::AlignCenter, tr("Levels split"));
  painter.drawRect(plot);
  const Series& s = impl_->series;
  const double xMax = std::max(2.0, double(impl_->levels));
  const auto draw = [&](const QList<QPointF>& points, double yMax, const QColor& colour) {
    if (points.isEmpty()) return;
    QPainterPath path;
    for (int i = 0; i < points.size(); ++i) {
      const QPointF p(plot.left() + (points[i].x() - 1.0) / (xMax - 1.0) * plot.width(),
                      plot.bottom() - points[i].y() / (yMax * 1.1) * plot.height());
      i == 0 ? path.moveTo(p) : path.lineTo(p);
    }
    painter.setPen(QPen(colour, 2));
    painter.drawPath(path);
  };
  draw(s.nodes, s.maxNodes, kNodesColour);
  draw(s.seconds, s.maxSeconds, kSecondsColour);
  painter.setPen(kNodesColour);
  painter.drawText(QRectF(0, plot.top(), 46, 16), Qt::AlignRight, QString::number(s.maxNodes * 1.1, 'g', 3));
  painter.setPen(kSecondsColour);
  painter.drawText(QRectF(plot.right() + 2, plot.top(), 46, 16), Qt::AlignLeft,
                   QStringLiteral("%1 s").arg(s.maxSeconds * 1.1, 0, 'g', 3));
  painter.setPen(palette().text().color());
  painter.drawText(QRectF(plot.left(), plot.bottom() + 4, plot.width(), 30), Qt::AlignCenter,
                   tr("open nodes (blue) and seconds per level (orange), levels in order"));
}

#endif

}  // namespace hf::ui
