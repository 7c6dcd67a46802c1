#pragma once
// TrainingWorker: runs a session::TrainingJob on the thread it lives on (the Train
// page's worker QThread) and reports through queued signals: progress as plain
// TrainingProgress values, then exactly one of finished / cancelled / failed per run.
// Engine errors never escape. cancel() is the one call made from another thread.
//
// Progress inside a level (image batches while sampling) is thinned to one report every
// kProgressIntervalMs; a new tree, level or stage always goes through, so the chart
// misses no level and the GUI thread is not flooded.

#include <QObject>
#include <QString>
#include <memory>
#include <mutex>

#include "hf/core/Error.h"
#include "ui/train/TrainingTypes.h"

namespace hf::ui {

class TrainingWorker : public QObject {
  Q_OBJECT

 public:
  static constexpr int kProgressIntervalMs = 50;

  explicit TrainingWorker(QObject* parent = nullptr);
  ~TrainingWorker() override;

  /// Thread-safe, from the GUI thread: forgets an earlier cancel() before a new train().
  void arm();
  /// Thread-safe: stops the run at its next check (every level and image batch), or the
  /// next train() if none runs yet; the job leaves no forest.
  void cancel();

 public slots:
  /// Trains and writes the forest (blocks this worker's thread until done).
  void train(const hf::session::TrainingJobSettings& settings);

 signals:
  void progressed(const hf::session::TrainingProgress& progress);
  /// The job's stage timings so far, with each progress report (a stage counts once it ends).
  void stageTimesChanged(const hf::ui::StageTimes& stages);
  /// The forest is written to `folder`.
  void finished(const hf::session::TrainingSummary& summary, const QString& folder);
  /// The run stopped on cancel(); the output folder is as it was.
  void cancelled();
  void failed(hf::ErrorKind kind, const QString& message);

 private:
  std::mutex mutex_;  // guards job_ and cancelRequested_ against cancel()
  session::TrainingJob* job_ = nullptr;
  bool cancelRequested_ = false;
};

}  // namespace hf::ui
