// The annotation session's review and draft tools on the tiny synthetic preset (160x120,
// ground-truth poses): the project's intrinsics, a click fitted to a chair without adding
// it, refine, the per-box agreement of model and live depth, and re-writing frames
// already written with an edit that holds from an earlier frame.

#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "../annotate/AnnotateTestScene.h"
#include "../annotate/BoxFitTestSupport.h"
#include "TestSupport.h"
#include "hf/core/Error.h"
#include "hf/io/AtomicFile.h"
#include "hf/io/DatasetReader.h"
#include "hf/io/TumTrajectory.h"
#include "hf/session/AnnotationSession.h"
#include "hf/synth/SyntheticSequenceWriter.h"

namespace hf::session {
namespace {

namespace fs = std::filesystem;
using annotate::AnnotationProject;
using annotate::WorldBox;

const fs::path& orbit() {
  static const fs::path folder = [] {
    const fs::path out = hf::test::processTempDir("annotation-review-synth");
    fs::remove_all(out);
    synth::PresetOptions options;
    options.width = 160;
    options.height = 120;
    options.frames = 30;
    synth::SynthOutputOptions output;
    output.writerThreads = 1;
    synth::writeSyntheticDataset(synth::makePreset("tiny", options), out, output, Progress());
    return out / "tum" / "tiny-orbit";
  }();
  return folder;
}

std::vector<WorldBox> trueBoxes() { return annotate::readBoxesFile(orbit() / "boxes.json"); }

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

AnnotationSession openSession(const AnnotationProject& project, std::int64_t maxFrames) {
  AnnotationSessionOptions options;
  options.maxFrames = maxFrames;
  return AnnotationSession(io::openFrameSource(project.source), project, Device::cpu(), options);
}

io::DatasetWriter::Options oneThread() {
  io::DatasetWriter::Options options;
  options.threads = 1;
  return options;
}

// The model pixel of box `box`'s object nearest its centre in the snapshot's model view.
Eigen::Vector2i clickOn(const AnnotationSnapshot& s, const WorldBox& box) {
  Image<std::uint16_t> ids(s.mask.mask.width(), s.mask.mask.height(), 0);
  for (std::int64_t p = 0; p < ids.pixelCount(); ++p) ids.data()[p] = s.mask.mask.data()[p] == box.id ? box.id : 0;
  return annotate::test::pixelOnObject(ids, box, s.worldFromCamera, s.intrinsics);
}

TEST(AnnotationSessionReview, TheProjectsIntrinsicsAreUsed) {
  AnnotationProject project = groundTruthProject(trueBoxes());
  Intrinsics corrected = io::openFrameSource(project.source)->intrinsics();
  corrected.fx *= 1.08f;
  corrected.fy *= 1.08f;
  project.intrinsics = corrected;
  AnnotationSession session = openSession(project, 2);
  AnnotationSession plain = openSession(groundTruthProject(trueBoxes()), 2);
  session.step();
  plain.step();
  const AnnotationSnapshot a = *session.step(), b = *plain.step();
  EXPECT_FLOAT_EQ(a.intrinsics.fx, corrected.fx);
  EXPECT_FLOAT_EQ(session.project().intrinsics->fx, corrected.fx);
  EXPECT_NE(a.intrinsics.fx, b.intrinsics.fx);
  EXPECT_LT(annotate::test::maskIou(a.mask.mask, b.mask.mask, 1), 0.95) << "the model is made with them";

  Intrinsics wrongSize = corrected;
  wrongSize.width = 80;
  wrongSize.height = 60;
  wrongSize.cx = 39.5f;
  wrongSize.cy = 29.5f;
  project.intrinsics = wrongSize;
  EXPECT_THROW(openSession(project, 1), Error);
}

TEST(AnnotationSessionReview, AClickFitsABoxToTheChairWithoutAddingItAndItsMasksMatchTheTrueBoxs) {
  const std::vector<WorldBox> truth = trueBoxes();
  const WorldBox& chair = truth[0];
  AnnotationSession reference = openSession(groundTruthProject({chair}), 30);
  AnnotationSession session = openSession(groundTruthProject({}), 30);
  std::vector<AnnotationSnapshot> expected;
  for (int i = 0; i < 10; ++i) {
    expected.push_back(*reference.step());
    session.step();
  }
  const Eigen::Vector2i pixel = clickOn(expected.back(), chair);
  ASSERT_GE(pixel.x(), 0);
  const annotate::PlacementResult draft = session.proposeBoxAtClick(pixel.x(), pixel.y(), chair.classId);
  EXPECT_TRUE(draft.fitted);
  EXPECT_EQ(draft.box.id, 1);
  EXPECT_TRUE(session.current()->boxes.empty()) << "a proposal adds nothing";
  EXPECT_TRUE(session.project().edits.empty());
  EXPECT_LT(annotate::test::yawDifference(draft.box, chair, annotate::test::kBoxYawSymmetry), 10.0f)
      << annotate::test::yawDegrees(draft.box) << " vs " << annotate::test::yawDegrees(chair);
  Eigen::Vector3f size = chair.size;
  if (annotate::test::yawDifference(draft.box, chair, 180.0f) > 45.0f) std::swap(size.x(), size.y());
  EXPECT_LT((draft.box.size - size).cwiseAbs().maxCoeff(), 0.10f) << draft.box.size.transpose() << " vs "
                                                                   << size.transpose();
  // Accepted (r): its masks over 20 frames against those of the generator's box.
  session.setBox(draft.box);
  double sum = 0.0;
  int frames = 0;
  for (std::size_t i = 10; i < 30; ++i) {
    const AnnotationSnapshot s = i == 10 ? *session.current() : *session.step();
    const AnnotationSnapshot r = i == 10 ? expected.back() : *reference.step();
    ASSERT_EQ(s.frameIndex, r.frameIndex);
    const double iou = annotate::test::maskIou(s.mask.mask, r.mask.mask, chair.id);
    EXPECT_GT(iou, 0.7) << "frame " << s.frameIndex;
    sum += iou;
    ++frames;
  }
  EXPECT_EQ(frames, 20);
  EXPECT_GE(sum / frames, 0.8);

  // With a size it is the thesis's placement, still not added.
  const annotate::PlacementResult sized = session.proposeBoxAtClick(pixel.x(), pixel.y(), 2, chair.size, 5);
  EXPECT_FALSE(sized.fitted);
  EXPECT_EQ(sized.box.id, 5);
  EXPECT_TRUE(sized.box.size.isApprox(chair.size));
  EXPECT_EQ(session.current()->boxes.size(), 1u);
}

TEST(AnnotationSessionReview, RefineBringsADisplacedBoxBackOntoTheModel) {
  const WorldBox chair = trueBoxes()[0];
  AnnotationSession session = openSession(groundTruthProject({}), 12);
  while (session.step()) {
  }
  WorldBox rough = chair;
  rough.worldFromObject.translation() += Eigen::Vector3f(0.08f, 0.06f, 0.0f);
  rough.worldFromObject.linear() =
      Eigen::AngleAxisf(0.26f, Eigen::Vector3f::UnitZ()).matrix() * chair.worldFromObject.linear();
  const annotate::RefineResult refined = session.refineBox(rough);
  const float before = (annotate::boxCentreWorld(rough) - annotate::boxCentreWorld(chair)).head<2>().norm();
  const float after = (annotate::boxCentreWorld(refined.box) - annotate::boxCentreWorld(chair)).head<2>().norm();
  EXPECT_LT(after, 0.04f) << "from " << before;
  EXPECT_LT(annotate::test::yawDifference(refined.box, chair, annotate::test::kBoxYawSymmetry), 5.0f);
  EXPECT_GT(refined.fitness, 0.9f);
  EXPECT_GT(refined.rmse, 0.0f);
  EXPECT_TRUE(session.project().edits.empty()) << "refine adds nothing";
}

TEST(AnnotationSessionReview, ABoxMovedOffItsObjectHasLowAgreement) {
  const std::vector<WorldBox> truth = trueBoxes();
  WorldBox away = truth[0];
  away.worldFromObject.translation() += Eigen::Vector3f(0.0f, 0.0f, 0.95f);  // into the free air above it
  AnnotationSession session = openSession(groundTruthProject({truth[0]}), 8);
  AnnotationSnapshot last;
  while (auto s = session.step()) last = std::move(*s);
  ASSERT_EQ(last.agreement.size(), 1u);
  // At 160x120 the silhouette pixels (the TSDF widens them, the live depth lies behind)
  // are a large part of a chair's mask: measured 0.71.
  EXPECT_GT(last.agreement[0], 0.6f);
  EXPECT_FLOAT_EQ(last.minAgreement, last.agreement[0]);
  const AnnotationSnapshot moved = *session.setBox(away);
  ASSERT_EQ(moved.agreement.size(), 1u);
  ASSERT_GE(moved.mask.objects[0].visibleFraction, session.project().mask.minVisibleFraction) << "still in view";
  EXPECT_LT(moved.agreement[0], 0.2f);
  EXPECT_LT(moved.minAgreement, 0.2f);
}

TEST(AnnotationSessionReview, AnEditFromAnEarlierFrameRewritesChosenFramesOnly) {
  const std::vector<WorldBox> truth = trueBoxes();
  WorldBox moved = truth[0];
  moved.worldFromObject.translation() += Eigen::Vector3f(0.15f, 0.0f, 0.0f);
  const fs::path out = hf::test::freshTempDir("rewrite") / "out";
  AnnotationSession session = openSession(groundTruthProject(truth), 6);
  session.startWriting(out, oneThread());
  while (session.step()) {
  }
  while (session.writerStatus().queued > 0) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  EXPECT_EQ(session.writtenFrames(), (std::vector<std::int64_t>{0, 1, 2, 3, 4, 5}));
  auto bytes = [&](int frame, const char* suffix) {
    return io::readFileBytes(out / ("frame-00000" + std::to_string(frame) + suffix));
  };
  std::vector<std::vector<std::uint8_t>> masks, jsons;
  for (int i = 0; i < 6; ++i) masks.push_back(bytes(i, ".mask.png")), jsons.push_back(bytes(i, ".json"));

  // The edit holds from frame 0; the current frame (5) is re-annotated with it.
  const std::optional<AnnotationSnapshot> edited = session.setBoxFrom(0, moved);
  ASSERT_TRUE(edited);
  bool holds = false;
  for (const WorldBox& box : session.project().boxesAt(0))
    holds = holds || (box.id == moved.id && box.worldFromObject.isApprox(moved.worldFromObject));
  EXPECT_TRUE(holds) << "the edit holds at frame 0";
  // While writing is active, then the rest after stopWriting.
  EXPECT_EQ(session.rewrite({0, 1}), 2);
  session.stopWriting();
  EXPECT_EQ(session.rewrite({2}), 1);

  const io::DatasetReader reader(out);
  const Pose camera0 = io::readTumTrajectory(orbit() / "groundtruth.txt")[0].pose;
  for (int i = 0; i < 6; ++i) {
    const bool rewritten = i <= 2;
    EXPECT_EQ(bytes(i, ".mask.png") != masks[std::size_t(i)], rewritten) << "mask of frame " << i;
    EXPECT_EQ(bytes(i, ".json") != jsons[std::size_t(i)], rewritten) << "JSON of frame " << i;
    const io::DatasetFrame frame = reader.read(i);
    const io::ObjectAnnotation* object = nullptr;
    for (const auto& o : frame.objects)
      if (o.id == moved.id) object = &o;
    ASSERT_NE(object, nullptr) << "frame " << i;
    const WorldBox& expected = rewritten ? moved : truth[0];
    if (i == 0) {
      EXPECT_TRUE(object->cameraFromObject.isApprox(camera0.inverse() * expected.worldFromObject, 1e-4f));
    }
  }
  // A failed rewrite (frame 9 was never written) leaves the old files.
  const auto mask0 = bytes(0, ".mask.png"), json0 = bytes(0, ".json");
  WorldBox again = moved;
  again.worldFromObject.translation() += Eigen::Vector3f(0.1f, 0.0f, 0.0f);
  session.setBoxFrom(0, again);
  EXPECT_THROW(session.rewrite({0, 9}), Error);
  EXPECT_EQ(bytes(0, ".mask.png"), mask0);
  EXPECT_EQ(bytes(0, ".json"), json0);
  // A cancelled one too.
  Progress cancelled;
  cancelled.cancel();
  EXPECT_THROW(session.rewrite({0}, cancelled), Cancelled);
  EXPECT_EQ(bytes(0, ".json"), json0);
}

}  // namespace
}  // namespace hf::session
