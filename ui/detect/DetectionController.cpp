#include "ui/detect/DetectionController.h"

#include "ui/detect/DetectionWorker.h"

namespace hf::ui {

DetectionController::DetectionController(QObject* parent) : QObject(parent) {
  registerDetectionTypes();
  worker_ = new DetectionWorker(gate_);
  worker_->moveToThread(&thread_);
  connect(&thread_, &QThread::finished, worker_, &QObject::deleteLater);

  const auto queued = Qt::QueuedConnection;
  connect(this, &DetectionController::commandOpen, worker_, &DetectionWorker::open, queued);
  connect(this, &DetectionController::commandClose, worker_, &DetectionWorker::close, queued);
  connect(this, &DetectionController::commandPlay, worker_, &DetectionWorker::play, queued);
  connect(this, &DetectionController::commandPause, worker_, &DetectionWorker::pause, queued);
  connect(this, &DetectionController::commandStep, worker_, &DetectionWorker::step, queued);
  connect(this, &DetectionController::commandSeek, worker_, &DetectionWorker::seek, queued);
  connect(this, &DetectionController::commandSpeed, worker_, &DetectionWorker::setSpeed, queued);
  connect(this, &DetectionController::commandThreshold, worker_, &DetectionWorker::setThreshold, queued);
  connect(this, &DetectionController::commandDepth, worker_, &DetectionWorker::setDepth, queued);
  connect(this, &DetectionController::commandStride, worker_, &DetectionWorker::setStride, queued);
  connect(this, &DetectionController::commandOrientation, worker_, &DetectionWorker::setOrientation, queued);
  connect(this, &DetectionController::commandProjections, worker_, &DetectionWorker::setProjections, queued);
  connect(this, &DetectionController::commandCells, worker_, &DetectionWorker::setCells, queued);

  connect(worker_, &DetectionWorker::opened, this, [this](const DetectionInfo& info) {
    info_ = info;
    current_.reset();
    stats_ = PlaybackStats{};
    emit opened(info);
  });
  connect(worker_, &DetectionWorker::closed, this, [this] {
    info_.reset();
    current_.reset();
    playing_ = false;
    emit closed();
  });
  connect(worker_, &DetectionWorker::frameReady, this,
          [this](const DetectionFramePtr& frame, const PlaybackStats& stats) {
            current_ = frame;
            stats_ = stats;
            emit frameReady(frame, stats);
            // Every view has converted the frame in its slot: the worker may hand over the next.
            gate_->release();
          });
  connect(worker_, &DetectionWorker::optionsChanged, this, [this](const DetectionInfo& info) {
    info_ = info;
    emit optionsChanged(info);
  });
  connect(worker_, &DetectionWorker::playbackChanged, this, [this](bool playing) {
    playing_ = playing;
    emit playbackChanged(playing);
  });
  connect(worker_, &DetectionWorker::playbackStopped, this, &DetectionController::playbackStopped);
  connect(worker_, &DetectionWorker::failed, this, &DetectionController::failed);

  thread_.setObjectName(QStringLiteral("detection"));
  thread_.start();
}

DetectionController::~DetectionController() {
  worker_->interruptSource();
  thread_.quit();
  thread_.wait();
}

}  // namespace hf::ui
