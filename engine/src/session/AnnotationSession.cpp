#include "hf/session/AnnotationSession.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <thread>
#include <utility>

#include "hf/core/Error.h"
#include "hf/io/DepthConversion.h"

namespace hf::session {
namespace {

// A live read waits this long before looking again, so that interrupt() and a stop are
// noticed without a frame.
constexpr std::chrono::milliseconds kReadTimeout{200};

// Model depth and live depth agree within this, or 3 sigma of the sensor's noise.
constexpr float kAgreementTolerance = 0.02f;

// Views of the model around a point, besides the current one, for fitting and refining:
// the far side of an object is seen too.
constexpr int kFitViews = 4;

// The intrinsics the session annotates with: the project's when given (checked against
// the source's image size), else the source's.
Intrinsics chooseIntrinsics(const io::FrameSource& source, const std::optional<Intrinsics>& project) {
  const Intrinsics own = source.intrinsics();
  if (!project) return own;
  project->validate("annotation project intrinsics");
  if (project->width != own.width || project->height != own.height)
    throw Error("annotation: the project's intrinsics are for " + std::to_string(project->width) + "x" +
                std::to_string(project->height) + " images, " + source.location() + " has " +
                std::to_string(own.width) + "x" + std::to_string(own.height));
  return *project;
}

// T_world_camera of a camera at `eye` looking at `target`, image up along `up`.
Pose lookAt(const Eigen::Vector3f& eye, const Eigen::Vector3f& target, const Eigen::Vector3f& up) {
  const Eigen::Vector3f z = (target - eye).normalized();
  Eigen::Vector3f y = -(up - up.dot(z) * z);
  if (y.norm() < 1e-4f) y = z.unitOrthogonal();
  y.normalize();
  Pose pose = Pose::Identity();
  pose.linear().col(0) = y.cross(z);
  pose.linear().col(1) = y;
  pose.linear().col(2) = z;
  pose.translation() = eye;
  return pose;
}

// Half the resolution: the extra views only add points to fit to.
Intrinsics halved(const Intrinsics& k) {
  Intrinsics h = k;
  h.width = std::max(1, k.width / 2);
  h.height = std::max(1, k.height / 2);
  h.fx = k.fx * 0.5f;
  h.fy = k.fy * 0.5f;
  h.cx = (k.cx + 0.5f) * 0.5f - 0.5f;
  h.cy = (k.cy + 0.5f) * 0.5f - 0.5f;
  return h;
}

void appendValid(const Image<fusion::Float3>& vertices, std::vector<Eigen::Vector3f>& points) {
  for (std::int64_t i = 0; i < vertices.pixelCount(); ++i)
    if (vertices.data()[i].valid()) points.push_back(vertices.data()[i].toEigen());
}

// The frame's own depth as world points: denser than a model fused from few frames,
// whose thin parts (a chair's back rail) the TSDF has not closed yet.
void appendLivePoints(const Image<float>& depth, const Intrinsics& k, const Pose& worldFromCamera,
                      std::vector<Eigen::Vector3f>& points) {
  for (int y = 0; y < depth.height(); ++y)
    for (int x = 0; x < depth.width(); ++x) {
      const float z = depth(x, y);
      if (!(z > 0.0f) || !std::isfinite(z)) continue;
      float cx = 0.0f, cy = 0.0f;
      k.backProject(float(x), float(y), z, cx, cy);
      points.push_back(worldFromCamera * Eigen::Vector3f(cx, cy, z));
    }
}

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
  // Frames written to dataset folders, by source frame (the last write): for rewrite().
  struct WrittenFrame {
    std::filesystem::path folder;
    std::int64_t fileIndex = 0;
    Pose worldFromCamera = Pose::Identity();
  };
  std::map<std::int64_t, WrittenFrame> written;

  State(io::FrameSource& s, annotate::AnnotationProject p, const Device& d, const AnnotationSessionOptions& o)
      : source(&s), project(std::move(p)), device(d), options(o), intrinsics(chooseIntrinsics(s, project.intrinsics)) {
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
  annotate::PlacementResult place(int u, int v, int classId, const std::optional<Eigen::Vector3f>& size, int id) const;
  std::vector<Eigen::Vector3f> modelPointsAround(const Eigen::Vector3f& target) const;
  void measureAgreement();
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

annotate::PlacementResult AnnotationSession::State::place(int u, int v, int classId,
                                                          const std::optional<Eigen::Vector3f>& size, int id) const {
  if (!current) throw Error("annotation: no frame to place a box on yet; step to a frame first");
  if (!current->tracking.good() || current->model.depth.empty())
    throw Error("annotation: frame " + std::to_string(current->frameIndex) +
                " has no model view (tracking lost); place the box on a tracked frame");
  // The model view is still the current frame's: no frame was integrated since.
  const fusion::RaycastImages& view =
      annotator->fusion().modelView(fusion::ModelViewPart::Vertices | fusion::ModelViewPart::Depth);
  const int boxId = id > 0 ? id : project.nextFreeId();
  if (size) return annotate::placeBoxAtClick(view.vertices, current->worldFromCamera, u, v, boxId, classId, size);
  // Fitting: the model from four more sides of the clicked point joins the current view.
  std::vector<Eigen::Vector3f> more;
  if (u >= 0 && v >= 0 && u < view.vertices.width() && v < view.vertices.height() && view.vertices(u, v).valid())
    more = modelPointsAround(view.vertices(u, v).toEigen());
  appendLivePoints(current->depth, current->intrinsics, current->worldFromCamera, more);
  return annotate::placeBoxAtClick(view.vertices, current->worldFromCamera, u, v, boxId, classId, std::nullopt, {},
                                   more);
}

std::vector<Eigen::Vector3f> AnnotationSession::State::modelPointsAround(const Eigen::Vector3f& target) const {
  const Pose& camera = current->worldFromCamera;
  const Eigen::Vector3f up = -(camera.linear() * Eigen::Vector3f::UnitY()).normalized();
  const Eigen::Vector3f offset = camera.translation() - target;
  const float rise = offset.dot(up);
  const Eigen::Vector3f across = offset - rise * up;
  const Intrinsics k = halved(intrinsics);
  std::vector<Eigen::Vector3f> points;
  for (int i = 0; i < kFitViews; ++i) {
    // Quarter turns about the vertical through the target, starting an eighth from the
    // current view, at the current camera's distance and height.
    const float angle = (float(i) + 0.5f) * 2.0f * 3.14159265f / float(kFitViews);
    const Eigen::Vector3f eye = target + Eigen::AngleAxisf(angle, up) * across + rise * up;
    appendValid(annotator->fusion().raycast(lookAt(eye, target, up), k).vertices, points);
  }
  return points;
}

void AnnotationSession::State::placeDueClicks() {
  if (!current->tracking.good()) return;  // clicks wait for a tracked frame
  while (!clicks.empty() && clicks.front().frame <= current->frameIndex) {
    const annotate::ClickRequest click = clicks.front();
    clicks.erase(clicks.begin());
    const std::optional<Eigen::Vector3f> size =
        click.fitSize ? std::nullopt : std::optional<Eigen::Vector3f>(click.size);
    project.setBox(current->frameIndex, place(click.u, click.v, click.classId, size, click.id).box);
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
  measureAgreement();
}

void AnnotationSession::State::measureAgreement() {
  AnnotationSnapshot& snapshot = *current;
  const std::size_t boxes = snapshot.boxes.size();
  snapshot.agreement.assign(boxes, 1.0f);
  const Image<float>& model = snapshot.model.depth;
  const Image<float>& live = snapshot.depth;
  const Image<std::uint16_t>& mask = snapshot.mask.mask;
  if (model.empty() || mask.empty() || live.empty()) {
    snapshot.agreement.assign(boxes, 0.0f);
  } else {
    std::map<int, std::size_t> slot;
    for (std::size_t i = 0; i < boxes; ++i) slot[snapshot.boxes[i].id] = i;
    std::vector<std::int64_t> compared(boxes, 0), agreeing(boxes, 0);
    for (std::int64_t p = 0; p < mask.pixelCount(); ++p) {
      const int id = mask.data()[p];
      if (id == 0) continue;
      const float m = model.data()[p], d = live.data()[p];
      if (!(m > 0.0f) || !(d > 0.0f)) continue;
      const auto it = slot.find(id);
      if (it == slot.end()) continue;
      ++compared[it->second];
      agreeing[it->second] +=
          std::abs(m - d) <= std::max(kAgreementTolerance, 3.0f * annotate::kinectDepthSigma(d));
    }
    for (std::size_t i = 0; i < boxes; ++i) {
      const bool inView = i < snapshot.mask.objects.size() &&
                          snapshot.mask.objects[i].visibleFraction >= project.mask.minVisibleFraction;
      if (compared[i] > 0)
        snapshot.agreement[i] = float(double(agreeing[i]) / double(compared[i]));
      else
        snapshot.agreement[i] = inView ? 0.0f : 1.0f;
    }
  }
  snapshot.minAgreement = 1.0f;
  for (float a : snapshot.agreement) snapshot.minAgreement = std::min(snapshot.minAgreement, a);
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
    const std::int64_t fileIndex = sink->write(std::move(out), snapshot.worldFromCamera);
    if (ownedSink) written[snapshot.frameIndex] = WrittenFrame{sink->location(), fileIndex, snapshot.worldFromCamera};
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

annotate::PlacementResult AnnotationSession::proposeBoxAtClick(int u, int v, int classId,
                                                               std::optional<Eigen::Vector3f> size, int id) const {
  return state_->place(u, v, classId, size, id);
}

annotate::PlacementResult AnnotationSession::proposeBoxInView(const Pose& worldFromCamera, const Intrinsics& intrinsics,
                                                              int u, int v, int classId,
                                                              std::optional<Eigen::Vector3f> size, int id) const {
  const State& s = *state_;
  if (!s.current || !s.annotator) throw Error("annotation: no model to place a box on yet; step to a frame first");
  const fusion::RaycastImages view = s.annotator->fusion().raycast(worldFromCamera, intrinsics);
  const int boxId = id > 0 ? id : s.project.nextFreeId();
  if (size) return annotate::placeBoxAtClick(view.vertices, worldFromCamera, u, v, boxId, classId, size);
  std::vector<Eigen::Vector3f> more;
  if (u >= 0 && v >= 0 && u < view.vertices.width() && v < view.vertices.height() && view.vertices(u, v).valid())
    more = s.modelPointsAround(view.vertices(u, v).toEigen());
  appendLivePoints(s.current->depth, s.current->intrinsics, s.current->worldFromCamera, more);
  return annotate::placeBoxAtClick(view.vertices, worldFromCamera, u, v, boxId, classId, std::nullopt, {}, more);
}

annotate::RefineResult AnnotationSession::refineBox(const annotate::WorldBox& box) const {
  const State& s = *state_;
  annotate::validateWorldBox(box, "annotation: refining box " + std::to_string(box.id));
  if (!s.current || !s.current->tracking.good() || s.current->model.depth.empty())
    throw Error("annotation: no model view to refine box " + std::to_string(box.id) +
                " on; step to a tracked frame first");
  std::vector<Eigen::Vector3f> points;
  appendValid(s.annotator->fusion().modelView(fusion::ModelViewPart::Vertices | fusion::ModelViewPart::Depth).vertices,
              points);
  const std::vector<Eigen::Vector3f> more = s.modelPointsAround(annotate::boxCentreWorld(box));
  points.insert(points.end(), more.begin(), more.end());
  return annotate::refineBox(points, box);
}

std::optional<AnnotationSnapshot> AnnotationSession::setBoxFrom(std::int64_t firstFrame, const annotate::WorldBox& box) {
  State& s = *state_;
  HF_REQUIRE(firstFrame >= 0, "annotation: an edit's first frame must be >= 0, got " + std::to_string(firstFrame));
  annotate::validateWorldBox(box, "annotation: box " + std::to_string(box.id));
  s.project.setBox(firstFrame, box);
  if (s.current && s.current->frameIndex >= firstFrame) {
    s.annotateCurrent();
    s.current->writer = s.status();
  }
  return s.current;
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

std::vector<std::int64_t> AnnotationSession::writtenFrames() const {
  std::vector<std::int64_t> frames;
  for (const auto& [frame, where] : state_->written) frames.push_back(frame);
  return frames;
}

std::int64_t AnnotationSession::rewrite(const std::vector<std::int64_t>& sourceFrames, const Progress& progress) {
  State& s = *state_;
  const annotate::Annotator& annotator = s.requireAnnotator("re-writing");
  // Annotate every frame first; files are replaced only when all are done.
  std::map<std::filesystem::path, std::vector<io::FrameLabels>> labels;
  std::int64_t done = 0;
  for (const std::int64_t frame : sourceFrames) {
    progress.throwIfCancelled();
    const auto it = s.written.find(frame);
    if (it == s.written.end())
      throw Error("annotation: cannot re-write frame " + std::to_string(frame) +
                  ": this annotation session did not write it to a dataset folder");
    const State::WrittenFrame& where = it->second;
    // A frame still in the writer's queue is waited for (its JSON goes last).
    while (!io::datasetFrameComplete(where.folder, where.fileIndex) && s.sink && s.ownedSink &&
           s.sink->location() == where.folder.string() && s.sink->framesQueued() > 0)
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
    if (!io::datasetFrameComplete(where.folder, where.fileIndex))
      throw Error("annotation: cannot re-write frame " + std::to_string(frame) + ": its files in " +
                  where.folder.string() + " are not complete");
    const Image<float> depth = io::depthImageFromMillimetres(io::readDatasetFrameDepth(where.folder, where.fileIndex));
    annotate::AnnotatedFrame annotated;
    annotated.sourceIndex = frame;
    annotated.tracking.state = fusion::TrackingState::Tracked;
    annotated.worldFromCamera = where.worldFromCamera;
    annotated.model = annotator.fusion().raycast(where.worldFromCamera, s.intrinsics);
    s.annotator->annotate(annotated, depth, s.project.boxesAt(frame));
    labels[where.folder].push_back(io::FrameLabels{where.fileIndex, std::move(annotated.mask.mask),
                                                   annotated.annotated ? std::move(annotated.objects)
                                                                       : std::vector<io::ObjectAnnotation>{}});
    progress.update(0.9 * double(++done) / double(std::max<std::size_t>(1, sourceFrames.size())));
  }
  progress.throwIfCancelled();
  for (const auto& [folder, frames] : labels) io::rewriteFrameLabels(folder, frames);
  progress.finish();
  return done;
}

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
