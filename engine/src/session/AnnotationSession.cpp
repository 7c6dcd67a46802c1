#include "hf/session/AnnotationSession.h"

#include <algorithm>
#include <chrono>
#include <utility>

#include "hf/core/Error.h"
#include "hf/io/DepthConversion.h"

namespace hf::session {
namespace {

// A live read waits this long before looking again, so that interrupt() and a stop are
// noticed without a frame.
constexpr std::chrono::milliseconds kReadTimeout{200};

}  // namespace

struct AnnotationSession::State {
  std::unique_ptr<io::FrameSource> ownedSource;
  io::FrameSource* source = nullptr;
  annotate::AnnotationProject project;
  Device device;
  AnnotationSessionOptions options;
  Intrinsics intrinsics;
  std::unique_ptr<annotate::Annotator> annotator;  // made at the first frame (its ground truth may place the volume)
  std::optional<AnnotationSnapshot> current;
  std::vector<annotate::ClickRequest> clicks;      // not yet placed, in frame order
  std::int64_t readSinceSeek = 0;                  // source frames read since the start or the last seek
  std::unique_ptr<annotate::DatasetSink> ownedSink;
  annotate::FrameSink* sink = nullptr;             // non-null while writing
  WriterStatus lastStatus;                         // what writerStatus() says when not writing
  StageTimings timings;                            // read, queue, close

  State(io::FrameSource& s, annotate::AnnotationProject p, const Device& d, const AnnotationSessionOptions& o)
      : source(&s), project(std::move(p)), device(d), options(o), intrinsics(s.intrinsics()) {
    project.validate("annotation project");
    if (!project.intrinsics) project.intrinsics = intrinsics;  // the project records the camera it was made with
    HF_REQUIRE(options.maxFrames >= 0, "annotation: the most frames to read must be >= 0");
    if (project.useGroundTruthPoses && !source->hasGroundTruth())
      throw Error("annotation: " + source->location() +
                  " has no ground-truth poses; track the camera instead of using ground-truth poses");
  }

  const annotate::Annotator& requireAnnotator(const char* what) const {
    if (!annotator) throw Error(std::string("annotation: no ") + what + " before the first frame (the volume is made then)");
    return *annotator;
  }

  // The frame edits hold from: the current one, or before any step the next to be read.
  std::int64_t editFrame() const { return current ? current->frameIndex : source->position(); }

  std::optional<io::Frame> readNext();
  void makeAnnotator(const io::Frame& first);
  annotate::PlacementResult place(int u, int v, int classId, const Eigen::Vector3f& size, int id);
  void placeDueClicks();
  void annotateCurrent();
  void writeCurrent();
  [[noreturn]] void failWriting(const Error& error, std::int64_t frame);
  WriterStatus status() const;
};

std::optional<io::Frame> AnnotationSession::State::readNext() {
  for (;;) {
    if (options.maxFrames > 0 && source->position() >= options.maxFrames) return std::nullopt;
    io::FrameRead read;
    {
      ScopedTimer timer(&timings, "read");
      read = source->read(kReadTimeout);
    }
    if (read.status == io::ReadStatus::Timeout) continue;
    if (read.status != io::ReadStatus::Frame) return std::nullopt;  // the end, or interrupted
    if (readSinceSeek++ % project.every != 0) continue;
    return std::move(read.frame);
  }
}

void AnnotationSession::State::makeAnnotator(const io::Frame& first) {
  const std::optional<Pose> firstPose = source->hasGroundTruth() ? first.groundTruthPose : std::nullopt;
  annotate::AnnotatorOptions annotatorOptions =
      annotate::annotatorOptionsFor(project, firstPose, options.fitVolumeToBoxes);
  annotatorOptions.modelParts = options.modelParts;
  annotator = std::make_unique<annotate::Annotator>(intrinsics, annotatorOptions, device);
}

annotate::PlacementResult AnnotationSession::State::place(int u, int v, int classId, const Eigen::Vector3f& size,
                                                          int id) {
  if (!current) throw Error("annotation: no frame to place a box on yet; step to a frame first");
  if (!current->tracking.good() || current->model.depth.empty())
    throw Error("annotation: frame " + std::to_string(current->frameIndex) +
                " has no model view (tracking lost); place the box on a tracked frame");
  // The model view is still the current frame's: no frame was integrated since.
  const fusion::RaycastImages& view =
      annotator->fusion().modelView(fusion::ModelViewPart::Vertices | fusion::ModelViewPart::Depth);
  return annotate::placeBoxAtClick(view.vertices, current->worldFromCamera, u, v, id > 0 ? id : project.nextFreeId(),
                                   classId, size);
}

void AnnotationSession::State::placeDueClicks() {
  if (!current->tracking.good()) return;  // clicks wait for a tracked frame
  while (!clicks.empty() && clicks.front().frame <= current->frameIndex) {
    const annotate::ClickRequest click = clicks.front();
    clicks.erase(clicks.begin());
    project.setBox(current->frameIndex, place(click.u, click.v, click.classId, click.size, click.id).box);
  }
}

void AnnotationSession::State::annotateCurrent() {
  AnnotationSnapshot& snapshot = *current;
  annotate::AnnotatedFrame frame;
  frame.sourceIndex = snapshot.frameIndex;
  frame.tracking = snapshot.tracking;
  frame.worldFromCamera = snapshot.worldFromCamera;
  frame.model = std::move(snapshot.model);
  snapshot.boxes = project.boxesAt(snapshot.frameIndex);
  annotator->annotate(frame, snapshot.depth, snapshot.boxes);
  snapshot.model = std::move(frame.model);
  snapshot.mask = std::move(frame.mask);
  snapshot.objects = std::move(frame.objects);
  snapshot.annotated = frame.annotated;
}

void AnnotationSession::State::failWriting(const Error& error, std::int64_t frame) {
  try {
    sink->close();
  } catch (...) {  // the first error is the one to report
  }
  const std::string message = "annotation stopped at frame " + std::to_string(frame) + " of " + source->location() +
                              ": " + error.what() + "; the " + std::to_string(sink->framesWritten()) +
                              " frames written to " + sink->location() + " are complete";
  lastStatus = status();
  lastStatus.active = false;
  lastStatus.queued = 0;
  sink = nullptr;
  ownedSink.reset();
  throw Error(message, error.kind());
}

void AnnotationSession::State::writeCurrent() {
  const AnnotationSnapshot& snapshot = *current;
  io::DatasetFrame out;
  out.index = snapshot.frameIndex;
  out.color = snapshot.color;
  out.depthMm = io::depthImageToMillimetres(snapshot.depth);
  out.mask = snapshot.mask.mask;
  out.objects = snapshot.objects;
  try {
    ScopedTimer timer(&timings, "queue");
    sink->write(std::move(out), snapshot.worldFromCamera);
  } catch (const Error& e) {
    failWriting(e, snapshot.frameIndex);
  }
  current->written = true;
}

WriterStatus AnnotationSession::State::status() const {
  if (!sink) return lastStatus;
  WriterStatus s;
  s.active = true;
  s.folder = sink->location();
  // Written first: a frame finishing between the two reads then counts in neither,
  // never in both, so queued + written never exceeds the frames handed over.
  s.written = sink->framesWritten();
  s.queued = sink->framesQueued();
  return s;
}

// --- AnnotationSession ---------------------------------------------------------------

AnnotationSession::AnnotationSession(std::unique_ptr<io::FrameSource> source, annotate::AnnotationProject project,
                                     const Device& device, const AnnotationSessionOptions& options) {
  HF_REQUIRE(source != nullptr, "annotation: no source");
  state_ = std::make_unique<State>(*source, std::move(project), device, options);
  state_->ownedSource = std::move(source);
}

AnnotationSession::AnnotationSession(io::FrameSource& source, annotate::AnnotationProject project,
                                     const Device& device, const AnnotationSessionOptions& options)
    : state_(std::make_unique<State>(source, std::move(project), device, options)) {}

AnnotationSession::~AnnotationSession() = default;  // an open sink closes itself (DatasetSink logs errors)

std::optional<AnnotationSnapshot> AnnotationSession::step() {
  State& s = *state_;
  std::optional<io::Frame> frame = s.readNext();
  if (!frame) return std::nullopt;
  if (!s.annotator) s.makeAnnotator(*frame);
  annotate::AnnotatedFrame tracked = s.annotator->track(*frame);

  AnnotationSnapshot snapshot;
  snapshot.frameIndex = frame->index;
  snapshot.frameCount = s.source->frameCount();
  snapshot.timestamp = frame->timestamp;
  snapshot.color = std::move(frame->color);
  snapshot.depth = std::move(frame->depth);
  snapshot.intrinsics = s.intrinsics;
  snapshot.tracking = tracked.tracking;
  snapshot.worldFromCamera = tracked.worldFromCamera;
  snapshot.groundTruthPose = frame->groundTruthPose;
  snapshot.model = std::move(tracked.model);
  s.current = std::move(snapshot);

  s.placeDueClicks();
  s.annotateCurrent();
  if (s.sink && s.current->annotated) s.writeCurrent();
  s.current->writer = s.status();
  return s.current;
}

void AnnotationSession::seek(std::int64_t frame) {
  HF_REQUIRE(frame >= 0, "annotation: cannot seek to frame " + std::to_string(frame));
  state_->source->seek(frame);
  state_->readSinceSeek = 0;
}

void AnnotationSession::reset() {
  if (state_->annotator) state_->annotator->fusion().reset();
}

const std::optional<AnnotationSnapshot>& AnnotationSession::current() const { return state_->current; }

std::optional<AnnotationSnapshot> AnnotationSession::setBox(const annotate::WorldBox& box) {
  State& s = *state_;
  s.project.setBox(s.editFrame(), box);
  if (s.current) {
    s.annotateCurrent();
    s.current->writer = s.status();
  }
  return s.current;
}

std::optional<AnnotationSnapshot> AnnotationSession::removeBox(int id) {
  State& s = *state_;
  HF_REQUIRE(id >= 1 && id <= 65535, "annotation: box id " + std::to_string(id) + " is not in 1..65535");
  s.project.removeBox(s.editFrame(), id);
  if (s.current) {
    s.annotateCurrent();
    s.current->writer = s.status();
  }
  return s.current;
}

annotate::PlacementResult AnnotationSession::placeBoxAtClick(int u, int v, int classId, const Eigen::Vector3f& size,
                                                             int id) {
  const annotate::PlacementResult placed = state_->place(u, v, classId, size, id);
  setBox(placed.box);
  return placed;
}

int AnnotationSession::nextFreeId() const { return state_->project.nextFreeId(); }

void AnnotationSession::addClick(const annotate::ClickRequest& click) {
  HF_REQUIRE(click.frame >= 0, "annotation: a click's frame must be >= 0");
  std::vector<annotate::ClickRequest>& clicks = state_->clicks;
  // After every click of the same or an earlier frame: clicks are placed in the order given.
  const auto at = std::upper_bound(clicks.begin(), clicks.end(), click.frame,
                                   [](std::int64_t frame, const annotate::ClickRequest& c) { return frame < c.frame; });
  clicks.insert(at, click);
}

void AnnotationSession::startWriting(const std::filesystem::path& folder, const io::DatasetWriter::Options& options) {
  State& s = *state_;
  if (s.sink) throw Error("annotation: already writing to " + s.sink->location() + "; stop writing first");
  s.ownedSink = std::make_unique<annotate::DatasetSink>(folder, io::DatasetInfo{s.intrinsics, 0.001}, options);
  s.sink = s.ownedSink.get();
}

void AnnotationSession::startWriting(annotate::FrameSink& sink) {
  State& s = *state_;
  if (s.sink) throw Error("annotation: already writing to " + s.sink->location() + "; stop writing first");
  s.sink = &sink;
}

WriterStatus AnnotationSession::stopWriting() {
  State& s = *state_;
  if (!s.sink) return s.lastStatus;
  {
    ScopedTimer timer(&s.timings, "close");
    try {
      s.sink->close();
    } catch (const Error& e) {
      s.failWriting(e, s.source->position());
    }
  }
  s.lastStatus = s.status();
  s.lastStatus.active = false;
  s.sink = nullptr;
  s.ownedSink.reset();
  return s.lastStatus;
}

WriterStatus AnnotationSession::writerStatus() const { return state_->status(); }

fusion::RaycastImages AnnotationSession::render(const Pose& worldFromCamera, const Intrinsics& intrinsics) const {
  return state_->requireAnnotator("render").fusion().raycast(worldFromCamera, intrinsics);
}

fusion::SurfaceMesh AnnotationSession::mesh(const Progress* progress) const {
  return state_->requireAnnotator("mesh").fusion().extractMesh(progress);
}

Pose AnnotationSession::volumePose() const { return state_->requireAnnotator("volume").fusion().volumePose(); }

float AnnotationSession::volumeSize() const {
  return state_->requireAnnotator("volume").fusion().options().volumeSize;
}

const annotate::AnnotationProject& AnnotationSession::project() const { return state_->project; }
const io::FrameSource& AnnotationSession::source() const { return *state_->source; }
io::FrameSource& AnnotationSession::source() { return *state_->source; }
const Device& AnnotationSession::device() const { return state_->device; }

std::vector<StageTiming> AnnotationSession::timings() const {
  std::vector<StageTiming> stages = state_->timings.stages();
  if (state_->annotator)
    for (const StageTiming& stage : state_->annotator->timings().stages()) stages.push_back(stage);
  return stages;
}

}  // namespace hf::session
