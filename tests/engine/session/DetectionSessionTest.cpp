// DetectionSession: frames detected one step() at a time; options changed between frames
// hold from the next frame on without another tree upload; runDetection gives what a
// plain Detector loop over the same frames gives.

#include <gtest/gtest.h>

#include <filesystem>

#include "../detect/DetectTestSupport.h"
#include "TestSupport.h"
#include "hf/core/Error.h"
#include "hf/detect/DetectionJson.h"
#include "hf/session/DetectionSession.h"

namespace hf::session {
namespace {

using detect::test::Patch;

/// Frames held in memory: a file-like source (known count, seekable).
class MemorySource : public io::FrameSource {
 public:
  explicit MemorySource(std::vector<io::Frame> frames) : frames_(std::move(frames)) {}
  std::optional<io::Frame> next() override {
    if (position_ >= std::int64_t(frames_.size())) return std::nullopt;
    return frames_[std::size_t(position_++)];
  }
  std::optional<std::int64_t> frameCount() const override { return std::int64_t(frames_.size()); }
  void seek(std::int64_t index) override { position_ = index; }
  std::int64_t position() const override { return position_; }
  Intrinsics intrinsics() const override { return Intrinsics::kinectV1(); }
  bool hasGroundTruth() const override { return false; }
  io::SourceKind kind() const override { return io::SourceKind::Dataset; }
  std::string location() const override { return "memory"; }

 private:
  std::vector<io::Frame> frames_;
  std::int64_t position_ = 0;
};

detect::test::LeafSpec objectLeaf(int classId) {
  detect::test::LeafSpec leaf;
  leaf.classCounts = {10, 0, 0, 0};
  leaf.classCounts[std::size_t(classId)] = 90;
  leaf.offset = {0.0f, 0.0f, 0.2f};
  leaf.qx = 0.3f;
  return leaf;
}

/// Frame k: a big and a small patch (the small one has 40% of the votes); frame 2 has no depth.
std::vector<io::Frame> frames(int count) {
  std::vector<io::Frame> out;
  for (int k = 0; k < count; ++k) {
    io::Frame f;
    f.index = k;
    f.timestamp = k / 30.0;
    const Patch big{100 + 4 * k, 100, 124 + 4 * k, 124, 2.0f}, small{450, 300, 466, 316, 3.0f};
    if (k == 2)
      detect::test::patchFrame({}, f.color, f.depth);
    else
      detect::test::patchFrame({big, small}, f.color, f.depth);
    out.push_back(std::move(f));
  }
  return out;
}

std::vector<forest::Tree> forest() {
  return {detect::test::splitTree(objectLeaf(3), objectLeaf(1), objectLeaf(2), 0.5f)};
}

DetectionSession session(int frameCount, const DetectionSessionOptions& options = {}) {
  return DetectionSession(std::make_unique<MemorySource>(frames(frameCount)), forest(), Device::cpu(), options);
}

TEST(DetectionSession, ThresholdChangedBetweenFramesHoldsFromTheNextFrameWithoutATreeUpload) {
  DetectionSession s = session(4);
  const std::optional<DetectionSnapshot> first = s.step();
  ASSERT_TRUE(first);
  EXPECT_EQ(first->frameIndex, 0);
  EXPECT_EQ(first->found.detections.size(), 2u);
  EXPECT_EQ(first->threshold, 0.02f);
  s.setThreshold(0.5f);
  const std::optional<DetectionSnapshot> second = s.step();
  ASSERT_TRUE(second);
  EXPECT_EQ(second->frameIndex, 1);
  EXPECT_EQ(second->threshold, 0.5f);
  EXPECT_EQ(second->found.detections.size(), 1u);
  EXPECT_EQ(s.detector().treeUploads(), 1);
  EXPECT_EQ(s.framesDetected(), 2);
}

TEST(DetectionSession, DepthStrideAndOrientationSettersActAsANewDetectorWould) {
  DetectionSession s = session(2);
  s.setDepth(1);
  s.setStride(2);
  s.setOrientationMode(OrientationMode::Modal);
  const std::optional<DetectionSnapshot> shallow = s.step();
  ASSERT_TRUE(shallow);
  EXPECT_EQ(shallow->depth, 1);
  EXPECT_EQ(shallow->stride, 2);
  ASSERT_FALSE(shallow->found.detections.empty());
  EXPECT_EQ(shallow->found.detections[0].classId, 3);  // the root's class

  detect::DetectorOptions options;
  options.depth = 1;
  options.stride = 2;
  options.refineOrientation = false;
  detect::Detector fresh(forest(), options, Device::cpu());
  const io::Frame frame = frames(1)[0];
  const detect::FrameDetections expected = fresh.detect(frame.color, frame.depth, Intrinsics::kinectV1());
  EXPECT_EQ(detect::detectionsToJson(0, 0.0, shallow->found), detect::detectionsToJson(0, 0.0, expected));
  EXPECT_EQ(s.detector().treeUploads(), 1);

  // Bad values are refused at once and change nothing.
  EXPECT_THROW(s.setDepth(5), Error);
  EXPECT_THROW(s.setStride(0), Error);
  EXPECT_THROW(s.setThreshold(-0.1f), Error);
  EXPECT_THROW(s.setOrientationMode(OrientationMode::Refined, 0.0f), Error);
  EXPECT_EQ(s.detectorOptions().depth, 1);
  EXPECT_EQ(s.detectorOptions().stride, 2);
  EXPECT_FALSE(s.detectorOptions().refineOrientation);
}

TEST(DetectionSession, ProjectionsWhenAskedSeekAndTheEnd) {
  DetectionSession s = session(3);
  std::optional<DetectionSnapshot> a = s.step();
  ASSERT_TRUE(a);
  EXPECT_FALSE(a->houghAlongZ);
  EXPECT_TRUE(a->stageTimes.empty());
  s.setProjections(true);
  std::optional<DetectionSnapshot> b = s.step();
  ASSERT_TRUE(b && b->houghAlongZ && b->houghAlongY);
  EXPECT_EQ(b->houghAlongZ->height, b->houghAlongZ->geometry.ny);
  EXPECT_EQ(b->houghAlongY->height, b->houghAlongY->geometry.nz);
  EXPECT_EQ(b->houghAlongZ->mass, s.detector().houghProjection(detect::HoughView::AlongZ).mass);
  EXPECT_EQ(b->color.width(), 640);
  EXPECT_EQ(b->frameCount, 3);
  s.seek(0);
  EXPECT_EQ(s.framesToGo(), 3);
  std::optional<DetectionSnapshot> again = s.step();
  ASSERT_TRUE(again);
  EXPECT_EQ(again->frameIndex, 0);
  EXPECT_EQ(detect::detectionsToJson(0, 0.0, again->found), detect::detectionsToJson(0, 0.0, a->found));
  EXPECT_TRUE(s.step());
  EXPECT_TRUE(s.step());
  EXPECT_FALSE(s.step());
  EXPECT_FALSE(s.interrupted());
}

TEST(DetectionSession, RunDetectionGivesTheLinesOfAPlainDetectorLoop) {
  DetectionSessionOptions options;
  options.maxFrames = 4;
  options.stageTimes = true;
  DetectionSession s = session(5, options);
  std::vector<std::string> lines;
  const DetectionRunSummary summary =
      runDetection(s, [&](const DetectionSnapshot& f) { lines.push_back(detect::detectionsToJson(f.frameIndex, f.timestamp, f.found)); });
  EXPECT_EQ(summary.frames, 4);
  EXPECT_EQ(summary.framesWithoutDepth, 1);  // frame 2
  EXPECT_GT(summary.detectSeconds, 0.0);

  detect::Detector detector(forest(), {}, Device::cpu());
  const std::vector<io::Frame> all = frames(4);
  ASSERT_EQ(lines.size(), all.size());
  for (std::size_t k = 0; k < all.size(); ++k)
    EXPECT_EQ(lines[k], detect::detectionsToJson(all[k].index, all[k].timestamp,
                                                 detector.detect(all[k].color, all[k].depth, Intrinsics::kinectV1())));
  // Stage times: reading first (4 frames; the cap stops before a fifth read), then the detector's stages.
  const std::vector<StageTiming> stages = s.timings().stages();
  ASSERT_GE(stages.size(), 4u);
  EXPECT_EQ(stages[0].name, "reading");
  EXPECT_EQ(stages[0].calls, 4);
  EXPECT_EQ(stages[1].name, "preprocessing");
}

TEST(DetectionSession, RunDetectionWritesTheImagesOfEachFrame) {
  const std::filesystem::path folder = std::filesystem::path(HF_TEST_TMP) / "detection-session-images";
  std::filesystem::remove_all(folder);
  std::filesystem::create_directories(folder);
  DetectionSession s = session(2);
  DetectionRunOptions run;
  run.imageFolder = folder;
  const DetectionRunSummary summary = runDetection(s, {}, run);
  EXPECT_EQ(summary.frames, 2);
  for (const char* name : {"overlay-000000.png", "hough-000000.png", "hough-top-000001.png"})
    EXPECT_TRUE(std::filesystem::is_regular_file(folder / name)) << name;
}

TEST(DetectionSession, CancelStopsTheRun) {
  DetectionSession s = session(3);
  Progress progress;
  progress.cancel();
  EXPECT_THROW(runDetection(s, {}, {}, progress), Cancelled);
}

}  // namespace
}  // namespace hf::session
