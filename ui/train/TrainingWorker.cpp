#include "ui/train/TrainingWorker.h"

#include <QElapsedTimer>
#include <exception>

namespace hf::ui {

TrainingWorker::TrainingWorker(QObject* parent) : QObject(parent) { registerTrainingTypes(); }

TrainingWorker::~TrainingWorker() = default;

void TrainingWorker::arm() {
  std::lock_guard<std::mutex> lock(mutex_);
  cancelRequested_ = false;
}

void TrainingWorker::cancel() {
  std::lock_guard<std::mutex> lock(mutex_);
  cancelRequested_ = true;
  if (job_) job_->cancel();
}

void TrainingWorker::train(const session::TrainingJobSettings& settings) {
  const QString folder = QString::fromStdString(settings.outputFolder.string());
  try {
    session::TrainingJob job(settings);
    QElapsedTimer sinceReport;
    session::TrainingProgress last;
    bool reported = false;
    job.onProgress([&](const session::TrainingProgress& p) {
      const bool news = !reported || p.tree != last.tree || p.level != last.level || p.stage != last.stage;
      if (!news && sinceReport.isValid() && sinceReport.elapsed() < kProgressIntervalMs) return;
      sinceReport.start();
      last = p;
      reported = true;
      emit progressed(p);
      emit stageTimesChanged(job.timings().stages());  // StageTimings is thread-safe; this is its thread anyway
    });
    {
      std::lock_guard<std::mutex> lock(mutex_);
      job_ = &job;
      if (cancelRequested_) job.cancel();
    }
    struct Detach {  // the job dies with this scope; cancel() must not reach it after
      TrainingWorker* self;
      ~Detach() {
        std::lock_guard<std::mutex> lock(self->mutex_);
        self->job_ = nullptr;
      }
    } detach{this};
    const session::TrainingSummary summary = job.run();
    emit finished(summary, folder);
  } catch (const Cancelled&) {
    emit cancelled();
  } catch (const Error& e) {
    if (e.kind() == ErrorKind::Cancelled)
      emit cancelled();
    else
      emit failed(e.kind(), QString::fromStdString(e.what()));
  } catch (const std::exception& e) {
    // Not an engine error (out of memory, a library's exception): still the user's to see.
    emit failed(ErrorKind::BadInput, QStringLiteral("unexpected error: %1").arg(QString::fromStdString(e.what())));
  }
}

}  // namespace hf::ui
