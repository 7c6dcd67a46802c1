#include "hf/io/SevenScenesSource.h"

#include <gtest/gtest.h>

#include "IoTestHelpers.h"
#include "TestSupport.h"
#include "hf/io/AtomicFile.h"
#include "hf/io/Png.h"

namespace hf::io {
namespace {

using test::errorOf;

constexpr const char* kIdentityPose = "1 0 0 0\n0 1 0 0\n0 0 1 0\n0 0 0 1\n";

// A tiny 7-Scenes folder: `frames` frames of 8x6 pixels.
std::filesystem::path buildSmallFolder(const std::filesystem::path& dir, int frames) {
  for (int i = 0; i < frames; ++i) {
    char stem[32];
    std::snprintf(stem, sizeof stem, "frame-%06d", i);
    writePng(dir / (std::string(stem) + ".color.png"), Image<Rgb8>(8, 6, Rgb8{10, 20, 30}));
    Image<std::uint16_t> depth(8, 6, 1500);
    depth(0, 0) = 0;
    depth(1, 0) = 65535;
    writePng(dir / (std::string(stem) + ".depth.png"), depth);
    test::writeText(dir / (std::string(stem) + ".pose.txt"), kIdentityPose);
  }
  return dir;
}

TEST(SevenScenesSource, RedKitchenHasThreeHundredFramesWithSaneDepthAndPoses) {
  HF_REQUIRE_SHARED_DATA(data, "7scenes-redkitchen-000-299/data");
  SevenScenesSource source(data);
  EXPECT_EQ(source.frameCount(), 300);
  EXPECT_EQ(source.intrinsics(), (Intrinsics{585, 585, 320, 240, 640, 480}));
  EXPECT_TRUE(source.hasGroundTruth());
  std::optional<Frame> frame = source.next();
  ASSERT_TRUE(frame);
  EXPECT_EQ(frame->color.width(), 640);
  EXPECT_EQ(frame->color.height(), 480);
  EXPECT_EQ(frame->depth.width(), 640);
  const test::DepthStats stats = test::depthStats(frame->depth);
  // The data's README: frame 0 is 89% valid, 0.80-3.49 m.
  EXPECT_NEAR(stats.validFraction, 0.89, 0.02);
  EXPECT_NEAR(stats.min, 0.80, 0.01);
  EXPECT_NEAR(stats.max, 3.49, 0.01);
  ASSERT_TRUE(frame->groundTruthPose);
  EXPECT_TRUE(isFinite(*frame->groundTruthPose));
  EXPECT_NEAR(frame->groundTruthPose->translation().x(), -0.34045634f, 1e-6f);
  EXPECT_DOUBLE_EQ(frame->timestamp, 0.0);

  source.seek(299);
  frame = source.next();
  ASSERT_TRUE(frame);
  EXPECT_EQ(frame->index, 299);
  EXPECT_NEAR(frame->timestamp, 299.0 / 30.0, 1e-12);
  EXPECT_TRUE(isFinite(*frame->groundTruthPose));
  EXPECT_FALSE(source.next());
}

TEST(SevenScenesSource, RedKitchenTrajectoryMatchesItsDescription) {
  HF_REQUIRE_SHARED_DATA(data, "7scenes-redkitchen-000-299/data");
  double length = 0, maxStep = 0;
  Eigen::Vector3f previous = Eigen::Vector3f::Zero();
  for (int i = 0; i < 300; ++i) {
    char name[64];
    std::snprintf(name, sizeof name, "frame-%06d.pose.txt", i);
    const std::filesystem::path file = data / name;
    const Pose pose = parseSevenScenesPose(readFileText(file), file.string());
    if (i > 0) {
      const double step = (pose.translation() - previous).norm();
      length += step;
      maxStep = std::max(maxStep, step);
    }
    previous = pose.translation();
  }
  // The data's README: path length 2.1 m, largest step between frames 36 mm.
  EXPECT_NEAR(length, 2.1, 0.05);
  EXPECT_NEAR(maxStep, 0.036, 0.001);
}

TEST(SevenScenesSource, BothZeroAnd65535MeanNoDepth) {
  SevenScenesSource source(buildSmallFolder(hf::test::freshTempDir("7scenes"), 2));
  const Frame frame = *source.next();
  EXPECT_EQ(frame.depth(0, 0), 0.0f);
  EXPECT_EQ(frame.depth(1, 0), 0.0f);
  EXPECT_FLOAT_EQ(frame.depth(2, 0), 1.5f);
  EXPECT_EQ(frame.color(0, 0), (Rgb8{10, 20, 30}));
}

TEST(SevenScenesSource, MissingIntrinsicsFileGivesTheNominalDefault) {
  SevenScenesSource source(buildSmallFolder(hf::test::freshTempDir("7scenes"), 1));
  EXPECT_EQ(source.intrinsics(), (Intrinsics{585, 585, 320, 240, 8, 6}));
}

TEST(SevenScenesSource, IntrinsicsFileIsAThreeByThreeMatrix) {
  EXPECT_EQ(parseSevenScenesIntrinsics("5.2e+02 0 3.1e+02\n0 5.3e+02 2.4e+02\n0 0 1\n", "k.txt"),
            (Intrinsics{520, 530, 310, 240, 640, 480}));
  EXPECT_NE(errorOf([] { parseSevenScenesIntrinsics("520 0 310 0 530 240 0 0", "k.txt"); }).find("k.txt: expected 9 numbers"),
            std::string::npos);
  EXPECT_NE(errorOf([] { parseSevenScenesIntrinsics("520 1 310 0 530 240 0 0 1", "k.txt"); }).find("not a camera matrix"),
            std::string::npos);
}

TEST(SevenScenesSource, BadPoseFilesAreErrorsNamingTheFile) {
  EXPECT_NE(errorOf([] { parseSevenScenesPose("1 0 0 0 0 1 0 0 0 0 1 0 0 0 0", "p.txt"); }).find("p.txt: expected 16 numbers, got 15"),
            std::string::npos);
  EXPECT_NE(errorOf([] { parseSevenScenesPose("1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 x", "p.txt"); }).find("p.txt: field 16"),
            std::string::npos);
  EXPECT_NE(errorOf([] { parseSevenScenesPose("1 0 0 nan 0 1 0 0 0 0 1 0 0 0 0 1", "p.txt"); }).find("p.txt: pose matrix has a non-finite"),
            std::string::npos);
  EXPECT_NE(errorOf([] { parseSevenScenesPose("-inf 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1", "p.txt"); }).find("non-finite"),
            std::string::npos);
  EXPECT_NE(errorOf([] { parseSevenScenesPose("2 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1", "p.txt"); }).find("not a rotation"),
            std::string::npos);
}

TEST(SevenScenesSource, ABadFrameIsAnErrorNamingItsFile) {
  const auto dir = buildSmallFolder(hf::test::freshTempDir("7scenes"), 4);
  test::writeText(dir / "frame-000001.pose.txt", "1 0 0 0\n0 1 0 0\n0 0 1 inf\n0 0 0 1\n");
  writePng(dir / "frame-000002.depth.png", Image<std::uint16_t>(9, 6));
  std::filesystem::remove(dir / "frame-000003.color.png");
  SevenScenesSource source(dir);
  ASSERT_EQ(source.frameCount(), 4);
  EXPECT_NO_THROW(source.next());
  std::string message = errorOf([&] { source.next(); });
  EXPECT_NE(message.find("frame-000001.pose.txt"), std::string::npos) << message;
  source.seek(2);
  message = errorOf([&] { source.next(); });
  EXPECT_NE(message.find("frame-000002.depth.png: image is 9x6"), std::string::npos) << message;
  source.seek(3);
  message = errorOf([&] { source.next(); });
  EXPECT_NE(message.find("frame-000003"), std::string::npos) << message;
  EXPECT_NE(message.find("no colour image"), std::string::npos) << message;
}

TEST(SevenScenesSource, AFolderWithoutPosesIsNotASevenScenesFolder) {
  const auto dir = hf::test::freshTempDir("7scenes");
  EXPECT_FALSE(SevenScenesSource::isSevenScenesFolder(dir));
  EXPECT_NE(errorOf([&] { SevenScenesSource source(dir); }).find("no frame-*.pose.txt"), std::string::npos);
}

}  // namespace
}  // namespace hf::io
