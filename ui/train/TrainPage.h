#pragma once
// TrainPage: the window's Train mode as one widget — the training parameter form
// (generated from forest::trainingSchema()), presets, the dataset, output and device
// pickers, Train / Cancel, the live progress (tree, level, ETA, chart of open nodes and
// seconds per level, stage times) and the summary. Training runs on a worker thread
// (TrainingWorker); this page only sends it a job and shows what comes back, so the
// window stays responsive. The window adds it as a page (central stack or dock) and
// takes forestReady() to Detect:
//
//   auto* train = new TrainPage(this);
//   connect(annotationWriter, &X::datasetWritten, train, &TrainPage::setSuggestedDataset);
//   connect(train, &TrainPage::forestReady, detect, &DetectPage::openForest);

#include <QString>
#include <QWidget>
#include <memory>
#include <vector>

#include "hf/core/Error.h"
#include "ui/train/TrainingLevelLog.h"
#include "ui/train/TrainingTypes.h"  // the signals' types, declared before moc uses them

class QAction;
class QComboBox;
class QLabel;
class QLineEdit;
class QProgressBar;
class QPushButton;
class QThread;
class QTreeWidget;

namespace hf::ui {

class TrainingChart;
class TrainingForm;
class TrainingPresets;
class TrainingWorker;

class TrainPage : public QWidget {
  Q_OBJECT

 public:
  explicit TrainPage(QWidget* parent = nullptr);
  /// Cancels a running training and waits for the worker to stop.
  ~TrainPage() override;

  /// The Train action (Ctrl+T): starts training with the form's values; disabled while a
  /// run is going, the form is invalid or no dataset is chosen.
  QAction* trainAction() const { return trainAction_; }
  /// The Cancel action (Esc while running): stops the run; no forest is written.
  QAction* cancelAction() const { return cancelAction_; }
  /// The parameter form (its values() are the next run's parameters).
  TrainingForm* form() const { return form_; }
  /// True while a training run is going.
  bool running() const { return running_; }
  /// The presets offered (built-in and the user's).
  const TrainingPresets& presets() const;
  /// The live chart, and the levels it shows (this run's, or the last run's).
  TrainingChart* chart() const { return chart_; }
  const std::vector<LevelRecord>& levels() const { return levelLog_.levels(); }
  /// The summary shown after a run ("" before the first one finishes).
  QString summaryText() const;
  /// The message line (errors, refusals, cancellation); "" when there is none.
  QString messageText() const;

  /// The dataset folder (a dataset or a folder of them) the next run trains on.
  QString dataset() const;
  /// The folder the forest goes to.
  QString outputFolder() const;
  /// The device the next run uses: "cpu" or "cuda:N".
  QString device() const;

 public slots:
  /// The dataset the annotation just wrote: chosen when no dataset is chosen yet, and
  /// offered in the picker's list either way.
  void setSuggestedDataset(const QString& folder);
  /// Chooses the dataset folder (checked with io::DatasetReader::isDataset, itself or its
  /// subfolders; a folder that is neither is refused with a message).
  void setDataset(const QString& folder);
  void setOutputFolder(const QString& folder);
  /// Chooses "cpu" or "cuda:N" (one that is not listed is ignored, returns false).
  bool setDevice(const QString& device);
  /// Loads a preset by name: "fast", "standard" or a user preset's name; false if none.
  bool applyPreset(const QString& name);
  /// Reads presets from other folders (tests; a user preset folder of the user's choice).
  void setPresetFolders(const QString& builtInFolder, const QString& userFolder);
  /// Saves the form's values as the user preset `name`; false with a message when the
  /// name is not allowed, the form is invalid or writing fails.
  bool savePreset(const QString& name);
  /// Starts training (what trainAction() does); false with a message when it cannot.
  bool startTraining();
  /// Asks the run to stop (what cancelAction() does).
  void cancelTraining();

 signals:
  /// A forest was written to `folder` (the summary is shown); Detect can open it.
  void forestReady(const QString& folder);
  /// A run started.
  void trainingStarted();
  /// A run stopped: finished (forestReady came first), cancelled or failed.
  void trainingStopped(bool succeeded);
  /// Each progress report, as shown (for a status bar or a headless log).
  void progressed(const hf::session::TrainingProgress& progress);
  /// A run failed: the engine's error kind and message (also shown on the page).
  void failed(hf::ErrorKind kind, const QString& message);
  /// The run was cancelled; the output folder is as it was.
  void cancelled();

 private:
  // defined in TrainPage.cpp
  QWidget* buildPickers();
  QWidget* buildProgress();
  void updateActions();
  void showMessage(const QString& text, bool error);
  void onProgress(const session::TrainingProgress& progress);
  void showStageTimes(const StageTimes& stages);
  void onFinished(const session::TrainingSummary& summary, const QString& folder);
  void onFailed(hf::ErrorKind kind, const QString& message);
  void onCancelled();
  void stopped();
  void refreshPresets();
  void savePresetAsked();
  void browseDataset();
  void browseOutput();

  TrainingForm* form_ = nullptr;
  std::unique_ptr<TrainingPresets> presets_;
  TrainingLevelLog levelLog_;
  TrainingChart* chart_ = nullptr;
  QComboBox* presetBox_ = nullptr;
  QComboBox* datasetBox_ = nullptr;
  QLineEdit* outputEdit_ = nullptr;
  QComboBox* deviceBox_ = nullptr;
  QLabel* message_ = nullptr;
  QLabel* stageLine_ = nullptr;
  QLabel* etaLine_ = nullptr;
  QProgressBar* bar_ = nullptr;
  QTreeWidget* stages_ = nullptr;
  QLabel* summary_ = nullptr;
  QPushButton* trainButton_ = nullptr;
  QPushButton* cancelButton_ = nullptr;
  QAction* trainAction_ = nullptr;
  QAction* cancelAction_ = nullptr;
  QThread* thread_ = nullptr;
  TrainingWorker* worker_ = nullptr;
  bool running_ = false;
  QString runOutput_;  // the running job's output folder
  QString lastPreset_;
};

}  // namespace hf::ui
