#include "ui/detect/DetectionWorker.h"

#include <QDateTime>
#include <QTimer>
#include <algorithm>
#include <exception>

#include "hf/core/Device.h"
#include "hf/forest/ForestFile.h"
#include "hf/session/Sources.h"
#include "ui/engine/PlaybackClock.h"

namespace hf::ui {

namespace {

constexpr std::size_t kFrameRateWindow = 30;  // frames the rate is averaged over

}  // namespace

DetectionWorker::DetectionWorker(std::shared_ptr<FrameGate> gate, QObject* parent)
    : QObject(parent), gate_(std::move(gate)), timer_(new QTimer(this)) {
  timer_->setSingleShot(true);
  connect(timer_, &QTimer::timeout, this, &DetectionWorker::advance);
}

DetectionWorker::~DetectionWorker() { closeSession(); }

void DetectionWorker::interruptSource() {
  std::lock_guard<std::mutex> lock(sourceMutex_);
  if (source_) source_->interrupt();
}

template <class Work>
void DetectionWorker::guarded(Work&& work) {
  try {
    work();
  } catch (const Error& e) {
    if (playing_) stopPlayback(false);
    emit failed(e.kind(), QString::fromStdString(e.what()));
  } catch (const std::exception& e) {
    // Not an engine error (out of memory, a library's exception): still the user's to see.
    if (playing_) stopPlayback(false);
    emit failed(ErrorKind::BadInput, QStringLiteral("unexpected error: %1").arg(QString::fromStdString(e.what())));
  }
}

bool DetectionWorker::requireSession(const char* what) {
  if (session_) return true;
  emit failed(ErrorKind::BadInput,
              QStringLiteral("cannot %1: no forest and source are open for detection").arg(QLatin1String(what)));
  return false;
}

void DetectionWorker::open(const DetectOpenRequest& request) {
  if (session_) {
    if (playing_) stopPlayback(false);
    closeSession();
    emit closed();
  }
  guarded([&] {
    HF_REQUIRE(!request.forest.isEmpty(), "cannot detect: no forest is chosen (a folder of tree-*.json.gz)");
    HF_REQUIRE(!request.location.isEmpty(), "cannot detect: no source is chosen");
    std::vector<forest::Tree> trees = forest::readForest({request.forest.toStdString()});
    const Device device = Device::parse(request.device.toStdString());
    session::SourceOptions sourceOptions;
    sourceOptions.frames = request.presetFrames;
    sourceOptions.width = request.presetWidth;
    sourceOptions.height = request.presetHeight;
    std::unique_ptr<io::FrameSource> source = session::openSource(request.location.toStdString(), sourceOptions);
    io::FrameSource* raw = source.get();

    DetectionInfo info;
    info.forest = request.forest;
    info.trees = int(trees.size());
    for (const forest::Tree& tree : trees) {
      info.classCount = std::max(info.classCount, tree.classCount);
      info.trainedDepth = std::max(info.trainedDepth, tree.depth());
    }
    info.location = QString::fromStdString(raw->location());
    info.kind = QString::fromStdString(io::toString(raw->kind()));
    info.frameCount = raw->frameCount();
    info.device = QString::fromStdString(device.toString());
    info.request = request;

    session::DetectionSessionOptions options;
    options.maxFrames = request.maxFrames;
    options.stageTimes = true;  // the panel shows them; the cost is a device wait per stage
    options.projections = projections_;
    if (!request.boxesDataset.isEmpty())
      options.detector.classBoxSizes = detect::classBoxSizesFromDataset(request.boxesDataset.toStdString());
    session_ = std::make_unique<session::DetectionSession>(std::move(source), std::move(trees), device, options);
    {
      std::lock_guard<std::mutex> lock(sourceMutex_);
      source_ = raw;
    }
    info.options = session_->detectorOptions();
    info.depth = session_->detector().depth();
    info.treeUploads = session_->detector().treeUploads();
    info_ = info;
    stats_ = PlaybackStats{};
    stepTimesMs_.clear();
    lastTimestamp_.reset();
    lastFrameIndex_.reset();
    emit opened(info);
  });
}

void DetectionWorker::close() {
  if (playing_) stopPlayback(false);
  closeSession();
  emit closed();
}

void DetectionWorker::closeSession() {
  playing_ = false;
  if (timer_) timer_->stop();
  {
    std::lock_guard<std::mutex> lock(sourceMutex_);
    source_ = nullptr;
  }
  undelivered_.reset();
  session_.reset();
}

void DetectionWorker::play(qint64 frames) {
  if (!requireSession("play")) return;
  playLimit_ = frames;
  played_ = 0;
  if (!playing_) {
    playing_ = true;
    stats_.playing = true;
    emit playbackChanged(true);
  }
  timer_->start(0);
}

void DetectionWorker::pause() {
  if (playing_) stopPlayback(false);
}

void DetectionWorker::stopPlayback(bool atEnd) {
  playing_ = false;
  stats_.playing = false;
  timer_->stop();
  if (undelivered_) {
    DetectionFramePtr last = std::move(undelivered_);
    gate_->force();
    emit frameReady(last, stats_);
  }
  emit playbackChanged(false);
  emit playbackStopped(played_, atEnd);
}

void DetectionWorker::advance() {
  if (!playing_ || !session_) return;
  bool more = false;
  guarded([&] { more = stepOnce(false); });
  if (!playing_) return;  // an error stopped playback
  if (!more) {
    stopPlayback(true);
    return;
  }
  ++played_;
  if (playLimit_ > 0 && played_ >= playLimit_) {
    stopPlayback(false);
    return;
  }
  timer_->start(nextWaitMs_);
}

bool DetectionWorker::stepOnce(bool show) {
  std::optional<session::DetectionSnapshot> snapshot = session_->step();
  if (!snapshot) return false;
  const std::int64_t nowMs = QDateTime::currentMSecsSinceEpoch();
  stepTimesMs_.push_back(nowMs);
  while (stepTimesMs_.size() > kFrameRateWindow) stepTimesMs_.pop_front();
  const double span = double(stepTimesMs_.back() - stepTimesMs_.front()) / 1000.0;
  stats_.framesPerSecond = span > 0.0 ? double(stepTimesMs_.size() - 1) / span : 0.0;
  ++stats_.stepped;

  auto frame = std::make_shared<DetectionFrame>();
  frame->depth = std::move(snapshot->depthImage);  // the mask view's; not kept twice
  if (cells_.on) {
    frame->cells = session_->detector().houghCellsAbove(cells_.threshold, std::size_t(std::max(0, cells_.maxCells)),
                                                        &frame->cellsAbove);
    frame->cellThreshold = cells_.threshold;
  }
  const double timestamp = snapshot->timestamp;
  lastFrameIndex_ = snapshot->frameIndex;
  frame->snapshot = std::move(*snapshot);
  publish(std::move(frame), show);

  // Pace recordings at their own rate times the speed (live sources pace themselves).
  nextWaitMs_ = lastTimestamp_ ? playbackIntervalMs(*lastTimestamp_, timestamp, speed_) : 0;
  lastTimestamp_ = timestamp;
  return true;
}

void DetectionWorker::publish(DetectionFramePtr frame, bool force) {
  if (force) {
    gate_->force();
  } else if (!gate_->tryAcquire()) {
    ++stats_.dropped;
    undelivered_ = std::move(frame);
    return;
  }
  undelivered_.reset();
  emit frameReady(frame, stats_);
}

void DetectionWorker::step() {
  if (!requireSession("step")) return;
  if (playing_) stopPlayback(false);
  guarded([&] {
    if (!stepOnce(true)) emit playbackStopped(0, true);
  });
}

void DetectionWorker::seek(qint64 frame) {
  if (!requireSession("seek")) return;
  guarded([&] {
    session_->seek(frame);
    lastTimestamp_.reset();
    if (!playing_ && !stepOnce(true)) emit playbackStopped(0, true);
  });
}

void DetectionWorker::setSpeed(double speed) { speed_ = speed; }

void DetectionWorker::optionsApplied() {
  info_.options = session_->detectorOptions();
  info_.depth = session_->detector().depth();
  info_.treeUploads = session_->detector().treeUploads();
  emit optionsChanged(info_);
  scheduleRefresh();
}

void DetectionWorker::scheduleRefresh() {
  // Paused on a recording: detect the shown frame again, so a slider shows its effect at
  // once. Changes that pile up (a slider dragged) are merged into one refresh.
  if (refreshScheduled_ || playing_ || !session_ || !lastFrameIndex_ || !info_.frameCount) return;
  refreshScheduled_ = true;
  QMetaObject::invokeMethod(this, &DetectionWorker::refresh, Qt::QueuedConnection);
}

void DetectionWorker::refresh() {
  refreshScheduled_ = false;
  if (playing_ || !session_ || !lastFrameIndex_) return;
  guarded([&] {
    session_->seek(*lastFrameIndex_);
    lastTimestamp_.reset();
    stepOnce(true);
  });
}

void DetectionWorker::setThreshold(float threshold) {
  if (!requireSession("set the threshold")) return;
  guarded([&] {
    session_->setThreshold(threshold);
    optionsApplied();
  });
}

void DetectionWorker::setDepth(int depth) {
  if (!requireSession("set the tree depth")) return;
  guarded([&] {
    session_->setDepth(depth);
    optionsApplied();
  });
}

void DetectionWorker::setStride(int stride) {
  if (!requireSession("set the stride")) return;
  guarded([&] {
    session_->setStride(stride);
    optionsApplied();
  });
}

void DetectionWorker::setOrientation(const OrientationChoice& choice) {
  if (!requireSession("set the orientation estimate")) return;
  guarded([&] {
    session_->setOrientationMode(choice.mode, choice.kernelDegrees);
    optionsApplied();
  });
}

void DetectionWorker::setProjections(bool on) {
  const bool changed = on != projections_;
  projections_ = on;
  if (session_) session_->setProjections(on);
  if (changed && on) scheduleRefresh();
}

void DetectionWorker::setCells(const HoughCellRequest& request) {
  const bool changed = request.on != cells_.on || request.threshold != cells_.threshold;
  cells_ = request;
  if (changed && request.on) scheduleRefresh();
}

}  // namespace hf::ui
