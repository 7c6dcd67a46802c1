#include "hf/io/DatasetReader.h"

#include <gtest/gtest.h>

#include "IoTestHelpers.h"
#include "TestSupport.h"
#include "hf/io/DatasetWriter.h"
#include "hf/io/Png.h"

namespace hf::io {
namespace {

using test::errorOf;
using test::smallCamera;
using test::syntheticFrame;

std::filesystem::path writeDataset(const std::filesystem::path& dir, int frames, int width = 32, int height = 24) {
  DatasetWriter writer(dir, smallCamera(width, height));
  for (int i = 0; i < frames; ++i) writer.write(syntheticFrame(width, height, i));
  writer.close();
  return dir;
}

TEST(DatasetReader, AFolderOfDatasetFoldersIsOneDatasetInSortedOrder) {
  const auto root = hf::test::freshTempDir("datasets");
  writeDataset(root / "b-second", 2);
  writeDataset(root / "a-first", 3, 16, 12);
  std::filesystem::create_directories(root / "c-not-a-dataset");
  const DatasetReader reader(root);
  ASSERT_EQ(reader.sequenceCount(), 2);
  EXPECT_EQ(reader.sequences()[0].name, "a-first");
  EXPECT_EQ(reader.sequences()[1].name, "b-second");
  EXPECT_EQ(reader.frameCount(), 5);
  EXPECT_EQ(reader.sequenceOf(2), 0);
  EXPECT_EQ(reader.sequenceOf(3), 1);
  EXPECT_EQ(reader.info(0).intrinsics.width, 16);
  EXPECT_EQ(reader.paths(4).json, root / "b-second" / "frame-000001.json");
  EXPECT_EQ(reader.read(3).color, syntheticFrame(32, 24, 0).color);
  EXPECT_TRUE(DatasetReader::isDataset(root));
  EXPECT_FALSE(DatasetReader::isSequenceFolder(root));
}

TEST(DatasetReader, FramesAreFoundByTheirJsonAndSortedByNumber) {
  const auto dir = writeDataset(hf::test::freshTempDir("dataset"), 3);
  std::filesystem::remove(dir / "frame-000001.json");
  test::writeText(dir / "frame-notanumber.json", "[]");
  test::writeText(dir / "frame-000002.json.bak", "[]");
  const DatasetReader reader(dir);
  ASSERT_EQ(reader.frameCount(), 2);
  EXPECT_EQ(reader.read(1).index, 2);
}

TEST(DatasetReader, OutOfRangeFrameIsAnError) {
  const auto dir = writeDataset(hf::test::freshTempDir("dataset"), 1);
  const DatasetReader reader(dir);
  EXPECT_NE(errorOf([&] { reader.read(1); }).find("no frame 1"), std::string::npos);
  EXPECT_NE(errorOf([&] { reader.read(-1); }).find("no frame -1"), std::string::npos);
}

TEST(DatasetReader, AFolderWithoutCameraJsonIsNotADataset) {
  const auto dir = hf::test::freshTempDir("dataset");
  test::writeText(dir / "frame-000000.json", "[]");
  const std::string message = errorOf([&] { DatasetReader reader(dir); });
  EXPECT_NE(message.find("is not a dataset folder"), std::string::npos) << message;
  EXPECT_FALSE(DatasetReader::isDataset(dir));
  EXPECT_NE(errorOf([&] { DatasetReader reader(dir / "missing"); }).find("does not exist"), std::string::npos);
}

TEST(DatasetReader, BadCameraJsonIsReportedWhenOpening) {
  const auto dir = writeDataset(hf::test::freshTempDir("dataset"), 1);
  test::writeText(dir / "camera.json", R"({"fx":525,"fy":525,"cx":1,"cy":1,"width":"640","height":480})");
  const std::string message = errorOf([&] { DatasetReader reader(dir); });
  EXPECT_NE(message.find((dir / "camera.json").string() + ": field \"width\" must be an integer, got string"),
            std::string::npos)
      << message;
}

struct BadFrameCase {
  const char* name;
  const char* file;                                   // which file of frame 0 is damaged
  std::function<void(const std::filesystem::path&)> damage;
  const char* expected;                               // part of the message
};

void PrintTo(const BadFrameCase& c, std::ostream* out) { *out << c.name; }

class DatasetReaderBadFrame : public ::testing::TestWithParam<BadFrameCase> {};

TEST_P(DatasetReaderBadFrame, IsAnErrorNamingTheFile) {
  const BadFrameCase& c = GetParam();
  const auto dir = writeDataset(hf::test::freshTempDir("dataset"), 2);
  c.damage(dir / c.file);
  const DatasetReader reader(dir);
  const std::string message = errorOf([&] { reader.read(0); });
  EXPECT_NE(message.find((dir / c.file).string()), std::string::npos) << message;
  EXPECT_NE(message.find(c.expected), std::string::npos) << message;
  EXPECT_NO_THROW(reader.read(1));
}

const BadFrameCase kBadFrames[] = {
    {"MissingColour", "frame-000000.color.png", [](const auto& p) { std::filesystem::remove(p); }, "does not exist"},
    {"MissingDepth", "frame-000000.depth.png", [](const auto& p) { std::filesystem::remove(p); }, "does not exist"},
    {"MissingMask", "frame-000000.mask.png", [](const auto& p) { std::filesystem::remove(p); }, "does not exist"},
    {"TruncatedColour", "frame-000000.color.png",
     [](const auto& p) { std::filesystem::resize_file(p, std::filesystem::file_size(p) / 2); }, "PNG"},
    {"CorruptDepth", "frame-000000.depth.png", [](const auto& p) { test::writeText(p, "not a png at all"); }, "not a PNG"},
    {"EightBitDepth", "frame-000000.depth.png",
     [](const auto& p) { writePng(p, Image<std::uint8_t>(32, 24, 7)); }, "16-bit"},
    {"EightBitMask", "frame-000000.mask.png",
     [](const auto& p) { writePng(p, Image<std::uint8_t>(32, 24, 0)); }, "16-bit"},
    {"ColourOfAnotherSize", "frame-000000.color.png",
     [](const auto& p) { writePng(p, Image<Rgb8>(64, 24)); }, "image is 64x24, but"},
    {"DepthOfAnotherSize", "frame-000000.depth.png",
     [](const auto& p) { writePng(p, Image<std::uint16_t>(32, 25)); }, "image is 32x25, but"},
    {"MalformedJson", "frame-000000.json", [](const auto& p) { test::writeText(p, "[{\"id\":1,"); }, "invalid JSON"},
    {"WronglyTypedJson", "frame-000000.json",
     [](const auto& p) { test::writeText(p, R"([{"id":1,"class":"chair","object_transform":[0,0,1,0,0,0,1,1,1,1]}])"); },
     "field \"[0].class\" must be an integer, got string"},
    {"NanInTransform", "frame-000000.json",
     [](const auto& p) { test::writeText(p, R"([{"id":1,"class":1,"object_transform":[0,NaN,1,0,0,0,1,1,1,1]}])"); },
     "must be a finite number"},
    {"ZeroBoxSize", "frame-000000.json",
     [](const auto& p) { test::writeText(p, R"([{"id":1,"class":1,"object_transform":[0,0,1,0,0,0,1,0,1,1]}])"); },
     "must be positive"},
};

INSTANTIATE_TEST_SUITE_P(Cases, DatasetReaderBadFrame, ::testing::ValuesIn(kBadFrames),
                         [](const auto& param) { return std::string(param.param.name); });

}  // namespace
}  // namespace hf::io
