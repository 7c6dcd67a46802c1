#include "ui/evaluate/EvaluationRunner.h"

#include <QMetaObject>
#include <exception>

namespace hf::ui {

EvaluationRunner::EvaluationRunner(QObject* parent) : QObject(parent) {
  registerEvaluationTypes();
  thread_.setObjectName(QStringLiteral("evaluation"));
  worker_ = new QObject;
  worker_->moveToThread(&thread_);
  connect(&thread_, &QThread::finished, worker_, &QObject::deleteLater);
  thread_.start();
}

EvaluationRunner::~EvaluationRunner() {
  if (job_) job_->cancel();
  thread_.quit();
  thread_.wait();
}

bool EvaluationRunner::start(const EvaluationRequest& request) {
  if (running_) return false;
  session::EvaluationJobSettings settings;
  try {
    settings = jobSettingsOf(request);  // an unknown device is refused here, before any work
  } catch (const Error& e) {
    emit failed(e.kind(), QString::fromStdString(e.what()));
    return false;
  }
  job_ = std::make_shared<session::EvaluationJob>(std::move(settings));
  const quint64 id = ++runId_;
  running_ = true;
  {
    std::lock_guard lock(progressMutex_);
    progressPending_ = false;
  }
  // The job is shared: the worker runs it while this thread may cancel it.
  job_->onProgress([this, id](const session::EvaluationProgress& p) { postProgress(id, p); });
  QMetaObject::invokeMethod(worker_, [this, id, request, job = job_] { runJob(id, request, job); },
                            Qt::QueuedConnection);
  return true;
}

void EvaluationRunner::cancel() {
  if (job_) job_->cancel();
}

void EvaluationRunner::runJob(quint64 id, EvaluationRequest request, std::shared_ptr<session::EvaluationJob> job) {
  try {
    auto result = std::make_shared<EvaluationResult>();
    result->request = std::move(request);
    result->outcome = job->run();
    EvaluationResultPtr done = std::move(result);
    QMetaObject::invokeMethod(this, [this, id, done] {
      if (id != runId_) return;
      deliverProgress(id);
      end(id);
      emit finished(done);
    }, Qt::QueuedConnection);
  } catch (const Cancelled&) {
    QMetaObject::invokeMethod(this, [this, id] {
      if (id != runId_) return;
      end(id);
      emit cancelled();
    }, Qt::QueuedConnection);
  } catch (const Error& e) {
    const ErrorKind kind = e.kind();
    const QString message = QString::fromStdString(e.what());
    QMetaObject::invokeMethod(this, [this, id, kind, message] {
      if (id != runId_) return;
      end(id);
      emit failed(kind, message);
    }, Qt::QueuedConnection);
  } catch (const std::exception& e) {
    // Not an engine error (out of memory, a library's exception): still the user's to see.
    const QString message = QStringLiteral("unexpected error: %1").arg(QString::fromStdString(e.what()));
    QMetaObject::invokeMethod(this, [this, id, message] {
      if (id != runId_) return;
      end(id);
      emit failed(ErrorKind::BadInput, message);
    }, Qt::QueuedConnection);
  }
}

void EvaluationRunner::postProgress(quint64 id, const session::EvaluationProgress& progress) {
  {
    std::lock_guard lock(progressMutex_);
    latest_ = progress;
    if (progressPending_) return;  // one delivery is queued already; it will take this newest value
    progressPending_ = true;
  }
  QMetaObject::invokeMethod(this, [this, id] { deliverProgress(id); }, Qt::QueuedConnection);
}

void EvaluationRunner::deliverProgress(quint64 id) {
  session::EvaluationProgress p;
  {
    std::lock_guard lock(progressMutex_);
    if (!progressPending_) return;
    progressPending_ = false;
    p = latest_;
  }
  if (id == runId_ && running_) emit progressed(p);
}

void EvaluationRunner::end(quint64 id) {
  if (id != runId_) return;
  running_ = false;
  job_.reset();
}

}  // namespace hf::ui
