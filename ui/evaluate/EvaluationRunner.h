#pragma once
// EvaluationRunner: runs one session::EvaluationJob at a time on its own worker QThread
// for the Evaluate page. start() returns at once; progress (coalesced: the newest one,
// never a queue of stale ones), the result, a cancellation or the engine's error arrive
// as signals on the GUI thread. cancel() asks the job to stop at its next frame.
//
//   EvaluationRunner runner;
//   connect(&runner, &EvaluationRunner::finished, page, &Page::show);
//   runner.start(request);
//   ... runner.cancel();

#include <QObject>
#include <QThread>
#include <memory>
#include <mutex>

#include "hf/core/Error.h"
#include "ui/evaluate/EvaluationTypes.h"

namespace hf::ui {

class EvaluationRunner : public QObject {
  Q_OBJECT

 public:
  explicit EvaluationRunner(QObject* parent = nullptr);
  /// Cancels a running job and waits for the worker thread to end.
  ~EvaluationRunner() override;

  /// Starts evaluating `request` on the worker; false (nothing started) while one runs.
  bool start(const EvaluationRequest& request);
  /// Asks the running job to stop; cancelled() follows. Nothing when none runs.
  void cancel();
  bool isRunning() const { return running_; }

 signals:
  void progressed(const hf::session::EvaluationProgress& progress);
  void finished(const hf::ui::EvaluationResultPtr& result);
  void cancelled();
  void failed(hf::ErrorKind kind, const QString& message);

 private:
  // The worker's side; runs on thread_. Each run carries its id, so a late signal of a
  // cancelled run never reaches a newer one.
  void runJob(quint64 id, EvaluationRequest request, std::shared_ptr<session::EvaluationJob> job);
  void postProgress(quint64 id, const session::EvaluationProgress& progress);
  void deliverProgress(quint64 id);
  void end(quint64 id);

  QThread thread_;
  QObject* worker_ = nullptr;  ///< lives on thread_; runJob is invoked on it
  std::shared_ptr<session::EvaluationJob> job_;  ///< GUI thread: the running job, for cancel()
  quint64 runId_ = 0;
  bool running_ = false;

  std::mutex progressMutex_;  ///< guards the two below, written by the worker
  session::EvaluationProgress latest_;
  bool progressPending_ = false;
};

}  // namespace hf::ui
