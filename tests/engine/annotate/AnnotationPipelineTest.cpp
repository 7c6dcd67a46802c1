// The annotation pipeline on a small synthetic TUM sequence with Kinect noise: masks
// against the generator's exact masks, poses, appending and refusing, a failing writer
// mid-run, cancelling, click parsing and one-click placement.

#include "hf/annotate/AnnotationPipeline.h"
#include "hf/session/AnnotateSource.h"
#include "hf/annotate/BopExport.h"

#include <gtest/gtest.h>
#include <sys/resource.h>

#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstring>
#include <thread>

#include "AnnotateTestScene.h"
#include "TestSupport.h"
#include "hf/core/Error.h"
#include "hf/io/DatasetReader.h"
#include "hf/io/FrameSource.h"
#include "hf/io/TumTrajectory.h"
#include "hf/synth/SyntheticSequenceWriter.h"

namespace hf::annotate {
namespace {

namespace fs = std::filesystem;

// The tiny preset at 160x120, 30 frames per sequence (2 degrees a frame: slow enough to
// track), generated once per test binary; the tests annotate the first six.
const fs::path& syntheticFolder() {
  static const fs::path folder = [] {
    const fs::path out = hf::test::processTempDir("annotate-pipeline-synth");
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

AnnotationProject projectFor(const std::string& sequence, bool groundTruthPoses) {
  AnnotationProject project;
  project.source = (syntheticFolder() / "tum" / sequence).string();
  project.volume.size = 3.0f;
  project.volume.voxels = 128;
  project.useGroundTruthPoses = groundTruthPoses;
  for (const WorldBox& box : readBoxesFile(syntheticFolder() / "tum" / sequence / "boxes.json")) project.setBox(0, box);
  return project;
}

struct RunResult {
  AnnotationSummary summary;
  fs::path out;
};

constexpr int kFrames = 6;

io::DatasetWriter::Options writerOptions() {
  io::DatasetWriter::Options options;
  options.threads = 1;
  options.queueCapacity = 2;
  return options;
}

RunResult annotateInto(const fs::path& out, AnnotationProject project, bool append = false, AnnotationRun run = {}) {
  run.maxFrames = kFrames;
  const auto source = io::openFrameSource(project.source);
  io::DatasetWriter::Options options = writerOptions();
  options.append = append;
  DatasetSink sink(out, io::DatasetInfo{source->intrinsics(), 0.001}, options);
  return RunResult{session::annotateSource(*source, project, sink, Device::cpu(), run), out};
}

double meanIou(const fs::path& annotated, const fs::path& truth) {
  const io::DatasetReader ours(annotated), theirs(truth);
  EXPECT_EQ(ours.frameCount(), kFrames);
  double sum = 0;
  int n = 0;
  for (std::int64_t i = 0; i < ours.frameCount(); ++i) {
    const io::DatasetFrame a = ours.read(i), b = theirs.read(i);
    for (const io::ObjectAnnotation& object : b.objects) {
      std::int64_t pixels = 0;
      for (std::int64_t p = 0; p < b.mask.pixelCount(); ++p) pixels += b.mask.data()[p] == object.id;
      if (pixels < 30) continue;
      sum += test::maskIou(a.mask, b.mask, object.id);
      ++n;
    }
  }
  EXPECT_GT(n, 0);
  return n ? sum / n : 0.0;
}

TEST(AnnotationPipeline, GroundTruthPosesGiveMasksCloseToTheGenerators) {
  const RunResult run = annotateInto(hf::test::freshTempDir("gt") / "out", projectFor("tiny-orbit", true));
  EXPECT_EQ(run.summary.framesRead, 6);
  EXPECT_EQ(run.summary.framesWritten, 6);
  EXPECT_EQ(run.summary.framesLost, 0);
  EXPECT_GT(run.summary.objectsWritten, 6);
  // At 160x120 with 2.3 cm voxels thin chair parts are lost and noise speckles the
  // edges; the accuracy figures of docs/annotate.md come from hf_bench_annotate at 640x480.
  EXPECT_GT(meanIou(run.out, syntheticFolder() / "dataset" / "tiny-orbit"), 0.55);
  // Objects carry their pose and visible fraction; camera poses are written beside.
  const io::DatasetReader reader(run.out);
  const io::DatasetFrame first = reader.read(0);
  ASSERT_FALSE(first.objects.empty());
  EXPECT_GT(first.objects[0].visibleFraction, 0.0f);
  const io::TumTrajectory poses = io::readTumTrajectory(run.out / kCameraPosesFileName);
  const io::TumTrajectory truth = io::readTumTrajectory(syntheticFolder() / "tum" / "tiny-orbit" / "groundtruth.txt");
  ASSERT_EQ(poses.size(), 6u);
  EXPECT_TRUE(poses[3].pose.isApprox(truth[3].pose, 1e-4f));
}

// With ground-truth poses the volume shrinks to the boxes (smaller voxels where the
// masks are decided) and the truncation follows the sensor noise at the boxes' distance
// (docs/annotate.md, "Measured": +0.007 IoU on the far office sequence, +0.008 near).
TEST(AnnotationPipeline, GroundTruthPosesFitTheVolumeAndTruncationToTheBoxes) {
  AnnotationProject project;
  project.volume.size = 2.0f;
  project.volume.voxels = 128;
  project.useGroundTruthPoses = true;
  Pose a = Pose::Identity(), b = Pose::Identity();
  a.translation() = Eigen::Vector3f(0.3f, -0.2f, 0.0f);
  b.translation() = Eigen::Vector3f(0.0f, 0.1f, 0.0f);
  b.linear() = Eigen::AngleAxisf(0.5f, Eigen::Vector3f::UnitZ()).toRotationMatrix();
  project.setBox(0, WorldBox{1, 1, "", a, Eigen::Vector3f(0.4f, 0.4f, 0.8f)});
  project.setBox(0, WorldBox{2, 1, "", b, Eigen::Vector3f(0.3f, 0.5f, 0.5f)});
  Pose near = Pose::Identity(), far = Pose::Identity();
  near.translation() = Eigen::Vector3f(0.1f, -1.2f, 0.4f);
  far.translation() = Eigen::Vector3f(0.1f, -3.0f, 1.5f);

  const AnnotatorOptions fitted = annotatorOptionsFor(project, near);
  // The boxes span 0.8 m in z (the widest): 0.8 + 2 margins.
  EXPECT_NEAR(fitted.fusion.volumeSize, 0.8f + 2.0f * kFittedVolumeMargin, 1e-4f);
  EXPECT_EQ(fitted.fusion.voxelsPerSide, 128);
  for (const BoxEdit& edit : project.edits)  // every box corner lies inside, with the margin
    for (int corner = 0; corner < 8; ++corner) {
      const WorldBox& box = edit.box;
      const Eigen::Vector3f local(corner & 1 ? 0.5f * box.size.x() : -0.5f * box.size.x(),
                                  corner & 2 ? 0.5f * box.size.y() : -0.5f * box.size.y(), corner & 4 ? box.size.z() : 0.0f);
      const Eigen::Vector3f inVolume = fitted.fusion.volumePose.value().inverse() * (box.worldFromObject * local);
      EXPECT_GE(inVolume.minCoeff(), kFittedVolumeMargin - 1e-4f);
      EXPECT_LE(inVolume.maxCoeff(), fitted.fusion.volumeSize - kFittedVolumeMargin + 1e-4f);
    }
  // Near (about 1 m): the noise is below the 1 cm floor; far (about 3 m): twice the noise.
  EXPECT_FLOAT_EQ(fitted.minTruncation, 0.01f);
  const AnnotatorOptions farOptions = annotatorOptionsFor(project, far);
  const float farDistance = (boxCentreWorld(project.edits[0].box) - far.translation()).norm();
  EXPECT_NEAR(farOptions.minTruncation, 2.0f * kinectDepthSigma(farDistance), 1e-6f);
  EXPECT_GT(farOptions.minTruncation, 0.025f);
  EXPECT_NEAR(kinectDepthSigma(2.3f), 0.0012f + 0.0019f * 1.9f * 1.9f, 1e-7f);
  // Fusion gets that truncation: 2 voxels of 0.86 cm are less than the far floor.
  Annotator annotator(Intrinsics{100.0f, 100.0f, 79.5f, 59.5f, 160, 120}, farOptions, Device::cpu());
  EXPECT_NEAR(annotator.fusion().options().truncation, farOptions.minTruncation, 1e-6f);

  // Tracking, a run with clicks and a project's volume pose keep the project's volume.
  AnnotationProject tracked = project;
  tracked.useGroundTruthPoses = false;
  EXPECT_FLOAT_EQ(annotatorOptionsFor(tracked, near).fusion.volumeSize, 2.0f);
  EXPECT_FLOAT_EQ(annotatorOptionsFor(tracked, far).minTruncation, 0.01f);
  EXPECT_FLOAT_EQ(annotatorOptionsFor(project, near, false).fusion.volumeSize, 2.0f);
  AnnotationProject placed = project;
  placed.volume.pose = Pose::Identity();
  EXPECT_FLOAT_EQ(annotatorOptionsFor(placed, near).fusion.volumeSize, 2.0f);
  // A box larger than the project's volume: the project's size is the most.
  project.setBox(0, WorldBox{3, 1, "", a, Eigen::Vector3f(3.0f, 0.4f, 0.4f)});
  EXPECT_FLOAT_EQ(annotatorOptionsFor(project, near).fusion.volumeSize, 2.0f);
}

TEST(AnnotationPipeline, TrackedPosesFollowTheGroundTruth) {
  // Depth alone: at 160x120 this view's depth pairs sit right at the 20 % inlier rule
  // (2985 of the 2982 needed at frame 1), and the photometric term's pose, with a lower
  // depth residual but 10 pairs fewer, falls under it. PhotometricTrackingTest and
  // hf_bench_annotate cover the photometric term at 320x240 and 640x480.
  AnnotationProject project = projectFor("tiny-orbit", false);
  project.tracking.photometricWeight = 0.0f;
  const RunResult run = annotateInto(hf::test::freshTempDir("tracked") / "out", project);
  EXPECT_EQ(run.summary.framesWritten + run.summary.framesLost, 6);
  EXPECT_GE(run.summary.framesWritten, 5);
  const io::TumTrajectory poses = io::readTumTrajectory(run.out / kCameraPosesFileName);
  const io::TumTrajectory truth = io::readTumTrajectory(syntheticFolder() / "tum" / "tiny-orbit" / "groundtruth.txt");
  for (const io::TimedPose& p : poses)
    EXPECT_LT((p.pose.translation() - truth[std::size_t(p.timestamp)].pose.translation()).norm(), 0.05f);
}

TEST(AnnotationPipeline, RefusesAnotherDatasetUnlessAppending) {
  const fs::path out = hf::test::freshTempDir("append") / "out";
  annotateInto(out, projectFor("tiny-orbit", true));
  EXPECT_THROW(annotateInto(out, projectFor("tiny-walk", true)), Error);
  const RunResult again = annotateInto(out, projectFor("tiny-walk", true), true);
  EXPECT_EQ(again.summary.framesWritten, 6);
  EXPECT_EQ(io::DatasetReader(out).frameCount(), 12);
  EXPECT_EQ(io::readTumTrajectory(out / kCameraPosesFileName).size(), 12u);
}

// Passes frames to a dataset until `failAfter` frames, then fails like a full disk.
class FailingSink : public FrameSink {
 public:
  FailingSink(const fs::path& folder, const Intrinsics& k, int failAfter)
      : inner_(folder, io::DatasetInfo{k, 0.001}, writerOptions()), failAfter_(failAfter) {}
  std::int64_t write(io::DatasetFrame frame, const Pose& pose) override {
    if (writes_++ >= failAfter_) throw Error("cannot write frame-000009.color.png: No space left on device");
    return inner_.write(std::move(frame), pose);
  }
  void close() override { inner_.close(); }
  std::int64_t framesWritten() const override { return inner_.framesWritten(); }
  std::int64_t framesQueued() const override { return inner_.framesQueued(); }
  std::string location() const override { return inner_.location(); }

 private:
  DatasetSink inner_;
  int failAfter_;
  int writes_ = 0;
};

TEST(AnnotationPipeline, AFailingWriterStopsWithAClearErrorAndKeepsTheFramesWritten) {
  const fs::path out = hf::test::freshTempDir("full") / "out";
  AnnotationProject project = projectFor("tiny-orbit", true);
  const auto source = io::openFrameSource(project.source);
  FailingSink sink(out, source->intrinsics(), 3);
  try {
    AnnotationRun run;
    run.maxFrames = kFrames;
    session::annotateSource(*source, project, sink, Device::cpu(), run);
    FAIL() << "the writer failure must stop the run";
  } catch (const Error& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("No space left on device"), std::string::npos) << message;
    EXPECT_NE(message.find("3 frames written"), std::string::npos) << message;
  }
  const io::DatasetReader reader(out);
  ASSERT_EQ(reader.frameCount(), 3);
  for (std::int64_t i = 0; i < 3; ++i) EXPECT_NO_THROW(reader.read(i));
}

// Makes the kernel refuse to grow any file of this process beyond `bytes` (RLIMIT_FSIZE,
// with SIGXFSZ ignored so that write() fails with EFBIG instead of killing the process):
// what a full disk does to the writer's files, without a real filesystem to fill.
// Restores the limit and the signal's disposition when it goes out of scope.
class FileSizeLimit {
 public:
  FileSizeLimit() {
    ::getrlimit(RLIMIT_FSIZE, &saved_);
    previousHandler_ = std::signal(SIGXFSZ, SIG_IGN);
  }
  ~FileSizeLimit() {
    ::setrlimit(RLIMIT_FSIZE, &saved_);
    std::signal(SIGXFSZ, previousHandler_);
  }
  FileSizeLimit(const FileSizeLimit&) = delete;
  FileSizeLimit& operator=(const FileSizeLimit&) = delete;
  bool limitTo(rlim_t bytes) {
    rlimit limit = saved_;
    limit.rlim_cur = bytes;
    return ::setrlimit(RLIMIT_FSIZE, &limit) == 0;
  }

 private:
  rlimit saved_{};
  void (*previousHandler_)(int) = SIG_DFL;
};

TEST(AnnotationPipeline, AFileSystemThatFillsUpMidRunStopsWithAClearErrorAndLeavesOnlyCompleteFrames) {
  const fs::path out = hf::test::freshTempDir("fsize") / "out";
  AnnotationProject project = projectFor("tiny-orbit", true);
  const auto source = io::openFrameSource(project.source);
  DatasetSink sink(out, io::DatasetInfo{source->intrinsics(), 0.001}, writerOptions());
  FileSizeLimit limit;
  AnnotationRun run;
  run.maxFrames = kFrames;
  int seen = 0;
  bool limited = false;
  run.onFrame = [&](const AnnotatedFrame&) {
    if (++seen != 3) return;
    // Once the first three frames are on disk, no file may grow past 4 KiB (a colour PNG
    // of a frame is 57 KiB): the fourth frame's first file fails half-way.
    for (int wait = 0; wait < 1000 && sink.framesWritten() < 3; ++wait)
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    limited = limit.limitTo(4096);
  };
  std::string message;
  try {
    session::annotateSource(*source, project, sink, Device::cpu(), run);
  } catch (const Error& e) {
    message = e.what();
  }
  ASSERT_TRUE(limited) << "could not lower RLIMIT_FSIZE";
  ASSERT_FALSE(message.empty()) << "a write failure must stop the run";
  EXPECT_NE(message.find("frame-000003.color.png"), std::string::npos) << message;
  EXPECT_NE(message.find(std::strerror(EFBIG)), std::string::npos) << message;
  EXPECT_NE(message.find("the 3 frames written to " + out.string() + " are complete"), std::string::npos) << message;
  // Frames 0-2 are complete and readable; nothing of later frames, no temporary files.
  const io::DatasetReader reader(out);
  ASSERT_EQ(reader.frameCount(), 3);
  for (std::int64_t i = 0; i < 3; ++i) {
    const io::DatasetFrame frame = reader.read(i);
    EXPECT_EQ(frame.color.width(), source->intrinsics().width);
    EXPECT_EQ(frame.mask.width(), source->intrinsics().width);
    EXPECT_FALSE(frame.objects.empty());
  }
  for (const fs::directory_entry& entry : fs::directory_iterator(out)) {
    const std::string name = entry.path().filename().string();
    EXPECT_EQ(name.find(".tmp"), std::string::npos) << "a temporary file is left: " << name;
    EXPECT_FALSE(name.starts_with("frame-000003") || name.starts_with("frame-000004") || name.starts_with("frame-000005"))
        << "part of an incomplete frame is left: " << name;
  }
  EXPECT_EQ(io::readTumTrajectory(out / kCameraPosesFileName).size(), 3u) << "the complete frames keep their poses";
}

TEST(AnnotationPipeline, CancellingKeepsTheFramesWritten) {
  const fs::path out = hf::test::freshTempDir("cancel") / "out";
  Progress progress;
  AnnotationRun run;
  run.maxFrames = kFrames;
  int seen = 0;
  run.onFrame = [&](const AnnotatedFrame&) {
    if (++seen == 2) progress.cancel();
  };
  AnnotationProject project = projectFor("tiny-orbit", true);
  const auto source = io::openFrameSource(project.source);
  DatasetSink sink(out, io::DatasetInfo{source->intrinsics(), 0.001}, writerOptions());
  EXPECT_THROW(session::annotateSource(*source, project, sink, Device::cpu(), run, progress), Cancelled);
  EXPECT_EQ(io::DatasetReader(out).frameCount(), 2);
}

TEST(AnnotationPipeline, ClicksParseAsPixelAndOptionalFrame) {
  const ClickRequest plain = parseClick("320,240");
  EXPECT_EQ(plain.u, 320);
  EXPECT_EQ(plain.v, 240);
  EXPECT_EQ(plain.frame, 0);
  const ClickRequest atFrame = parseClick("12,7@15");
  EXPECT_EQ(atFrame.u, 12);
  EXPECT_EQ(atFrame.v, 7);
  EXPECT_EQ(atFrame.frame, 15);
  EXPECT_EQ(atFrame.classId, 1) << "the rest keeps its defaults";
  for (const char* bad : {"middle", "1,2,3", "-1,5", "4,5@-2", "4,5@", "4,5@6x", ""}) {
    try {
      parseClick(bad);
      ADD_FAILURE() << "'" << bad << "' is no click";
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(std::string("'") + bad + "' is not a pixel"), std::string::npos) << e.what();
    }
  }
}

TEST(AnnotationPipeline, AClickPlacesABoxFromItsFrameOn) {
  AnnotationProject project = projectFor("tiny-orbit", true);
  project.edits.clear();
  // Where chair 1's centre is seen in frame 2.
  const io::TumTrajectory truth = io::readTumTrajectory(syntheticFolder() / "tum" / "tiny-orbit" / "groundtruth.txt");
  const std::vector<WorldBox> boxes = readBoxesFile(syntheticFolder() / "tum" / "tiny-orbit" / "boxes.json");
  const Eigen::Vector3f c = truth[2].pose.inverse() * boxCentreWorld(boxes[0]);
  const Intrinsics k = io::openFrameSource(project.source)->intrinsics();
  float u = 0, v = 0;
  k.project(c.x(), c.y(), c.z(), u, v);
  AnnotationRun run;
  run.maxFrames = kFrames;
  ClickRequest click;
  click.u = int(u + 0.5f);
  click.v = int(v + 0.5f);
  click.frame = 2;
  click.classId = 4;
  click.size = boxes[0].size;
  run.clicks.push_back(click);
  const fs::path out = hf::test::freshTempDir("click") / "out";
  const auto source = io::openFrameSource(project.source);
  DatasetSink sink(out, io::DatasetInfo{k, 0.001}, writerOptions());
  const AnnotationSummary summary = session::annotateSource(*source, project, sink, Device::cpu(), run);
  EXPECT_EQ(summary.framesWritten, 4) << "frames 0 and 1 have no box yet";
  ASSERT_EQ(project.boxesAt(2).size(), 1u);
  EXPECT_EQ(project.boxesAt(2)[0].classId, 4);
  EXPECT_TRUE(project.boxesAt(1).empty());
  const io::DatasetFrame first = io::DatasetReader(out).read(0);
  ASSERT_EQ(first.objects.size(), 1u);
  EXPECT_EQ(first.objects[0].classId, 4);
}

}  // namespace
}  // namespace hf::annotate
