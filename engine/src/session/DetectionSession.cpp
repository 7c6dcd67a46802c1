#include "hf/session/DetectionSession.h"

#include <algorithm>
#include <cstdio>
#include <string>
#include <utility>

#include "hf/core/Error.h"
#include "hf/detect/Overlay.h"
#include "hf/io/Png.h"

namespace hf::session {

struct DetectionSession::State {
  std::unique_ptr<io::FrameSource> source;
  detect::Detector detector;
  DetectionSessionOptions options;
  Intrinsics intrinsics;
  StageTimings timings;
  std::int64_t frames = 0;
  bool interrupted = false;

  State(std::unique_ptr<io::FrameSource> s, std::vector<forest::Tree> trees, const Device& device,
        const DetectionSessionOptions& o)
      : source(std::move(s)), detector(std::move(trees), o.detector, device), options(o) {}

  /// The next frame: retries a live source's timeouts; nullopt at the end or when interrupted.
  std::optional<io::Frame> read() {
    for (;;) {
      io::FrameRead r = source->read(options.readTimeout);
      switch (r.status) {
        case io::ReadStatus::Frame: return std::move(r.frame);
        case io::ReadStatus::End: return std::nullopt;
        case io::ReadStatus::Interrupted: interrupted = true; return std::nullopt;
        case io::ReadStatus::Timeout: continue;
      }
    }
  }
};

DetectionSession::DetectionSession(std::unique_ptr<io::FrameSource> source, std::vector<forest::Tree> trees,
                                   const Device& device, const DetectionSessionOptions& options) {
  HF_REQUIRE(source != nullptr, "detection session: no frame source given");
  HF_REQUIRE(options.maxFrames >= 0, "detection session: maxFrames must be >= 0");
  state_ = std::make_unique<State>(std::move(source), std::move(trees), device, options);
  state_->intrinsics = state_->source->intrinsics();
}

DetectionSession::~DetectionSession() = default;

std::optional<DetectionSnapshot> DetectionSession::step() {
  State& s = *state_;
  if (s.options.maxFrames > 0 && s.frames >= s.options.maxFrames) return std::nullopt;
  StageTimings frameTimings;
  StageTimings* const timings = s.options.stageTimes ? &frameTimings : nullptr;
  std::optional<io::Frame> frame;
  {
    ScopedTimer timer(timings, "reading");
    frame = s.read();
  }
  if (!frame) {
    for (const StageTiming& stage : frameTimings.stages()) s.timings.add(stage.name, stage.totalSeconds);
    return std::nullopt;
  }

  DetectionSnapshot snapshot;
  ScopedTimer all(nullptr, "");
  snapshot.found = s.detector.detect(frame->color, frame->depth, s.intrinsics, timings);
  snapshot.detectSeconds = all.elapsedSeconds();
  snapshot.found.frameIndex = frame->index;
  snapshot.frameIndex = frame->index;
  snapshot.frameCount = s.source->frameCount();
  snapshot.timestamp = frame->timestamp;
  snapshot.color = std::move(frame->color);
  snapshot.depthImage = std::move(frame->depth);
  snapshot.intrinsics = s.intrinsics;
  snapshot.depth = s.detector.depth();
  snapshot.stride = s.detector.options().stride;
  snapshot.threshold = s.detector.options().meanShift.threshold;
  if (s.options.projections) {
    snapshot.houghAlongZ = s.detector.houghProjection(detect::HoughView::AlongZ);
    snapshot.houghAlongY = s.detector.houghProjection(detect::HoughView::AlongY);
  }
  snapshot.stageTimes = frameTimings.stages();
  for (const StageTiming& stage : snapshot.stageTimes) s.timings.add(stage.name, stage.totalSeconds);
  ++s.frames;
  return snapshot;
}

void DetectionSession::seek(std::int64_t frame) {
  HF_REQUIRE(frame >= 0, "detection session: cannot seek to frame " + std::to_string(frame));
  state_->source->seek(frame);
}

std::int64_t DetectionSession::framesDetected() const { return state_->frames; }

std::optional<std::int64_t> DetectionSession::framesToGo() const {
  const State& s = *state_;
  std::optional<std::int64_t> left = s.source->frameCount();
  if (left) *left = std::max<std::int64_t>(0, *left - s.source->position());
  if (s.options.maxFrames > 0) {
    const std::int64_t allowed = std::max<std::int64_t>(0, s.options.maxFrames - s.frames);
    left = left ? std::min(*left, allowed) : allowed;
  }
  return left;
}
bool DetectionSession::interrupted() const { return state_->interrupted; }

void DetectionSession::setThreshold(float threshold) {
  detect::DetectorOptions o = state_->detector.options();
  o.meanShift.threshold = threshold;
  setDetectorOptions(o);
}

void DetectionSession::setDepth(int depth) {
  detect::DetectorOptions o = state_->detector.options();
  o.depth = depth;
  setDetectorOptions(o);
}

void DetectionSession::setStride(int stride) {
  detect::DetectorOptions o = state_->detector.options();
  o.stride = stride;
  setDetectorOptions(o);
}

void DetectionSession::setOrientationMode(OrientationMode mode, float kernelDegrees) {
  detect::DetectorOptions o = state_->detector.options();
  o.refineOrientation = mode == OrientationMode::Refined;
  o.orientationKernelDegrees = kernelDegrees;
  setDetectorOptions(o);
}

void DetectionSession::setDetectorOptions(const detect::DetectorOptions& options) {
  state_->detector.setOptions(options);
  state_->options.detector = options;
}

void DetectionSession::setProjections(bool on) { state_->options.projections = on; }
const detect::DetectorOptions& DetectionSession::detectorOptions() const { return state_->detector.options(); }
const DetectionSessionOptions& DetectionSession::options() const { return state_->options; }

detect::Detector& DetectionSession::detector() { return state_->detector; }
const detect::Detector& DetectionSession::detector() const { return state_->detector; }
io::FrameSource& DetectionSession::source() { return *state_->source; }
const io::FrameSource& DetectionSession::source() const { return *state_->source; }
const Device& DetectionSession::device() const { return state_->detector.device(); }
StageTimings& DetectionSession::timings() { return state_->timings; }

namespace {

std::string frameName(const char* prefix, std::int64_t index) {
  char name[64];
  std::snprintf(name, sizeof(name), "%s-%06lld.png", prefix, static_cast<long long>(index));
  return name;
}

}  // namespace

void writeDetectionImages(const std::filesystem::path& folder, const DetectionSnapshot& snapshot) {
  HF_REQUIRE(snapshot.houghAlongZ && snapshot.houghAlongY,
             "detection images of frame " + std::to_string(snapshot.frameIndex) +
                 ": the snapshot has no Hough projections (turn projections on)");
  io::writePng(folder / frameName("overlay", snapshot.frameIndex),
               detect::renderDetectionOverlay(snapshot.color, snapshot.found.detections, snapshot.intrinsics));
  io::writePng(folder / frameName("hough", snapshot.frameIndex), detect::renderHoughProjection(*snapshot.houghAlongZ));
  io::writePng(folder / frameName("hough-top", snapshot.frameIndex),
               detect::renderHoughProjection(*snapshot.houghAlongY, 4));
}

DetectionRunSummary runDetection(DetectionSession& session,
                                 const std::function<void(const DetectionSnapshot&)>& onFrame,
                                 const DetectionRunOptions& options, const Progress& progress) {
  if (options.imageFolder) session.setProjections(true);
  progress.setStage("detect");
  const std::optional<std::int64_t> total = session.framesToGo();
  DetectionRunSummary summary;
  while (true) {
    progress.throwIfCancelled();
    std::optional<DetectionSnapshot> snapshot = session.step();
    if (!snapshot) break;
    summary.detectSeconds += snapshot->detectSeconds;
    if (snapshot->found.validPixels == 0) ++summary.framesWithoutDepth;
    if (onFrame) onFrame(*snapshot);
    if (options.imageFolder) {
      ScopedTimer timer(session.options().stageTimes ? &session.timings() : nullptr, "writing images");
      writeDetectionImages(*options.imageFolder, *snapshot);
    }
    ++summary.frames;
    if (total && *total > 0) progress.update(double(summary.frames) / double(*total));
  }
  progress.finish();
  return summary;
}

}  // namespace hf::session
