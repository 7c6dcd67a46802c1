#pragma once
// TrainingChart: the live chart of a training run: open nodes of each level split (left
// axis) and the seconds it took (right axis), levels in the order they were split across
// all trees (x). Drawn with Qt Charts where the build has it (HF_UI_HAVE_CHARTS), else
// with QPainter; both take the same TrainingLevelLog.

#include <QWidget>
#include <memory>
#include <vector>

#include "ui/train/TrainingLevelLog.h"

namespace hf::ui {

class TrainingChart : public QWidget {
  Q_OBJECT

 public:
  explicit TrainingChart(QWidget* parent = nullptr);
  ~TrainingChart() override;

  /// Shows `levels` (the whole log; redrawn from it).
  void setLevels(const std::vector<LevelRecord>& levels);
  /// Points drawn: (open nodes, seconds) series lengths, for tests.
  int nodePoints() const;
  int secondPoints() const;

 protected:
  void paintEvent(QPaintEvent* event) override;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace hf::ui
