#include "ui/engine/EngineController.h"

#include "ui/engine/EngineWorker.h"

namespace hf::ui {

EngineController::EngineController(QObject* parent) : QObject(parent) {
  registerEngineTypes();
  registerReviewTypes();
  worker_ = new EngineWorker(gate_);
  worker_->moveToThread(&thread_);
  connect(&thread_, &QThread::finished, worker_, &QObject::deleteLater);
  connectCommands();
  connectResults();
  thread_.setObjectName(QStringLiteral("engine"));
  thread_.start();
}

EngineController::~EngineController() {
  worker_->interruptSource();
  thread_.quit();
  thread_.wait();
}

quint64 EngineController::render(const Pose& worldFromCamera, const Intrinsics& intrinsics) {
  const quint64 id = nextRenderId_++;
  emit commandRender(RenderRequest{worldFromCamera, intrinsics, id});
  return id;
}

void EngineController::connectCommands() {
  const auto queued = Qt::QueuedConnection;
  connect(this, &EngineController::commandOpen, worker_, &EngineWorker::open, queued);
  connect(this, &EngineController::commandClose, worker_, &EngineWorker::close, queued);
  connect(this, &EngineController::commandPlay, worker_, &EngineWorker::play, queued);
  connect(this, &EngineController::commandPause, worker_, &EngineWorker::pause, queued);
  connect(this, &EngineController::commandStep, worker_, &EngineWorker::step, queued);
  connect(this, &EngineController::commandSeek, worker_, &EngineWorker::seek, queued);
  connect(this, &EngineController::commandSpeed, worker_, &EngineWorker::setSpeed, queued);
  connect(this, &EngineController::commandReset, worker_, &EngineWorker::reset, queued);
  connect(this, &EngineController::commandSetBox, worker_, &EngineWorker::setBox, queued);
  connect(this, &EngineController::commandRemoveBox, worker_, &EngineWorker::removeBox, queued);
  connect(this, &EngineController::commandPlace, worker_, &EngineWorker::placeBoxAtClick, queued);
  connect(this, &EngineController::commandPlaceInView, worker_, &EngineWorker::placeInView, queued);
  connect(this, &EngineController::commandStartWriting, worker_, &EngineWorker::startWriting, queued);
  connect(this, &EngineController::commandStopWriting, worker_, &EngineWorker::stopWriting, queued);
  connect(this, &EngineController::commandRender, worker_, &EngineWorker::render, queued);
  connect(this, &EngineController::commandRewrite, worker_, &EngineWorker::rewriteFrames, queued);
  connect(this, &EngineController::commandCancelRewrite, worker_, &EngineWorker::cancelRewrite, queued);
  connect(this, &EngineController::commandRefine, worker_, &EngineWorker::refineBox, queued);
  connect(this, &EngineController::commandListWritten, worker_, &EngineWorker::listWrittenFrames, queued);
}

void EngineController::connectResults() {
  connect(worker_, &EngineWorker::opened, this, [this](const SourceInfo& info) {
    source_ = info;
    current_.reset();
    volume_.reset();
    stats_ = PlaybackStats{};
    emit opened(info);
  });
  connect(worker_, &EngineWorker::closed, this, [this] {
    source_.reset();
    current_.reset();
    volume_.reset();
    playing_ = false;
    emit closed();
  });
  connect(worker_, &EngineWorker::snapshotReady, this, [this](const SnapshotPtr& snapshot, const PlaybackStats& stats) {
    current_ = snapshot;
    stats_ = stats;
    writer_ = snapshot->writer;
    emit snapshotReady(snapshot, stats);
    // Every view has converted the frame in its slot: the worker may hand over the next.
    gate_->release();
  });
  connect(worker_, &EngineWorker::volumeChanged, this, [this](const VolumeInfo& volume) {
    volume_ = volume;
    emit volumeChanged(volume);
  });
  connect(worker_, &EngineWorker::rendered, this, &EngineController::rendered);
  connect(worker_, &EngineWorker::placed, this, &EngineController::placed);
  connect(worker_, &EngineWorker::placementFound, this, &EngineController::placementFound);
  connect(worker_, &EngineWorker::editApplied, this, &EngineController::editApplied);
  connect(worker_, &EngineWorker::playbackChanged, this, [this](bool playing) {
    playing_ = playing;
    emit playbackChanged(playing);
  });
  connect(worker_, &EngineWorker::playbackStopped, this, &EngineController::playbackStopped);
  connect(worker_, &EngineWorker::writerChanged, this, [this](const session::WriterStatus& status) {
    writer_ = status;
    emit writerChanged(status);
  });
  connect(worker_, &EngineWorker::failed, this, &EngineController::failed);
  connect(worker_, &EngineWorker::rewriteProgress, this, [this](const RewriteProgress& progress) {
    rewriting_ = true;
    emit rewriteProgress(progress);
  });
  connect(worker_, &EngineWorker::rewriteFinished, this, [this](qint64 done, qint64 total, bool cancelled) {
    rewriting_ = false;
    emit rewriteFinished(done, total, cancelled);
  });
  connect(worker_, &EngineWorker::refined, this, &EngineController::refined);
  connect(worker_, &EngineWorker::writtenFramesListed, this, &EngineController::writtenFramesListed);
}

}  // namespace hf::ui
