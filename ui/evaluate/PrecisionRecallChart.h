#pragma once
// PrecisionRecallChart: the precision-recall curves of an evaluation, one per tested depth
// (recall on x, precision on y, both 0..1), each named with its AP in the legend, as
// `hf predict`'s precision_recall.png. Drawn with Qt Charts where the build has it
// (HF_UI_HAVE_CHARTS), else with QPainter; both read the same points.

#include <QWidget>
#include <vector>

#include "ui/evaluate/EvaluationTypes.h"

namespace hf::ui {

class PrecisionRecallChart : public QWidget {
  Q_OBJECT

 public:
  explicit PrecisionRecallChart(QWidget* parent = nullptr);

  /// Shows one curve per depth of `result`; null clears the chart.
  void setResult(const EvaluationResultPtr& result);
  /// Curves shown (one per depth).
  int seriesCount() const;
  /// Points of curve `series` as drawn (for Qt Charts: the series' own point count).
  int pointCount(int series) const;
  /// True when drawn by Qt Charts, false for the QPainter fallback.
  static bool usesQtCharts();

 protected:
  void paintEvent(QPaintEvent* event) override;

 private:
  struct Curve {
    QString name;
    std::vector<QPointF> points;  ///< (recall, precision)
  };
  std::vector<Curve> curves_;
  QWidget* chartView_ = nullptr;  ///< the QChartView, when built with Qt Charts
};

/// The legend name of one depth's curve: "depth 15 (AP 0.598)".
QString curveName(const eval::DepthEvaluation& depth);

}  // namespace hf::ui
