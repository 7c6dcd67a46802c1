#pragma once
// OrientationHistogram: the orientation errors of one depth (thesis Eq. 14, the angle
// between the true and the voted rotation) as a histogram over 0..180 degrees, with the
// mean and median marked. A QPainter widget (no OpenGL, no Charts needed).

#include <QWidget>
#include <vector>

#include "hf/eval/OrientationError.h"

namespace hf::ui {

/// Objects per bin of `binDegrees` over [0, 180]: bin 0 is [0, b], bin i (i-1)·b .. i·b
/// (lower end open). Exact counts, from OrientationErrors::shareWithinDegrees; the counts
/// add up to errors.count().
std::vector<long> orientationHistogram(const eval::OrientationErrors& errors, double binDegrees = 10.0);

class OrientationHistogram : public QWidget {
  Q_OBJECT

 public:
  explicit OrientationHistogram(QWidget* parent = nullptr);
  /// Shows `errors` in bins of 10 degrees.
  void setErrors(const eval::OrientationErrors& errors);
  void clearErrors();
  const std::vector<long>& counts() const { return counts_; }
  QSize sizeHint() const override { return {360, 200}; }

 protected:
  void paintEvent(QPaintEvent* event) override;

 private:
  std::vector<long> counts_;
  double mean_ = 0.0, median_ = 0.0;
  long total_ = 0;
};

}  // namespace hf::ui
