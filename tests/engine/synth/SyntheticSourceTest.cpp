// The synthetic source against what hf synth writes for the same preset: the same
// sensor frames, poses, boxes and annotation, and seeking, naming sequences and errors.

#include "hf/synth/SyntheticSource.h"

#include <gtest/gtest.h>

#include <fstream>
#include <functional>

#include "TestSupport.h"
#include "hf/core/Error.h"
#include "hf/io/DatasetReader.h"
#include "hf/io/DepthConversion.h"
#include "hf/io/ObjectAnnotationJson.h"
#include "hf/io/TumSource.h"
#include "hf/synth/BoxesFile.h"
#include "hf/synth/SceneFile.h"
#include "hf/synth/SyntheticSequenceWriter.h"

namespace hf::synth {
namespace {

std::string errorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return {};
}

// hf synth --preset tiny, written once for the suite.
class SyntheticSourceVsWriter : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    out_ = test::processTempDir("synthetic-source-tiny");
    std::filesystem::remove_all(out_);
    SynthOutputOptions options;
    options.writerThreads = 1;
    writeSyntheticDataset(makePreset("tiny", PresetOptions{}), out_, options, Progress());
  }
  static void TearDownTestSuite() { std::filesystem::remove_all(out_); }
  static std::filesystem::path out_;
};
std::filesystem::path SyntheticSourceVsWriter::out_;

TEST_F(SyntheticSourceVsWriter, FramesEqualTheTumFilesAfterThePngRoundTrip) {
  for (const char* name : {"tiny-orbit", "tiny-walk"}) {
    SCOPED_TRACE(name);
    const auto source = SyntheticSource::fromPreset("tiny", PresetOptions{}, name);
    io::TumSource tum(out_ / "tum" / name);
    ASSERT_EQ(source->frameCount(), tum.frameCount());
    EXPECT_EQ(source->intrinsics(), tum.intrinsics());
    EXPECT_TRUE(source->hasGroundTruth());
    for (std::int64_t i = 0; i < *source->frameCount(); ++i) {
      SCOPED_TRACE(i);
      const auto rendered = source->next();
      const auto written = tum.next();
      ASSERT_TRUE(rendered && written);
      EXPECT_EQ(rendered->index, i);
      EXPECT_EQ(rendered->color, written->color);
      EXPECT_EQ(io::depthImageToUnits(rendered->depth, io::kTumMetresPerUnit),
                io::depthImageToUnits(written->depth, io::kTumMetresPerUnit));
      EXPECT_NEAR(rendered->timestamp, written->timestamp, 1e-6);
      ASSERT_TRUE(rendered->groundTruthPose && written->groundTruthPose);
      EXPECT_TRUE(rendered->groundTruthPose->isApprox(*written->groundTruthPose, 1e-4f));
    }
    EXPECT_FALSE(source->next().has_value());
  }
}

TEST_F(SyntheticSourceVsWriter, BoxesMaskAndObjectsEqualTheGenerators) {
  const auto source = SyntheticSource::fromPreset("tiny", PresetOptions{}, "tiny-orbit");
  const std::vector<WorldBox> boxes = readBoxesFile(out_ / "tum" / "tiny-orbit" / "boxes.json");
  ASSERT_EQ(source->worldBoxes().size(), boxes.size());
  for (std::size_t i = 0; i < boxes.size(); ++i) {
    EXPECT_EQ(source->worldBoxes()[i].id, boxes[i].id);
    EXPECT_EQ(source->worldBoxes()[i].classId, boxes[i].classId);
    EXPECT_EQ(source->worldBoxes()[i].model, boxes[i].model);
    EXPECT_TRUE(source->worldBoxes()[i].worldFromObject.isApprox(boxes[i].worldFromObject, 1e-5f));
    EXPECT_TRUE(source->worldBoxes()[i].size.isApprox(boxes[i].size, 1e-5f));
  }
  const io::DatasetReader dataset(out_ / "dataset" / "tiny-orbit");
  for (std::int64_t i = 0; i < dataset.frameCount(); ++i) {
    SCOPED_TRACE(i);
    ASSERT_TRUE(source->next().has_value());
    const io::DatasetFrame stored = dataset.read(i);
    EXPECT_EQ(source->lastMask(), stored.mask);
    ASSERT_EQ(source->lastObjects().size(), stored.objects.size());
    for (std::size_t k = 0; k < stored.objects.size(); ++k) {
      EXPECT_EQ(source->lastObjects()[k].id, stored.objects[k].id);
      EXPECT_TRUE(source->lastObjects()[k].cameraFromObject.isApprox(stored.objects[k].cameraFromObject, 1e-4f));
    }
  }
}

TEST(SyntheticSource, SeekRendersTheSameFrameAsReadingInOrder) {
  const auto source = SyntheticSource::fromPreset("tiny", PresetOptions{}, "tiny-walk");
  EXPECT_EQ(source->position(), 0);
  std::vector<io::Frame> inOrder;
  while (auto frame = source->next()) inOrder.push_back(std::move(*frame));
  ASSERT_EQ(inOrder.size(), 3u);
  EXPECT_EQ(source->position(), 3);
  source->seek(1);
  EXPECT_EQ(source->position(), 1);
  const auto again = source->next();
  ASSERT_TRUE(again.has_value());
  EXPECT_EQ(again->index, 1);
  EXPECT_EQ(again->color, inOrder[1].color);
  EXPECT_EQ(again->depth, inOrder[1].depth);
  EXPECT_EQ(source->position(), 2);
  source->seek(3);
  EXPECT_FALSE(source->next().has_value());
  EXPECT_NE(errorOf([&] { source->seek(4); }).find("it has 3 frames"), std::string::npos);
  EXPECT_NE(errorOf([&] { source->seek(-1); }).find("synth:tiny/tiny-walk"), std::string::npos);
}

TEST(SyntheticSource, ReadReturnsFramesThenEnd) {
  const auto source = SyntheticSource::fromPreset("tiny", PresetOptions{}, "0");
  source->interrupt();  // nothing waits: harmless
  for (int i = 0; i < 3; ++i) {
    const io::FrameRead read = source->read(std::chrono::milliseconds(0));
    ASSERT_EQ(read.status, io::ReadStatus::Frame);
    EXPECT_EQ(read.frame->index, i);
  }
  EXPECT_EQ(source->read(std::chrono::milliseconds(0)).status, io::ReadStatus::End);
}

TEST(SyntheticSource, SequencesAreNamedByFolderNameSequenceNameOrIndex) {
  const SceneSet tiny = makePreset("tiny", PresetOptions{});
  EXPECT_EQ(findSequence(tiny, "", "preset tiny").folderName, "tiny-orbit");
  EXPECT_EQ(findSequence(tiny, "1", "preset tiny").folderName, "tiny-walk");
  EXPECT_EQ(findSequence(tiny, "walk", "preset tiny").folderName, "tiny-walk");
  EXPECT_EQ(findSequence(tiny, "tiny-walk", "preset tiny").ordinal, 1u);
  const std::string bad = errorOf([&] { findSequence(tiny, "spin", "preset tiny"); });
  EXPECT_NE(bad.find("preset tiny has no sequence \"spin\""), std::string::npos) << bad;
  EXPECT_NE(bad.find("tiny-orbit, tiny-walk"), std::string::npos) << bad;
  EXPECT_NE(errorOf([&] { findSequence(tiny, "2", "preset tiny"); }).find("0 to 1"), std::string::npos);
}

TEST(SyntheticSource, ASceneFileRendersAsThePresetItWasWrittenFrom) {
  const auto dir = test::freshTempDir("scene");
  const std::filesystem::path file = dir / "tiny.json";
  {
    std::ofstream out(file);
    out << sceneToJson(makePreset("tiny", PresetOptions{}));
  }
  const auto fromFile = SyntheticSource::fromSceneFile(file, "tiny-walk");
  const auto fromPreset = SyntheticSource::fromPreset("tiny", PresetOptions{}, "tiny-walk");
  EXPECT_EQ(fromFile->location(), file.string());
  fromFile->seek(2);
  fromPreset->seek(2);
  const auto a = fromFile->next(), b = fromPreset->next();
  ASSERT_TRUE(a && b);
  EXPECT_EQ(a->color, b->color);
  EXPECT_EQ(a->depth, b->depth);
}

TEST(SyntheticSource, LastMaskBeforeAnyFrameIsAnError) {
  const auto source = SyntheticSource::fromPreset("tiny", PresetOptions{});
  EXPECT_EQ(source->lastFrame(), nullptr);
  EXPECT_NE(errorOf([&] { source->lastMask(); }).find("no frame has been read"), std::string::npos);
}

}  // namespace
}  // namespace hf::synth
