#include "ui/engine/EngineWorker.h"

#include <QDateTime>
#include <QTimer>
#include <cmath>
#include <exception>

#include "hf/annotate/AnnotationProject.h"
#include "hf/annotate/Placement.h"
#include "hf/core/Device.h"
#include "ui/engine/PlaybackClock.h"
#include "ui/engine/SourceOpening.h"

namespace hf::ui {

namespace {

constexpr std::size_t kFrameRateWindow = 30;  // frames the rate is averaged over

}  // namespace

EngineWorker::EngineWorker(std::shared_ptr<FrameGate> gate, QObject* parent)
    : QObject(parent), gate_(std::move(gate)), timer_(new QTimer(this)) {
  timer_->setSingleShot(true);
  connect(timer_, &QTimer::timeout, this, &EngineWorker::advance);
}

EngineWorker::~EngineWorker() { closeSession(); }

void EngineWorker::interruptSource() {
  std::lock_guard<std::mutex> lock(sourceMutex_);
  if (source_) source_->interrupt();
}

template <class Work>
void EngineWorker::guarded(Work&& work) {
  try {
    work();
  } catch (const Error& e) {
    if (playing_) stopPlayback(false);
    emit failed(e.kind(), QString::fromStdString(e.what()));
    if (session_) emit writerChanged(session_->writerStatus());  // a writing error stops writing
  } catch (const std::exception& e) {
    // Not an engine error (out of memory, a library's exception): still the user's to see.
    if (playing_) stopPlayback(false);
    emit failed(ErrorKind::BadInput, QStringLiteral("unexpected error: %1").arg(QString::fromStdString(e.what())));
  }
}

bool EngineWorker::requireSession(const char* what) {
  if (session_) return true;
  emit failed(ErrorKind::BadInput, QStringLiteral("cannot %1: no source is open").arg(QLatin1String(what)));
  return false;
}

void EngineWorker::open(const OpenRequest& request) {
  if (session_) {
    if (playing_) stopPlayback(false);
    guarded([&] {
      if (session_->writerStatus().active) emit writerChanged(session_->stopWriting());
    });
    closeSession();
    emit closed();
  }
  guarded([&] {
    annotate::AnnotationProject project = projectForRequest(request);
    const Device device = Device::parse(request.device.toStdString());
    std::unique_ptr<io::FrameSource> source =
        openSourceAt(project.source, PresetSize{request.presetFrames, request.presetWidth, request.presetHeight});
    io::FrameSource* raw = source.get();
    SourceInfo info;
    info.location = QString::fromStdString(raw->location());
    info.kind = QString::fromStdString(io::toString(raw->kind()));
    info.frameCount = raw->frameCount();
    info.intrinsics = project.intrinsics.value_or(raw->intrinsics());
    info.projectIntrinsics = project.intrinsics.has_value();
    info.hasGroundTruth = raw->hasGroundTruth();
    info.groundTruthPoses = project.useGroundTruthPoses;
    info.device = QString::fromStdString(device.toString());
    info.deviceDescription = QString::fromStdString(device.describe());
    info.request = request;

    session::AnnotationSessionOptions options;
    options.modelParts = fusion::ModelViewPart::Depth;
    options.maxFrames = request.maxFrames;
    // Boxes placed while playing must find the volume where the first frame put it.
    options.fitVolumeToBoxes = !project.edits.empty();
    session_ = std::make_unique<session::AnnotationSession>(std::move(source), std::move(project), device, options);
    {
      std::lock_guard<std::mutex> lock(sourceMutex_);
      source_ = raw;
    }
    stats_ = PlaybackStats{};
    stepTimesMs_.clear();
    lastTimestamp_.reset();
    volume_.reset();
    projectIntrinsics_ = info.projectIntrinsics ? std::optional<Intrinsics>(info.intrinsics) : std::nullopt;
    emit opened(info);
    emit writerChanged(session_->writerStatus());
  });
}

void EngineWorker::close() {
  guarded([&] {
    if (playing_) stopPlayback(false);
    if (session_ && session_->writerStatus().active) emit writerChanged(session_->stopWriting());
  });
  closeSession();
  emit closed();
}

void EngineWorker::closeSession() {
  if (rewriting_) {  // closing ends it; there is no frame left to show
    rewriting_ = false;
    rewriteQueue_.clear();
    emit rewriteFinished(rewriteDone_, rewriteTotal_, true);
  }
  playing_ = false;
  if (timer_) timer_->stop();
  {
    std::lock_guard<std::mutex> lock(sourceMutex_);
    source_ = nullptr;
  }
  undelivered_.reset();
  pendingRender_.reset();
  session_.reset();
}

void EngineWorker::play(qint64 frames) {
  if (!requireSession("play")) return;
  if (rewriting_) {
    emit failed(ErrorKind::BadInput, QStringLiteral("cannot play while frames are being re-written: cancel it first"));
    return;
  }
  playLimit_ = frames;
  played_ = 0;
  if (!playing_) {
    playing_ = true;
    stats_.playing = true;
    emit playbackChanged(true);
  }
  timer_->start(0);
}

void EngineWorker::pause() {
  if (playing_) stopPlayback(false);
}

void EngineWorker::stopPlayback(bool atEnd) {
  playing_ = false;
  stats_.playing = false;
  timer_->stop();
  if (undelivered_) {
    SnapshotPtr last = std::move(undelivered_);
    gate_->force();
    emit snapshotReady(last, stats_);
  }
  emit playbackChanged(false);
  emit playbackStopped(played_, atEnd);
}

void EngineWorker::advance() {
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
  const session::AnnotationSnapshot& now = *session_->current();
  const int wait = lastTimestamp_ ? playbackIntervalMs(*lastTimestamp_, now.timestamp, speed_) : 0;
  lastTimestamp_ = now.timestamp;
  timer_->start(wait);
}

bool EngineWorker::stepOnce(bool show) {
  std::optional<session::AnnotationSnapshot> snapshot = session_->step();
  if (!snapshot) return false;
  const std::int64_t nowMs = QDateTime::currentMSecsSinceEpoch();
  stepTimesMs_.push_back(nowMs);
  while (stepTimesMs_.size() > kFrameRateWindow) stepTimesMs_.pop_front();
  const double span = double(stepTimesMs_.back() - stepTimesMs_.front()) / 1000.0;
  stats_.framesPerSecond = span > 0.0 ? double(stepTimesMs_.size() - 1) / span : 0.0;
  ++stats_.stepped;
  if (projectIntrinsics_) {
    // Say so when the session annotates with other intrinsics than the project asks for:
    // a silent wrong camera is the commonest failure of such tools.
    const Intrinsics asked = *projectIntrinsics_;
    projectIntrinsics_.reset();
    if (!(snapshot->intrinsics == asked))
      emit failed(ErrorKind::BadInput,
                  QStringLiteral("the session annotates with the intrinsics %1, not the project's %2")
                      .arg(QString::fromStdString(snapshot->intrinsics.toString()),
                           QString::fromStdString(asked.toString())));
  }
  publish(*snapshot, show);
  publishVolume();
  return true;
}

void EngineWorker::publish(const session::AnnotationSnapshot& snapshot, bool force) {
  auto shared = std::make_shared<const session::AnnotationSnapshot>(snapshot);
  if (force) {
    gate_->force();
  } else if (!gate_->tryAcquire()) {
    ++stats_.dropped;
    undelivered_ = std::move(shared);
    return;
  }
  undelivered_.reset();
  emit snapshotReady(shared, stats_);
}

void EngineWorker::publishVolume() {
  const VolumeInfo volume{session_->volumePose(), session_->volumeSize()};
  if (volume_ && volume_->size == volume.size && volume_->worldFromVolume.isApprox(volume.worldFromVolume)) return;
  volume_ = volume;
  emit volumeChanged(volume);
}

void EngineWorker::step() {
  if (!requireSession("step")) return;
  if (playing_) stopPlayback(false);
  guarded([&] {
    if (!stepOnce(true)) emit playbackStopped(0, true);
  });
}

void EngineWorker::seek(qint64 frame) {
  if (!requireSession("seek")) return;
  guarded([&] {
    session_->seek(frame);
    lastTimestamp_.reset();
    if (!playing_ && !stepOnce(true)) emit playbackStopped(0, true);
  });
}

void EngineWorker::setSpeed(double speed) { speed_ = speed; }

void EngineWorker::reset() {
  if (!requireSession("reset")) return;
  guarded([&] {
    session_->reset();
    volume_.reset();
    if (!playing_ && !stepOnce(true)) emit playbackStopped(0, true);
  });
}

void EngineWorker::setBox(const annotate::WorldBox& box) {
  if (requireSession("set a box")) {
    guarded([&] {
      if (auto snapshot = session_->setBox(box)) publish(*snapshot, true);
    });
  }
  emit editApplied();
}

void EngineWorker::removeBox(int id) {
  if (requireSession("remove a box")) {
    guarded([&] {
      if (auto snapshot = session_->removeBox(id)) publish(*snapshot, true);
    });
  }
  emit editApplied();
}

void EngineWorker::placeInView(const PlaceInViewRequest& request) {
  if (!requireSession("place a box")) return;
  guarded([&] {
    HF_REQUIRE(session_->current().has_value(), "cannot place a box: no frame has been processed yet");
    // Fitted to the clicked object (its footprint, height and heading, front to the
    // camera); the user adjusts it before pressing r.
    emit placementFound(session_->proposeBoxInView(request.worldFromCamera, request.intrinsics,
                                                   int(std::lround(request.u)), int(std::lround(request.v)),
                                                   request.classId, std::nullopt, request.id));
  });
}

void EngineWorker::placeBoxAtClick(const PlaceRequest& request) {
  if (!requireSession("place a box")) return;
  guarded([&] {
    const annotate::PlacementResult placement =
        session_->placeBoxAtClick(request.u, request.v, request.classId,
                                  Eigen::Vector3f(request.sizeX, request.sizeY, request.sizeZ), request.id);
    emit placed(placement);
    if (const auto& current = session_->current()) publish(*current, true);
  });
}

void EngineWorker::startWriting(const QString& folder) {
  if (!requireSession("write training data")) return;
  guarded([&] {
    session_->startWriting(folder.toStdString());
    emit writerChanged(session_->writerStatus());
  });
}

void EngineWorker::stopWriting() {
  if (!requireSession("stop writing")) return;
  guarded([&] {
    if (session_->writerStatus().active) emit writerChanged(session_->stopWriting());
  });
}

void EngineWorker::render(const RenderRequest& request) {
  pendingRender_ = request;
  if (renderScheduled_) return;
  renderScheduled_ = true;
  QMetaObject::invokeMethod(this, &EngineWorker::renderNewest, Qt::QueuedConnection);
}

void EngineWorker::renderNewest() {
  renderScheduled_ = false;
  if (!pendingRender_) return;
  const RenderRequest request = *pendingRender_;
  pendingRender_.reset();
  RenderPtr images;  // stays null without a model (before the first frame) or on an error
  if (session_ && session_->current()) {
    guarded([&] {
      images =
          std::make_shared<const fusion::RaycastImages>(session_->render(request.worldFromCamera, request.intrinsics));
    });
  }
  // Always answered, so a view waiting for its request never waits forever.
  emit rendered(images, request.id);
}

void EngineWorker::rewriteFrames(const RewriteRequest& request) {
  if (!requireSession("re-write frames")) return;
  if (rewriting_) {
    emit failed(ErrorKind::BadInput, QStringLiteral("frames are already being re-written"));
    return;
  }
  if (playing_) stopPlayback(false);
  bool ok = false;
  guarded([&] {
    for (const annotate::WorldBox& box : request.boxes) session_->setBoxFrom(request.fromFrame, box);
    ok = true;
  });
  if (!ok) {
    emit rewriteFinished(0, 0, true);
    return;
  }
  if (request.frames.isEmpty()) {  // every frame written so far
    const std::vector<std::int64_t> all = session_->writtenFrames();
    rewriteQueue_.assign(all.begin(), all.end());
  } else {
    rewriteQueue_.assign(request.frames.begin(), request.frames.end());
  }
  rewriteDone_ = 0;
  rewriteTotal_ = qint64(rewriteQueue_.size());
  rewriting_ = true;
  emit rewriteProgress(RewriteProgress{0, rewriteTotal_, -1});
  QMetaObject::invokeMethod(this, &EngineWorker::rewriteNext, Qt::QueuedConnection);
}

void EngineWorker::rewriteNext() {
  if (!rewriting_) return;
  if (rewriteQueue_.empty()) {
    finishRewrite(false);
    return;
  }
  const std::int64_t frame = rewriteQueue_.front();
  rewriteQueue_.pop_front();
  bool ok = false;
  guarded([&] {
    session_->rewrite(std::vector<std::int64_t>{frame});
    ok = true;
  });
  if (!ok) {  // the error came as failed(); the frames done stay written
    finishRewrite(true);
    return;
  }
  ++rewriteDone_;
  emit rewriteProgress(RewriteProgress{rewriteDone_, rewriteTotal_, frame});
  emit writerChanged(session_->writerStatus());
  // Queued, not looped: a cancel (or any command) sent meanwhile runs before the next frame.
  QMetaObject::invokeMethod(this, &EngineWorker::rewriteNext, Qt::QueuedConnection);
}

void EngineWorker::cancelRewrite() {
  if (rewriting_) finishRewrite(true);
}

void EngineWorker::finishRewrite(bool cancelled) {
  rewriting_ = false;
  rewriteQueue_.clear();
  emit rewriteFinished(rewriteDone_, rewriteTotal_, cancelled);
  // The edited boxes now hold at the current frame too: show it with them.
  if (session_ && session_->current()) publish(*session_->current(), true);
}

void EngineWorker::listWrittenFrames() {
  if (!session_) return;
  QList<qint64> frames;
  for (std::int64_t frame : session_->writtenFrames()) frames << frame;
  emit writtenFramesListed(frames);
}

void EngineWorker::refineBox(const annotate::WorldBox& box) {
  if (!requireSession("refine a box")) return;
  guarded([&] {
    HF_REQUIRE(session_->current().has_value(), "cannot refine a box: no frame has been processed yet");
    emit refined(RefineOutcome{box, session_->refineBox(box)});
  });
}

}  // namespace hf::ui
