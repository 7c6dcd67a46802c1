#include "hf/io/TumSequence.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <random>
#include <set>
#include <tuple>

#include "IoTestHelpers.h"
#include "TestSupport.h"
#include "hf/io/Png.h"
#include "hf/io/TumSource.h"

namespace hf::io {
namespace {

using test::buildFr1Folder;
using test::errorOf;

// associate.py, literally: all pairs closer than maxDifference, greedy by difference.
std::vector<std::pair<std::size_t, std::size_t>> associateReference(const std::vector<double>& a,
                                                                    const std::vector<double>& b, double maxDifference) {
  std::vector<std::tuple<double, double, double, std::size_t, std::size_t>> potential;
  for (std::size_t i = 0; i < a.size(); ++i)
    for (std::size_t j = 0; j < b.size(); ++j)
      if (std::abs(a[i] - b[j]) < maxDifference) potential.emplace_back(std::abs(a[i] - b[j]), a[i], b[j], i, j);
  std::sort(potential.begin(), potential.end());
  std::set<std::size_t> usedA, usedB;
  std::vector<std::pair<std::size_t, std::size_t>> matches;
  for (const auto& [d, ta, tb, i, j] : potential)
    if (!usedA.count(i) && !usedB.count(j)) {
      usedA.insert(i);
      usedB.insert(j);
      matches.emplace_back(i, j);
    }
  std::sort(matches.begin(), matches.end(), [&](auto x, auto y) { return a[x.first] < a[y.first]; });
  return matches;
}

TEST(TumList, ParsesTimestampsAndPathsSkippingCommentsAndBlankLines) {
  const auto entries = parseTumList("# color images\n\n1305031790.645155 rgb/1305031790.645155.png\r\n"
                                    "  # indented comment\n1305031790.713097\trgb/b.png\n",
                                    "rgb.txt");
  ASSERT_EQ(entries.size(), 2u);
  EXPECT_DOUBLE_EQ(entries[0].timestamp, 1305031790.645155);
  EXPECT_EQ(entries[0].path, "rgb/1305031790.645155.png");
  EXPECT_EQ(entries[1].path, "rgb/b.png");
}

TEST(TumList, BadLinesNameTheFileAndLine) {
  EXPECT_EQ(errorOf([] { parseTumList("# c\n1.0 a.png\n2.0\n", "rgb.txt"); }),
            "rgb.txt line 3: expected `timestamp path`, got 1 fields");
  EXPECT_EQ(errorOf([] { parseTumList("x1.0 a.png\n", "depth.txt"); }),
            "depth.txt line 1: timestamp is not a finite number: 'x1.0'");
  EXPECT_NE(errorOf([] { parseTumList("nan a.png\n", "depth.txt"); }).find("not a finite number"), std::string::npos);
  EXPECT_NE(errorOf([] { parseTumList("1.0 a.png extra\n", "depth.txt"); }).find("got 3 fields"), std::string::npos);
}

TEST(TumAssociation, PairsAreChosenGreedilyBySmallestDifference) {
  // 0.011 is closer to 0.010 than 0.000 is, so 0.000 stays unmatched.
  const auto matches = associateTimestamps({0.000, 0.011, 0.100}, {0.010, 0.095}, 0.02);
  ASSERT_EQ(matches.size(), 2u);
  EXPECT_EQ(matches[0], std::make_pair(std::size_t(1), std::size_t(0)));
  EXPECT_EQ(matches[1], std::make_pair(std::size_t(2), std::size_t(1)));
}

TEST(TumAssociation, DifferencesOfTwentyMillisecondsOrMoreAreNotPaired) {
  EXPECT_TRUE(associateTimestamps({1.0}, {1.025}, 0.02).empty());
  EXPECT_EQ(associateTimestamps({1.0}, {1.019}, 0.02).size(), 1u);
}

TEST(TumAssociation, AgreesWithAssociatePyOnRandomStreams) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> jitter(-0.015, 0.015);
  for (int trial = 0; trial < 50; ++trial) {
    std::vector<double> a, b;
    for (int i = 0; i < 60; ++i) {
      a.push_back(100.0 + i / 30.0 + jitter(rng));
      if (rng() % 5) b.push_back(100.0 + i / 30.0 + jitter(rng));  // some frames dropped
    }
    std::shuffle(b.begin(), b.end(), rng);  // list order must not matter
    ASSERT_EQ(associateTimestamps(a, b, 0.02), associateReference(a, b, 0.02)) << "trial " << trial;
  }
}

TEST(TumIntrinsics, DefaultsFollowTheFolderName) {
  EXPECT_EQ(tumDefaultIntrinsics("rgbd_dataset_freiburg1_xyz").second, TumIntrinsicsOrigin::Freiburg1);
  EXPECT_EQ(tumDefaultIntrinsics("rgbd_dataset_freiburg1_xyz").first, (Intrinsics{517.3f, 516.5f, 318.6f, 255.3f, 640, 480}));
  EXPECT_EQ(tumDefaultIntrinsics("fr2-desk").first, (Intrinsics{520.9f, 521.0f, 325.1f, 249.7f, 640, 480}));
  EXPECT_EQ(tumDefaultIntrinsics("Freiburg3_long_office").first, (Intrinsics{535.4f, 539.2f, 320.1f, 247.6f, 640, 480}));
  EXPECT_EQ(tumDefaultIntrinsics("my-recording").first, Intrinsics::kinectV1());
  EXPECT_EQ(tumDefaultIntrinsics("my-recording").second, TumIntrinsicsOrigin::RosDefault);
}

TEST(TumIntrinsics, FileWithOneLineOfFourNumbers) {
  const auto dir = hf::test::freshTempDir("tum");
  test::writeText(dir / "k.txt", "# fx fy cx cy\n600 601 320.5 240.5\n");
  EXPECT_EQ(readIntrinsicsFile(dir / "k.txt"), (Intrinsics{600, 601, 320.5f, 240.5f, 640, 480}));
  test::writeText(dir / "bad.txt", "600 601 320.5\n");
  const std::string message = errorOf([&] { readIntrinsicsFile(dir / "bad.txt"); });
  EXPECT_NE(message.find("bad.txt line 1: expected `fx fy cx cy`"), std::string::npos) << message;
  test::writeText(dir / "zero.txt", "0 601 320.5 240\n");
  EXPECT_NE(errorOf([&] { readIntrinsicsFile(dir / "zero.txt"); }).find("focal lengths must be positive"), std::string::npos);
}

TEST(TumSequence, Fr1FolderBuiltFromFileNamesAssociatesAllFiveFrames) {
  HF_REQUIRE_SHARED_DATA(data, "tum/fr1-360-5frames");
  const auto folder = buildFr1Folder(data, hf::test::freshTempDir("tum"));
  const TumSequence sequence = TumSequence::open(folder);
  ASSERT_EQ(sequence.frames().size(), 5u);
  EXPECT_DOUBLE_EQ(sequence.frames()[0].timestamp, 1305031790.640468);
  EXPECT_DOUBLE_EQ(sequence.frames()[0].colorTimestamp, 1305031790.645155);
  EXPECT_DOUBLE_EQ(sequence.frames()[4].colorTimestamp, 1305031790.913129);
  for (const auto& frame : sequence.frames()) EXPECT_LT(std::abs(frame.timestamp - frame.colorTimestamp), 0.02);
  EXPECT_EQ(sequence.intrinsicsOrigin(), TumIntrinsicsOrigin::Freiburg1);
  EXPECT_FALSE(sequence.hasGroundTruth());
}

TEST(TumSource, Fr1FramesHaveColourAndDepthInMetres) {
  HF_REQUIRE_SHARED_DATA(data, "tum/fr1-360-5frames");
  TumSource source(buildFr1Folder(data, hf::test::freshTempDir("tum")));
  EXPECT_EQ(source.frameCount(), 5);
  EXPECT_EQ(source.intrinsics(), (Intrinsics{517.3f, 516.5f, 318.6f, 255.3f, 640, 480}));
  EXPECT_FALSE(source.hasGroundTruth());
  const std::optional<Frame> frame = source.next();
  ASSERT_TRUE(frame);
  EXPECT_EQ(frame->color.width(), 640);
  EXPECT_EQ(frame->depth.height(), 480);
  EXPECT_FALSE(frame->groundTruthPose);
  const test::DepthStats stats = test::depthStats(frame->depth);
  // The data's README: 81% valid, 0.72-3.20 m.
  EXPECT_NEAR(stats.validFraction, 0.81, 0.02);
  EXPECT_NEAR(stats.min, 0.72, 0.01);
  EXPECT_NEAR(stats.max, 3.20, 0.01);
  int count = 1;
  while (source.next()) ++count;
  EXPECT_EQ(count, 5);
  source.seek(4);
  EXPECT_DOUBLE_EQ(source.next()->timestamp, 1305031790.909436);
  EXPECT_FALSE(source.next());
}

TEST(TumSource, IntrinsicsFileOverridesTheFolderDefault) {
  HF_REQUIRE_SHARED_DATA(data, "tum/fr1-360-5frames");
  const auto dir = hf::test::freshTempDir("tum");
  const auto folder = buildFr1Folder(data, dir);
  test::writeText(dir / "k.txt", "500 500 320 240\n");
  TumSource source(folder, SourceOptions{.intrinsicsFile = (dir / "k.txt").string()});
  EXPECT_EQ(source.intrinsicsOrigin(), TumIntrinsicsOrigin::OptionsFile);
  EXPECT_EQ(source.intrinsics(), (Intrinsics{500, 500, 320, 240, 640, 480}));
  test::writeText(folder / "camera.json", R"({"fx":510,"fy":511,"cx":320,"cy":240,"width":640,"height":480})");
  TumSource withCamera(folder);
  EXPECT_EQ(withCamera.intrinsicsOrigin(), TumIntrinsicsOrigin::FolderCameraJson);
  EXPECT_EQ(withCamera.intrinsics().fx, 510.0f);
}

TEST(TumSource, GroundTruthIsTheInterpolatedPoseAtTheDepthTimestamp) {
  HF_REQUIRE_SHARED_DATA(data, "tum/fr1-360-5frames");
  const auto folder = buildFr1Folder(data, hf::test::freshTempDir("tum"));
  // Moving 1 m/s along x from 1305031790.6: frame 0 (…640468) is at x = 0.040468.
  test::writeText(folder / "groundtruth.txt",
                  "# timestamp tx ty tz qx qy qz qw\n1305031790.6000 0 0 0 0 0 0 1\n"
                  "1305031790.6100 0.01 0 0 0 0 0 1\n1305031790.6500 0.05 0 0 0 0 0 1\n");
  TumSource source(folder);
  EXPECT_TRUE(source.hasGroundTruth());
  const auto frame = source.next();
  ASSERT_TRUE(frame->groundTruthPose);
  EXPECT_NEAR(frame->groundTruthPose->translation().x(), 0.040468, 1e-5);
  // Frame 1 (…709421) is 59 ms after the last pose: no ground truth.
  EXPECT_FALSE(source.next()->groundTruthPose);
}

TEST(TumSource, MissingListIsAnErrorNamingIt) {
  const auto dir = hf::test::freshTempDir("tum");
  test::writeText(dir / "rgb.txt", "");
  const std::string message = errorOf([&] { TumSource source(dir); });
  EXPECT_NE(message.find((dir / "depth.txt").string()), std::string::npos) << message;
}

TEST(TumSource, NoAssociableFramesIsAnError) {
  const auto dir = hf::test::freshTempDir("tum");
  test::writeText(dir / "rgb.txt", "1.0 rgb/1.png\n");
  test::writeText(dir / "depth.txt", "2.0 depth/2.png\n");
  EXPECT_NE(errorOf([&] { TumSource source(dir); }).find("within 20 ms"), std::string::npos);
}

TEST(TumSource, AFrameOfAnotherSizeOrEightBitDepthIsAnErrorNamingTheFile) {
  const auto dir = hf::test::freshTempDir("tum");
  std::filesystem::create_directories(dir / "rgb");
  std::filesystem::create_directories(dir / "depth");
  test::writeText(dir / "rgb.txt", "1.00 rgb/1.png\n1.10 rgb/2.png\n1.20 rgb/3.png\n");
  test::writeText(dir / "depth.txt", "1.00 depth/1.png\n1.10 depth/2.png\n1.20 depth/3.png\n");
  for (const char* name : {"1", "2", "3"}) {
    writePng(dir / "rgb" / (std::string(name) + ".png"), Image<Rgb8>(8, 6));
    writePng(dir / "depth" / (std::string(name) + ".png"), Image<std::uint16_t>(8, 6, 5000));
  }
  writePng(dir / "rgb" / "2.png", Image<Rgb8>(8, 7));
  writePng(dir / "depth" / "3.png", Image<std::uint8_t>(8, 6));
  TumSource source(dir);
  EXPECT_EQ(source.intrinsics().width, 8);
  EXPECT_FLOAT_EQ(source.next()->depth(3, 3), 1.0f);
  std::string message = errorOf([&] { source.next(); });
  EXPECT_NE(message.find((dir / "rgb" / "2.png").string() + ": image is 8x7"), std::string::npos) << message;
  source.seek(2);
  message = errorOf([&] { source.next(); });
  EXPECT_NE(message.find((dir / "depth" / "3.png").string()), std::string::npos) << message;
  EXPECT_NE(message.find("16-bit"), std::string::npos) << message;
}

}  // namespace
}  // namespace hf::io
