#pragma once
// EvaluatePage: the window's Evaluate mode, the thesis's evaluation (`hf predict`, §7.1)
// on a dataset with ground truth. The user picks a dataset folder (annotated), a forest
// folder, the depth range START..MAX and a device, and presses Run; the evaluation runs
// on a worker thread (EvaluationRunner: progress per frame and depth, Cancel, the window
// stays responsive) and its results arrive as one immutable EvaluationResult, shown as
// the AP per depth (single-class and class-aware), the precision-recall curve, the
// confusion matrix and an orientation-error histogram. Export writes the files
// `hf predict` writes (performance.data, precision_recall.data, confusion_matrix.data,
// report.json, precision_recall.png) with the same engine code, so they are the same bytes.
//
//   auto* page = new EvaluatePage;
//   page->setForest(trainPage->forestFolder());   // the Train/Detect pages hand theirs over
//   page->setDataset("/data/test/dataset");
//   page->run();                                  // returns at once; finished() follows

#include <QString>
#include <QWidget>

#include "hf/core/Error.h"
#include "ui/evaluate/EvaluationTypes.h"

class QComboBox;
class QLabel;
class QLineEdit;
class QProgressBar;
class QPushButton;
class QSpinBox;

namespace hf::ui {

class ConfusionTable;
class EvaluationRunner;
class EvaluationSummaryTable;
class OrientationHistogram;
class PrecisionRecallChart;

class EvaluatePage : public QWidget {
  Q_OBJECT

 public:
  explicit EvaluatePage(QWidget* parent = nullptr);
  /// Cancels a running evaluation and waits for its worker to stop.
  ~EvaluatePage() override;

  /// The test set: a dataset folder with annotations, or a folder of them.
  void setDataset(const QString& folder);
  QString dataset() const;
  /// The forest to evaluate: a folder of tree-*.json.gz (the Train/Detect pages hand theirs over).
  void setForest(const QString& folder);
  QString forest() const;
  /// The tested tree depths START..MAX (root = 1), as `hf predict START MAX`.
  void setDepthRange(int start, int max);
  /// "cpu", "cuda", "cuda:N" or "auto" (Device::parse).
  void setDevice(const QString& device);
  /// Evaluates only the first `frames` frames (0: all), as `hf predict --frames`.
  void setMaxFrames(qint64 frames);

  /// The request the form describes now (what Run would start).
  EvaluationRequest request() const;
  /// Starts the evaluation on the worker (the Run button); ignored while one runs.
  void run();
  /// Asks the running evaluation to stop (the Cancel button); cancelled() follows.
  void cancel();
  bool isRunning() const;

  /// The last finished evaluation; null before the first.
  const EvaluationResultPtr& result() const { return result_; }
  /// Writes `hf predict`'s files for the last result into `folder` (created if needed);
  /// false, with the engine's message shown, when there is no result or the write fails.
  bool exportTo(const QString& folder);

  // The result widgets, for the window's tests and screenshots.
  PrecisionRecallChart* chart() const { return chart_; }
  ConfusionTable* confusionTable() const { return confusion_; }
  OrientationHistogram* histogram() const { return histogram_; }
  EvaluationSummaryTable* summaryTable() const { return summary_; }
  /// The line under the buttons: progress stage, the outcome or the engine's error.
  QString statusText() const;

 signals:
  void started();
  /// `fraction` of the whole run in [0, 1], `stage` e.g. "evaluate / depth 3".
  void progressed(double fraction, const QString& stage);
  void finished(const hf::ui::EvaluationResultPtr& result);
  void cancelled();
  /// The engine's error (hf::Error kind and text); the page shows it too.
  void failed(hf::ErrorKind kind, const QString& message);
  void exported(const QString& folder);

 private:
  void buildForm();
  void setRunning(bool running);
  void showResult(const EvaluationResultPtr& result);
  void showError(hf::ErrorKind kind, const QString& message);
  void chooseExportFolder();
  void selectDepth(int index);

  EvaluationRunner* runner_ = nullptr;
  EvaluationResultPtr result_;
  QLineEdit* dataset_ = nullptr;
  QLineEdit* forest_ = nullptr;
  QSpinBox* startDepth_ = nullptr;
  QSpinBox* maxDepth_ = nullptr;
  QSpinBox* frames_ = nullptr;
  QComboBox* device_ = nullptr;
  QPushButton* run_ = nullptr;
  QPushButton* cancel_ = nullptr;
  QPushButton* export_ = nullptr;
  QProgressBar* progress_ = nullptr;
  QLabel* status_ = nullptr;
  QComboBox* depthChoice_ = nullptr;
  EvaluationSummaryTable* summary_ = nullptr;
  PrecisionRecallChart* chart_ = nullptr;
  ConfusionTable* confusion_ = nullptr;
  OrientationHistogram* histogram_ = nullptr;
};

}  // namespace hf::ui
