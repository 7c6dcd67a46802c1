#include "hf/session/FusionRun.h"

#include <chrono>
#include <string>
#include <utility>

#include "hf/core/Error.h"

namespace hf::session {
namespace {

// A live read waits this long before looking again, so that interrupt() is noticed.
constexpr std::chrono::milliseconds kReadTimeout{200};

// The next frame; nullopt at the end or when the read was interrupted.
std::optional<io::Frame> readFrame(io::FrameSource& source) {
  for (;;) {
    io::FrameRead read = source.read(kReadTimeout);
    if (read.status == io::ReadStatus::Timeout) continue;
    if (read.status != io::ReadStatus::Frame) return std::nullopt;
    return std::move(read.frame);
  }
}

// The first frame, which may place the run's start at its ground-truth pose.
io::Frame firstFrame(io::FrameSource& source) {
  std::optional<io::Frame> frame = readFrame(source);
  if (!frame) throw Error(source.location() + " has no frames");
  return std::move(*frame);
}

fusion::FusionOptions startingAt(fusion::FusionOptions options, const io::Frame& first, const io::FrameSource& source,
                                 bool atGroundTruth) {
  if (!atGroundTruth) return options;
  if (!first.groundTruthPose)
    throw Error("fusion: frame " + std::to_string(first.index) + " of " + source.location() +
                " has no ground-truth pose to start at");
  options.initialPose = *first.groundTruthPose;
  return options;
}

}  // namespace

struct FusionRun::State {
  std::unique_ptr<io::FrameSource> ownedSource;
  io::FrameSource& source;
  FusionRunOptions runOptions;
  std::optional<io::Frame> pending;  // the first frame, read by the constructor
  fusion::KinectFusion fusion;
  FusionCounts counts;
  io::TumTrajectory trajectory;
  std::optional<Pose> firstPose;
  double seconds = 0.0;

  State(io::FrameSource& s, io::Frame first, const fusion::FusionOptions& options, const Device& device,
        const FusionRunOptions& run)
      : source(s),
        runOptions(run),
        fusion(s.intrinsics(), startingAt(options, first, s, run.startAtGroundTruth), device) {
    HF_REQUIRE(run.maxFrames >= 0, "fusion: the most frames to process must be >= 0");
    pending = std::move(first);
  }

  FusionSnapshot fuse(io::Frame frame);
};

FusionSnapshot FusionRun::State::fuse(io::Frame frame) {
  FusionSnapshot snapshot;
  snapshot.tracking = fusion.processFrame(frame);
  const fusion::TrackingResult& result = snapshot.tracking;
  ++counts.processed;
  if (result.state == fusion::TrackingState::Lost) {
    ++counts.lost;
  } else {
    if (result.state == fusion::TrackingState::Tracked) ++counts.tracked;
    if (result.state == fusion::TrackingState::Reset) ++counts.resets;
    if (!firstPose) firstPose = result.pose;
    trajectory.push_back(io::TimedPose{result.timestamp, result.pose});
  }
  snapshot.frameIndex = frame.index;
  snapshot.frameCount = source.frameCount();
  snapshot.timestamp = frame.timestamp;
  snapshot.counts = counts;
  snapshot.groundTruthPose = frame.groundTruthPose;
  if (runOptions.copyFrame) {
    snapshot.color = std::move(frame.color);
    snapshot.depth = std::move(frame.depth);
  }
  if (runOptions.modelParts && result.good() && result.integrated) snapshot.model = fusion.modelView(*runOptions.modelParts);
  return snapshot;
}

FusionRun::FusionRun(std::unique_ptr<io::FrameSource> source, const fusion::FusionOptions& options,
                     const Device& device, const FusionRunOptions& runOptions) {
  HF_REQUIRE(source != nullptr, "fusion: no source");
  io::Frame first = firstFrame(*source);
  state_ = std::make_unique<State>(*source, std::move(first), options, device, runOptions);
  state_->ownedSource = std::move(source);
}

FusionRun::FusionRun(io::FrameSource& source, const fusion::FusionOptions& options, const Device& device,
                     const FusionRunOptions& runOptions)
    : state_(std::make_unique<State>(source, firstFrame(source), options, device, runOptions)) {}

FusionRun::~FusionRun() = default;

std::optional<FusionSnapshot> FusionRun::step() {
  State& s = *state_;
  if (s.runOptions.maxFrames > 0 && s.counts.processed >= s.runOptions.maxFrames) return std::nullopt;
  const auto start = std::chrono::steady_clock::now();
  std::optional<io::Frame> frame = std::move(s.pending);
  s.pending.reset();
  if (!frame) frame = readFrame(s.source);
  if (!frame) return std::nullopt;
  FusionSnapshot snapshot = s.fuse(std::move(*frame));
  s.seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return snapshot;
}

FusionCounts FusionRun::run(const Progress& progress, const std::function<void(const FusionSnapshot&)>& onFrame) {
  progress.setStage("fuse");
  const std::optional<std::int64_t> expected = expectedFrames();
  while (const std::optional<FusionSnapshot> snapshot = step()) {
    if (onFrame) onFrame(*snapshot);
    progress.update(expected && *expected > 0 ? double(snapshot->counts.processed) / double(*expected) : 1.0);
    progress.throwIfCancelled();
  }
  progress.finish();
  return state_->counts;
}

FusionCounts FusionRun::counts() const { return state_->counts; }
const io::TumTrajectory& FusionRun::trajectory() const { return state_->trajectory; }
std::optional<Pose> FusionRun::firstPose() const { return state_->firstPose; }
double FusionRun::seconds() const { return state_->seconds; }

std::optional<std::int64_t> FusionRun::expectedFrames() const {
  const std::int64_t limit = state_->runOptions.maxFrames;
  const std::optional<std::int64_t> count = state_->source.frameCount();
  if (!count) return limit > 0 ? std::optional<std::int64_t>(limit) : std::nullopt;
  return limit > 0 ? std::min(*count, limit) : *count;
}

fusion::RaycastImages FusionRun::render(const Pose& worldFromCamera, const Intrinsics& intrinsics) const {
  return state_->fusion.raycast(worldFromCamera, intrinsics);
}

fusion::SurfaceMesh FusionRun::mesh(const Progress* progress) const { return state_->fusion.extractMesh(progress); }

void FusionRun::reset() { state_->fusion.reset(); }

const fusion::KinectFusion& FusionRun::fusion() const { return state_->fusion; }
const io::FrameSource& FusionRun::source() const { return state_->source; }
io::FrameSource& FusionRun::source() { return state_->source; }

}  // namespace hf::session
