// The annotation session on the tiny synthetic preset (160x120, exact ground truth):
// a box moved mid-run holds from its frame on (snapshots and disk), boxes added,
// deleted and click-placed while playing, seek, the writer's counts, the views, and
// masks against the generator's.

#include "hf/session/AnnotationSession.h"

#include <gtest/gtest.h>

#include <map>

#include "../annotate/AnnotateTestScene.h"
#include "TestSupport.h"
#include "hf/annotate/ObjectPose.h"
#include "hf/core/Error.h"
#include "hf/io/DatasetReader.h"
#include "hf/io/TumTrajectory.h"
#include "hf/synth/SyntheticSequenceWriter.h"

namespace hf::session {
namespace {

namespace fs = std::filesystem;
using annotate::AnnotationProject;
using annotate::WorldBox;

// The tiny preset at 160x120, 30 frames a sequence (2 degrees a frame), once per process.
const fs::path& syntheticFolder() {
  static const fs::path folder = [] {
    const fs::path out = hf::test::processTempDir("annotation-session-synth");
    fs::remove_all(out);
    synth::PresetOptions options;
    options.width = 160;
    options.height = 120;
    options.frames = 30;
    synth::SynthOutputOptions output;
    output.writerThreads = 1;
    synth::writeSyntheticDataset(synth::makePreset("tiny", options), out, output, Progress());
    return out;
  }();
  return folder;
}

fs::path orbit() { return syntheticFolder() / "tum" / "tiny-orbit"; }
std::vector<WorldBox> orbitBoxes() { return annotate::readBoxesFile(orbit() / "boxes.json"); }

// Ground-truth poses and a fixed volume, so that runs with other boxes build the very
// same model and their masks can be compared pixel for pixel.
AnnotationProject groundTruthProject(const std::vector<WorldBox>& boxes) {
  AnnotationProject project;
  project.source = orbit().string();
  project.volume.size = 3.0f;
  project.volume.voxels = 128;
  Pose volume = Pose::Identity();
  volume.translation() = Eigen::Vector3f(-1.5f, -1.5f, -0.5f);
  project.volume.pose = volume;
  project.useGroundTruthPoses = true;
  for (const WorldBox& box : boxes) project.setBox(0, box);
  return project;
}

AnnotationSession openSession(const AnnotationProject& project, std::int64_t maxFrames = 6) {
  AnnotationSessionOptions options;
  options.maxFrames = maxFrames;
  return AnnotationSession(io::openFrameSource(project.source), project, Device::cpu(), options);
}

std::vector<AnnotationSnapshot> stepAll(AnnotationSession& session) {
  std::vector<AnnotationSnapshot> frames;
  while (auto s = session.step()) frames.push_back(std::move(*s));
  return frames;
}

io::DatasetWriter::Options oneThread() {
  io::DatasetWriter::Options options;
  options.threads = 1;
  return options;
}

const io::ObjectAnnotation* objectWithId(const std::vector<io::ObjectAnnotation>& objects, int id) {
  for (const io::ObjectAnnotation& o : objects)
    if (o.id == id) return &o;
  return nullptr;
}

void expectSameObjects(const std::vector<io::ObjectAnnotation>& a, const std::vector<io::ObjectAnnotation>& b,
                       const std::string& where, float tolerance = 1e-6f) {
  ASSERT_EQ(a.size(), b.size()) << where;
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].id, b[i].id) << where;
    EXPECT_TRUE(a[i].cameraFromObject.isApprox(b[i].cameraFromObject, tolerance)) << where << ", object " << a[i].id;
  }
}

TEST(AnnotationSession, ABoxMovedMidRunHoldsFromThatFrameOnAndEarlierFramesKeepTheOldOne) {
  const std::vector<WorldBox> boxes = orbitBoxes();
  ASSERT_GE(boxes.size(), 2u);
  WorldBox moved = boxes[0];
  moved.worldFromObject.translation() += Eigen::Vector3f(0.25f, 0.0f, 0.0f);
  std::vector<WorldBox> movedBoxes = boxes;
  movedBoxes[0] = moved;

  // References: the original boxes throughout, and the moved box from frame 0 on.
  AnnotationSession original = openSession(groundTruthProject(boxes));
  AnnotationSession shifted = openSession(groundTruthProject(movedBoxes));
  const std::vector<AnnotationSnapshot> before = stepAll(original), after = stepAll(shifted);
  ASSERT_EQ(before.size(), 6u);
  ASSERT_EQ(after.size(), 6u);
  // The move is large enough to tell apart: box 1's mask changes.
  EXPECT_LT(annotate::test::maskIou(before[4].mask.mask, after[4].mask.mask, moved.id), 0.8);

  const fs::path out = hf::test::freshTempDir("moved") / "out";
  AnnotationSession session = openSession(groundTruthProject(boxes));
  session.startWriting(out, oneThread());
  std::vector<AnnotationSnapshot> seen;
  for (int i = 0; i < 3; ++i) seen.push_back(*session.step());
  // At frame 2 (already written) the box moves: the edit re-annotates frame 2.
  const std::optional<AnnotationSnapshot> edited = session.setBox(moved);
  ASSERT_TRUE(edited);
  EXPECT_EQ(edited->frameIndex, 2);
  EXPECT_TRUE(edited->written);
  while (auto s = session.step()) seen.push_back(std::move(*s));
  const WriterStatus status = session.stopWriting();
  ASSERT_EQ(seen.size(), 6u);
  EXPECT_EQ(status.written, 6);

  for (int i = 0; i < 2; ++i) {
    EXPECT_DOUBLE_EQ(annotate::test::maskIou(seen[i].mask.mask, before[i].mask.mask, moved.id), 1.0) << "frame " << i;
    expectSameObjects(seen[i].objects, before[i].objects, "frame " + std::to_string(i));
  }
  EXPECT_DOUBLE_EQ(annotate::test::maskIou(edited->mask.mask, after[2].mask.mask, moved.id), 1.0);
  expectSameObjects(edited->objects, after[2].objects, "edited frame 2");
  for (int i = 3; i < 6; ++i) {
    EXPECT_DOUBLE_EQ(annotate::test::maskIou(seen[i].mask.mask, after[i].mask.mask, moved.id), 1.0) << "frame " << i;
    expectSameObjects(seen[i].objects, after[i].objects, "frame " + std::to_string(i));
    const io::ObjectAnnotation* object = objectWithId(seen[i].objects, moved.id);
    ASSERT_NE(object, nullptr);
    EXPECT_TRUE(object->cameraFromObject.isApprox(
        annotate::annotateObject(moved, seen[i].worldFromCamera).cameraFromObject, 1e-5f));
  }
  // On disk: frames 0-2 were written before the move, 3-5 after it.
  const io::DatasetReader reader(out);
  ASSERT_EQ(reader.frameCount(), 6);
  for (int i = 0; i < 6; ++i) {
    const io::DatasetFrame frame = reader.read(i);
    const AnnotationSnapshot& expected = i < 3 ? before[std::size_t(i)] : after[std::size_t(i)];
    EXPECT_EQ(frame.mask, expected.mask.mask) << "frame " << i;
    expectSameObjects(frame.objects, expected.objects, "written frame " + std::to_string(i), 1e-4f);
  }
  // The project holds the edit from frame 2 on.
  EXPECT_TRUE(session.project().boxesAt(1)[0].worldFromObject.isApprox(boxes[0].worldFromObject));
  EXPECT_TRUE(session.project().boxesAt(2)[0].worldFromObject.isApprox(moved.worldFromObject));
}

// Where box `box`'s centre is seen from T_world_camera.
Eigen::Vector2i pixelOf(const WorldBox& box, const Pose& worldFromCamera, const Intrinsics& k) {
  const Eigen::Vector3f c = worldFromCamera.inverse() * annotate::boxCentreWorld(box);
  float u = 0, v = 0;
  k.project(c.x(), c.y(), c.z(), u, v);
  return {int(u + 0.5f), int(v + 0.5f)};
}

TEST(AnnotationSession, BoxesAreClickedDeletedAndAddedWhilePlaying) {
  const std::vector<WorldBox> boxes = orbitBoxes();
  AnnotationSession session = openSession(groundTruthProject({}));
  const fs::path out = hf::test::freshTempDir("edits") / "out";
  session.startWriting(out, oneThread());
  EXPECT_THROW(session.placeBoxAtClick(10, 10, 1, boxes[0].size), Error) << "no frame yet";
  for (int i = 0; i < 2; ++i) {
    const AnnotationSnapshot s = *session.step();
    EXPECT_TRUE(s.boxes.empty());
    EXPECT_FALSE(s.annotated);
    EXPECT_FALSE(s.written);
  }
  const AnnotationSnapshot frame2 = *session.step();
  const Eigen::Vector2i pixel = pixelOf(boxes[0], frame2.worldFromCamera, frame2.intrinsics);
  const annotate::PlacementResult placed = session.placeBoxAtClick(pixel.x(), pixel.y(), 4, boxes[0].size);
  EXPECT_EQ(placed.box.id, 1);
  EXPECT_EQ(placed.box.classId, 4);
  EXPECT_LT((annotate::boxCentreWorld(placed.box) - annotate::boxCentreWorld(boxes[0])).head<2>().norm(), 0.15f);
  ASSERT_TRUE(session.current());
  EXPECT_EQ(session.current()->boxes.size(), 1u);
  EXPECT_TRUE(session.current()->annotated);
  EXPECT_FALSE(session.current()->written) << "frame 2 was stepped before the click";
  EXPECT_EQ(session.nextFreeId(), 2);

  const AnnotationSnapshot frame3 = *session.step();
  ASSERT_EQ(frame3.objects.size(), 1u);
  EXPECT_EQ(frame3.objects[0].classId, 4);
  EXPECT_TRUE(frame3.written);
  const std::optional<AnnotationSnapshot> removed = session.removeBox(placed.box.id);
  EXPECT_TRUE(removed->objects.empty());
  EXPECT_FALSE(removed->annotated);

  const AnnotationSnapshot frame4 = *session.step();
  EXPECT_TRUE(frame4.boxes.empty());
  EXPECT_FALSE(frame4.written);
  WorldBox second = boxes[1];
  second.id = session.nextFreeId();
  const std::optional<AnnotationSnapshot> added = session.setBox(second);
  EXPECT_EQ(added->boxes.size(), 1u);
  EXPECT_TRUE(added->annotated);
  const AnnotationSnapshot frame5 = *session.step();
  ASSERT_EQ(frame5.boxes.size(), 1u);
  EXPECT_EQ(frame5.boxes[0].id, second.id);
  EXPECT_TRUE(frame5.written);
  EXPECT_FALSE(session.step()) << "maxFrames is 6";

  EXPECT_EQ(session.stopWriting().written, 2) << "frames 3 and 5";
  const AnnotationProject& project = session.project();
  EXPECT_TRUE(project.boxesAt(1).empty());
  EXPECT_EQ(project.boxesAt(2).size(), 1u);
  EXPECT_TRUE(project.boxesAt(3).empty());
  ASSERT_EQ(project.boxesAt(4).size(), 1u);
  EXPECT_EQ(project.boxesAt(4)[0].id, second.id);
  const io::DatasetReader reader(out);
  ASSERT_EQ(reader.frameCount(), 2);
  EXPECT_EQ(reader.read(0).objects[0].classId, 4);
  EXPECT_EQ(reader.read(1).objects[0].id, second.id);
}

TEST(AnnotationSession, AQueuedClickPlacesItsBoxBeforeItsFrameIsWritten) {
  const std::vector<WorldBox> boxes = orbitBoxes();
  const io::TumTrajectory truth = io::readTumTrajectory(orbit() / "groundtruth.txt");
  AnnotationSession session = openSession(groundTruthProject({}));
  const Eigen::Vector2i pixel = pixelOf(boxes[0], truth[2].pose, session.source().intrinsics());
  annotate::ClickRequest click;
  click.u = pixel.x();
  click.v = pixel.y();
  click.frame = 2;
  click.size = boxes[0].size;
  session.addClick(click);
  session.startWriting(hf::test::freshTempDir("queued") / "out", oneThread());
  const std::vector<AnnotationSnapshot> frames = stepAll(session);
  ASSERT_EQ(frames.size(), 6u);
  EXPECT_FALSE(frames[1].written);
  EXPECT_TRUE(frames[2].written);
  EXPECT_EQ(frames[2].objects.size(), 1u);
  EXPECT_EQ(session.stopWriting().written, 4);
}

TEST(AnnotationSession, SeekReadsTheFrameAskedForAndKeepsTheModel) {
  AnnotationProject project = groundTruthProject(orbitBoxes());
  project.every = 2;
  AnnotationSession session = openSession(project, 0);
  EXPECT_EQ(session.step()->frameIndex, 0);
  EXPECT_EQ(session.step()->frameIndex, 2);
  session.seek(1);
  const AnnotationSnapshot back = *session.step();
  EXPECT_EQ(back.frameIndex, 1) << "every counts from the frame sought";
  EXPECT_EQ(back.tracking.state, fusion::TrackingState::Tracked) << "the model is kept (not First)";
  EXPECT_TRUE(back.worldFromCamera.isApprox(*back.groundTruthPose));
  EXPECT_EQ(session.step()->frameIndex, 3);
  session.seek(20);
  EXPECT_EQ(session.step()->frameIndex, 20);
  EXPECT_EQ(session.step()->frameIndex, 22);
  EXPECT_EQ(session.current()->frameIndex, 22);
  EXPECT_EQ(session.current()->frameCount, 30);

  // Tracking goes on from the last pose after a seek a few frames ahead.
  AnnotationProject tracked = groundTruthProject(orbitBoxes());
  tracked.useGroundTruthPoses = false;
  tracked.tracking.photometricWeight = 0.0f;  // as AnnotationPipelineTest: depth alone at 160x120
  tracked.volume.pose.reset();                // around the boxes, as there
  AnnotationSession follow = openSession(tracked, 0);
  for (int i = 0; i < 3; ++i) ASSERT_TRUE(follow.step()->tracking.good()) << "frame " << i;
  follow.seek(4);
  const AnnotationSnapshot ahead = *follow.step();
  EXPECT_EQ(ahead.frameIndex, 4);
  EXPECT_TRUE(ahead.tracking.good()) << ahead.tracking.message;
  const io::TumTrajectory truth = io::readTumTrajectory(orbit() / "groundtruth.txt");
  EXPECT_LT((ahead.worldFromCamera.translation() - truth[4].pose.translation()).norm(), 0.05f);
}

// Holds every frame until close(): the queue depth is known at each moment.
class HoldingSink : public annotate::FrameSink {
 public:
  std::int64_t write(io::DatasetFrame frame, const Pose&) override {
    held_.push_back(std::move(frame));
    return std::int64_t(held_.size()) - 1;
  }
  void close() override {
    written_ += std::int64_t(held_.size());
    held_.clear();
  }
  std::int64_t framesWritten() const override { return written_; }
  std::int64_t framesQueued() const override { return std::int64_t(held_.size()); }
  std::string location() const override { return "held frames"; }

 private:
  std::vector<io::DatasetFrame> held_;
  std::int64_t written_ = 0;
};

TEST(AnnotationSession, WriterStatusCountsQueuedAndWrittenFrames) {
  AnnotationSession session = openSession(groundTruthProject(orbitBoxes()), 4);
  EXPECT_FALSE(session.writerStatus().active);
  HoldingSink sink;
  session.startWriting(sink);
  EXPECT_THROW(session.startWriting(sink), Error) << "already writing";
  for (std::int64_t i = 1; i <= 4; ++i) {
    const AnnotationSnapshot s = *session.step();
    EXPECT_TRUE(s.writer.active);
    EXPECT_EQ(s.writer.folder, "held frames");
    EXPECT_EQ(s.writer.queued, i);
    EXPECT_EQ(s.writer.written, 0);
  }
  const WriterStatus closed = session.stopWriting();
  EXPECT_FALSE(closed.active);
  EXPECT_EQ(closed.queued, 0);
  EXPECT_EQ(closed.written, 4);
  EXPECT_EQ(session.writerStatus().written, 4) << "the final status stays";

  // A dataset folder: everything handed over is on disk after stopWriting().
  AnnotationSession again = openSession(groundTruthProject(orbitBoxes()), 3);
  const fs::path out = hf::test::freshTempDir("status") / "out";
  again.startWriting(out, oneThread());
  for (std::int64_t i = 1; i <= 3; ++i) {
    const WriterStatus s = again.step()->writer;
    EXPECT_EQ(s.folder, out);
    EXPECT_LE(s.queued + s.written, i);
  }
  const WriterStatus done = again.stopWriting();
  EXPECT_EQ(done.written, 3);
  EXPECT_EQ(done.queued, 0);
  EXPECT_EQ(io::DatasetReader(out).frameCount(), 3);
}

TEST(AnnotationSession, ViewsNeedTheVolumeAndRenderTheModelFromAnyPose) {
  AnnotationSession session = openSession(groundTruthProject(orbitBoxes()), 3);
  EXPECT_THROW(session.volumeSize(), Error);
  EXPECT_THROW(session.mesh(), Error);
  stepAll(session);
  EXPECT_FLOAT_EQ(session.volumeSize(), 3.0f);
  EXPECT_TRUE(session.volumePose().translation().isApprox(Eigen::Vector3f(-1.5f, -1.5f, -0.5f)));
  const AnnotationSnapshot& last = *session.current();
  EXPECT_FALSE(last.model.vertices.empty()) << "the default model parts include the vertices";
  const fusion::RaycastImages view = session.render(annotate::test::TinyScene::viewFrom(120.0f), last.intrinsics);
  EXPECT_GT(view.hitCount(), 1000);
  EXPECT_FALSE(view.shaded.empty());
  EXPECT_GT(session.mesh().triangles.size(), 1000u);
  std::map<std::string, long> calls;
  for (const StageTiming& stage : session.timings()) calls[stage.name] = stage.calls;
  EXPECT_EQ(calls["read"], 3);
  EXPECT_EQ(calls["fusion"], 3);
  EXPECT_EQ(calls["mask"], 3);
}

TEST(AnnotationSession, TinyPresetMasksAgreeWithTheGenerators) {
  AnnotationProject project = groundTruthProject(orbitBoxes());
  project.volume.pose.reset();  // fitted to the boxes, as hf annotate does
  AnnotationSession session = openSession(project);
  const io::DatasetReader truth(syntheticFolder() / "dataset" / "tiny-orbit");
  double sum = 0.0;
  int pairs = 0;
  while (auto s = session.step()) {
    ASSERT_TRUE(s->annotated);
    const io::DatasetFrame expected = truth.read(s->frameIndex);
    for (const io::ObjectAnnotation& object : expected.objects) {
      std::int64_t pixels = 0;
      for (std::int64_t p = 0; p < expected.mask.pixelCount(); ++p) pixels += expected.mask.data()[p] == object.id;
      if (pixels < 30) continue;
      sum += annotate::test::maskIou(s->mask.mask, expected.mask, object.id);
      ++pairs;
      const io::ObjectAnnotation* ours = objectWithId(s->objects, object.id);
      ASSERT_NE(ours, nullptr) << "frame " << s->frameIndex << " object " << object.id;
      EXPECT_TRUE(ours->cameraFromObject.isApprox(object.cameraFromObject, 1e-3f));
    }
  }
  ASSERT_GT(pairs, 6);
  // As AnnotationPipelineTest: thin chair parts are lost at 160x120 with 2.3 cm voxels.
  EXPECT_GT(sum / pairs, 0.55);
}

TEST(AnnotationSession, ABadProjectIsRefusedBeforeAnythingRuns) {
  AnnotationProject project = groundTruthProject({});
  project.volume.voxels = 8;
  try {
    AnnotationSession session(io::openFrameSource(project.source), project, Device::cpu());
    FAIL() << "a volume of 8 voxels must be refused";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("voxels"), std::string::npos) << e.what();
    EXPECT_EQ(e.kind(), ErrorKind::BadInput);
  }
}

}  // namespace
}  // namespace hf::session
