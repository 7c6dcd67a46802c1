#include "hf/io/FrameSource.h"

#include <gtest/gtest.h>

#include "IoTestHelpers.h"
#include "TestSupport.h"
#include "hf/io/DatasetSource.h"
#include "hf/io/DatasetWriter.h"
#include "hf/io/DepthConversion.h"
#include "hf/io/Png.h"

namespace hf::io {
namespace {

using test::errorOf;
using test::smallCamera;
using test::syntheticFrame;

TEST(FrameSource, KindsHaveTheirCommandLineNames) {
  EXPECT_EQ(toString(SourceKind::Tum), "tum");
  EXPECT_EQ(toString(SourceKind::SevenScenes), "7scenes");
  EXPECT_EQ(toString(SourceKind::Dataset), "dataset");
  EXPECT_EQ(toString(SourceKind::Oni), "oni");
  EXPECT_EQ(toString(SourceKind::OpenNIDevice), "openni");
}

TEST(FrameSource, DetectsEachKindFromWhatTheFolderHolds) {
  const auto dir = hf::test::freshTempDir("sources");
  std::filesystem::create_directories(dir / "tum");
  test::writeText(dir / "tum" / "rgb.txt", "");
  std::filesystem::create_directories(dir / "7scenes");
  test::writeText(dir / "7scenes" / "frame-000000.pose.txt", "");
  { DatasetWriter(dir / "datasets" / "seq-a", smallCamera()).write(syntheticFrame(32, 24, 0)); }
  test::writeText(dir / "recording.ONI", "");
  EXPECT_EQ(detectSourceKind((dir / "tum").string()), SourceKind::Tum);
  EXPECT_EQ(detectSourceKind((dir / "7scenes").string()), SourceKind::SevenScenes);
  EXPECT_EQ(detectSourceKind((dir / "datasets" / "seq-a").string()), SourceKind::Dataset);
  EXPECT_EQ(detectSourceKind((dir / "datasets").string()), SourceKind::Dataset);
  EXPECT_EQ(detectSourceKind((dir / "recording.ONI").string()), SourceKind::Oni);
  EXPECT_EQ(detectSourceKind("openni"), SourceKind::OpenNIDevice);
}

TEST(FrameSource, DetectsTheSharedRealData) {
  HF_REQUIRE_SHARED_DATA(sevenScenes, "7scenes-redkitchen-000-299/data");
  EXPECT_EQ(detectSourceKind(sevenScenes.string()), SourceKind::SevenScenes);
  HF_REQUIRE_SHARED_DATA(oni, "oni/bin/data/test.oni");
  EXPECT_EQ(detectSourceKind(oni.string()), SourceKind::Oni);
}

TEST(FrameSource, AnythingElseIsAnErrorListingWhatIsExpected) {
  const auto dir = hf::test::freshTempDir("sources");
  test::writeText(dir / "notes.txt", "");
  for (const std::string& location : {dir.string(), (dir / "notes.txt").string()}) {
    const std::string message = errorOf([&] { detectSourceKind(location); });
    EXPECT_EQ(message.rfind("'" + location + "' is not an RGB-D source: expected a TUM folder (rgb.txt)", 0), 0u)
        << message;
    EXPECT_NE(message.find("7-Scenes"), std::string::npos);
    EXPECT_NE(message.find(".oni"), std::string::npos);
    EXPECT_NE(message.find("openni"), std::string::npos);
  }
  const std::string missing = errorOf([&] { openFrameSource((dir / "missing").string()); });
  EXPECT_NE(missing.find("does not exist"), std::string::npos) << missing;
}

TEST(FrameSource, OpensASevenScenesFolder) {
  HF_REQUIRE_SHARED_DATA(data, "7scenes-redkitchen-000-299/data");
  const auto source = openFrameSource(data.string());
  EXPECT_EQ(source->kind(), SourceKind::SevenScenes);
  EXPECT_EQ(source->frameCount(), 300);
  EXPECT_EQ(source->location(), data.string());
}

TEST(DatasetSource, GivesColourAndDepthInMetresWithoutGroundTruth) {
  const auto dir = hf::test::freshTempDir("dataset");
  DatasetInfo info = smallCamera();
  info.depthUnitMetres = 0.0002;
  {
    DatasetWriter writer(dir, info);
    writer.write(syntheticFrame(32, 24, 0));
    writer.write(syntheticFrame(32, 24, 1));
  }
  const auto source = openFrameSource(dir.string());
  EXPECT_EQ(source->kind(), SourceKind::Dataset);
  EXPECT_EQ(source->frameCount(), 2);
  EXPECT_EQ(source->intrinsics(), info.intrinsics);
  EXPECT_FALSE(source->hasGroundTruth());
  source->seek(1);
  const auto frame = source->next();
  ASSERT_TRUE(frame);
  const DatasetFrame expected = syntheticFrame(32, 24, 1);
  EXPECT_EQ(frame->index, 1);
  EXPECT_EQ(frame->color, expected.color);
  EXPECT_FALSE(frame->groundTruthPose);
  EXPECT_EQ(frame->depth, depthImageFromUnits(expected.depthMm, 0.0002));
  EXPECT_FALSE(source->next());
}

TEST(DatasetSource, ASequenceOfAnotherSizeIsAnErrorNamingTheFile) {
  const auto dir = hf::test::freshTempDir("datasets");
  { DatasetWriter(dir / "a", smallCamera()).write(syntheticFrame(32, 24, 0)); }
  { DatasetWriter(dir / "b", smallCamera(16, 12)).write(syntheticFrame(16, 12, 0)); }
  DatasetSource source(dir);
  EXPECT_NO_THROW(source.next());
  const std::string message = errorOf([&] { source.next(); });
  EXPECT_NE(message.find((dir / "b" / "frame-000000.color.png").string()), std::string::npos) << message;
  EXPECT_NE(message.find("16x12"), std::string::npos) << message;
}

TEST(DatasetSource, ConvertingASevenScenesFrameKeepsItsDepthToTheMillimetre) {
  HF_REQUIRE_SHARED_DATA(data, "7scenes-redkitchen-000-299/data");
  auto source = openFrameSource(data.string());
  const Frame frame = *source->next();
  const auto dir = hf::test::freshTempDir("converted");
  {
    DatasetWriter writer(dir, DatasetInfo{source->intrinsics(), 0.001});
    DatasetFrame stored;
    stored.color = frame.color;
    stored.depthMm = depthImageToMillimetres(frame.depth);
    writer.write(std::move(stored));
  }
  auto converted = openFrameSource(dir.string());
  EXPECT_EQ(converted->intrinsics(), source->intrinsics());
  const Frame back = *converted->next();
  EXPECT_EQ(back.color, frame.color);
  EXPECT_EQ(depthImageToMillimetres(back.depth), depthImageToMillimetres(frame.depth));
  EXPECT_EQ(readPngGray16(data / "frame-000000.depth.png")(320, 240), depthImageToMillimetres(back.depth)(320, 240));
}

}  // namespace
}  // namespace hf::io
