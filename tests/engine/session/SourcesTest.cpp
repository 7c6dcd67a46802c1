// session::openSource and describeSource on every location form, and their errors.

#include "hf/session/Sources.h"

#include <gtest/gtest.h>

#include <fstream>
#include <functional>

#include "TestSupport.h"
#include "hf/Config.h"
#include "hf/core/Error.h"
#include "hf/io/DatasetWriter.h"
#include "hf/synth/Presets.h"
#include "hf/synth/SceneFile.h"
#include "hf/synth/SyntheticSequenceWriter.h"

namespace hf::session {
namespace {

std::string errorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  ADD_FAILURE() << "expected hf::Error";
  return {};
}

std::filesystem::path writeTinyScene(const std::filesystem::path& dir) {
  const std::filesystem::path file = dir / "tiny.json";
  std::ofstream(file) << synth::sceneToJson(synth::makePreset("tiny", synth::PresetOptions{}));
  return file;
}

TEST(Sources, APresetOpensItsFirstSequenceByDefault) {
  const auto source = openSource("synth:tiny");
  EXPECT_EQ(source->kind(), io::SourceKind::Synthetic);
  EXPECT_EQ(source->location(), "synth:tiny/tiny-orbit");
  EXPECT_EQ(source->frameCount(), 3);
  EXPECT_TRUE(source->hasGroundTruth());
  EXPECT_EQ(source->intrinsics().width, 80);
}

TEST(Sources, APresetSequenceIsChosenByNameFolderNameOrIndex) {
  for (const char* location : {"synth:tiny/walk", "synth:tiny/tiny-walk", "synth:tiny/1"})
    EXPECT_EQ(openSource(location)->location(), "synth:tiny/tiny-walk") << location;
}

TEST(Sources, PresetOptionsSetFramesAndSize) {
  SourceOptions options;
  options.frames = 5;
  options.width = 40;
  options.height = 30;
  const auto source = openSource("synth:tiny", options);
  EXPECT_EQ(source->frameCount(), 5);
  EXPECT_EQ(source->intrinsics().width, 40);
  EXPECT_EQ(source->intrinsics().height, 30);
  const auto frame = source->next();
  ASSERT_TRUE(frame.has_value());
  EXPECT_EQ(frame->color.width(), 40);
  options.height = 0;
  EXPECT_NE(errorOf([&] { openSource("synth:tiny", options); }).find("width and height together"), std::string::npos);
}

TEST(Sources, AnUnknownPresetListsTheKnownOnes) {
  const std::string message = errorOf([] { openSource("synth:chairs"); });
  EXPECT_NE(message.find("unknown preset \"chairs\""), std::string::npos) << message;
  EXPECT_NE(message.find("chairs-train, chairs-test, tiny"), std::string::npos) << message;
}

TEST(Sources, AnUnknownSequenceListsTheSequences) {
  const std::string message = errorOf([] { openSource("synth:tiny/spin"); });
  EXPECT_NE(message.find("no sequence \"spin\""), std::string::npos) << message;
  EXPECT_NE(message.find("tiny-orbit, tiny-walk"), std::string::npos) << message;
}

TEST(Sources, ASceneFileOpensWithOrWithoutASequence) {
  const auto dir = test::freshTempDir("scene");
  const std::filesystem::path file = writeTinyScene(dir);
  EXPECT_EQ(detectSourceKind(file.string()), io::SourceKind::Synthetic);
  const auto first = openSource(file.string());
  EXPECT_EQ(first->kind(), io::SourceKind::Synthetic);
  EXPECT_EQ(first->frameCount(), 3);
  const auto walk = openSource(file.string() + "/tiny-walk");
  const auto preset = openSource("synth:tiny/tiny-walk");
  const auto a = walk->next(), b = preset->next();
  ASSERT_TRUE(a && b);
  EXPECT_EQ(a->color, b->color);
  EXPECT_NE(errorOf([&] { openSource(file.string() + "/spin"); }).find("tiny-orbit, tiny-walk"), std::string::npos);
  EXPECT_NE(errorOf([&] { openSource((dir / "missing.json").string()); }).find("does not exist"), std::string::npos);
}

TEST(Sources, FoldersOpenAsIoOpensThem) {
  const auto dir = test::freshTempDir("dataset");
  {
    io::DatasetInfo info;
    info.intrinsics = Intrinsics{30.5f, 31.25f, 15.5f, 11.5f, 32, 24};
    io::DatasetWriter writer(dir, info);
    io::DatasetFrame frame;
    frame.color = Image<Rgb8>(32, 24);
    frame.depthMm = Image<std::uint16_t>(32, 24, 1000);
    writer.write(frame);
  }
  EXPECT_EQ(detectSourceKind(dir.string()), io::SourceKind::Dataset);
  const auto source = openSource(dir.string());
  EXPECT_EQ(source->kind(), io::SourceKind::Dataset);
  EXPECT_EQ(source->frameCount(), 1);
}

TEST(Sources, AnOniFileOpensAsARecording) {
  if (!HF_HAVE_OPENNI2) GTEST_SKIP() << "built without OpenNI2";
  HF_REQUIRE_SHARED_DATA(path, "oni/bin/data/test.oni");
  const auto source = openSource(path.string());
  EXPECT_EQ(source->kind(), io::SourceKind::Oni);
  EXPECT_EQ(source->frameCount(), 12);
}

TEST(Sources, AnUnknownOpenNIDeviceIsAClearError) {
  EXPECT_EQ(detectSourceKind("openni:ffff/ffff@99/99"), io::SourceKind::OpenNIDevice);
  const std::string message = errorOf([] { openSource("openni:ffff/ffff@99/99"); });
  if (HF_HAVE_OPENNI2) {
    EXPECT_NE(message.find("no OpenNI2 device with URI"), std::string::npos) << message;
  } else {
    EXPECT_NE(message.find("without OpenNI2"), std::string::npos) << message;
  }
}

TEST(Sources, AnythingElseListsEveryFormIncludingPresets) {
  const auto dir = test::freshTempDir("empty");
  for (const std::string& location : {(dir / "missing").string(), dir.string()}) {
    const std::string message = errorOf([&] { openSource(location); });
    EXPECT_NE(message.find(location), std::string::npos) << message;
    EXPECT_NE(message.find("TUM folder"), std::string::npos) << message;
    EXPECT_NE(message.find("openni:<uri>"), std::string::npos) << message;
    EXPECT_NE(message.find("synth:<preset>"), std::string::npos) << message;
    EXPECT_NE(message.find("tiny"), std::string::npos) << message;
  }
}

TEST(Sources, DescribeSourceGivesWhatHfInfoPrints) {
  const SourceInfo info = describeSource("synth:tiny/tiny-walk");
  EXPECT_EQ(info.location, "synth:tiny/tiny-walk");
  EXPECT_EQ(info.kind, io::SourceKind::Synthetic);
  EXPECT_EQ(info.frames, 3);
  EXPECT_EQ(info.intrinsics.width, 80);
  EXPECT_TRUE(info.groundTruth);
  EXPECT_TRUE(info.intrinsicsOrigin.empty());
  ASSERT_TRUE(info.first.has_value());
  EXPECT_EQ(info.first->index, 0);
  const io::DepthSummary expected = io::summarizeDepth(info.first->depth);
  EXPECT_GT(expected.validPixels, 0);
  EXPECT_EQ(info.depth.validPixels, expected.validPixels);
  EXPECT_DOUBLE_EQ(info.depth.medianMetres, expected.medianMetres);

  const auto source = openSource("synth:tiny");
  const SourceInfo withoutFrame = describeSource(*source, false);
  EXPECT_FALSE(withoutFrame.first.has_value());
  EXPECT_EQ(withoutFrame.depth.validPixels, 0);
  EXPECT_EQ(source->position(), 0);
}

TEST(Sources, FindSourcesListsTheOutputOfHfSynth) {
  const auto out = test::freshTempDir("synth");
  synth::SynthOutputOptions options;
  options.writerThreads = 1;
  synth::writeSyntheticDataset(synth::makePreset("tiny", synth::PresetOptions{}), out / "tiny", options, Progress());
  const std::vector<std::filesystem::path> found = findSources(out / "tiny");
  ASSERT_EQ(found.size(), 3u);
  EXPECT_EQ(found[0], out / "tiny" / "dataset");
  EXPECT_EQ(found[1], out / "tiny" / "tum" / "tiny-orbit");
  EXPECT_EQ(found[2], out / "tiny" / "tum" / "tiny-walk");
  EXPECT_TRUE(findSources(out / "tiny", 1).size() == 1u);  // tum/ itself is no source
  EXPECT_TRUE(findSources(out / "tiny" / "tum" / "tiny-orbit" / "rgb").empty());
}

}  // namespace
}  // namespace hf::session
