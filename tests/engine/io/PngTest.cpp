#include <gtest/gtest.h>

#include <sys/resource.h>
#include <sys/stat.h>

#include <csignal>

#include <fstream>

#include "TestSupport.h"
#include "hf/core/Error.h"
#include "hf/io/AtomicFile.h"
#include "hf/io/Jpeg.h"
#include "hf/io/Png.h"

namespace hf::io {
namespace {

Image<Rgb8> gradientColor(int w, int h) {
  Image<Rgb8> image(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) image(x, y) = Rgb8{std::uint8_t(x), std::uint8_t(y), std::uint8_t(x ^ y)};
  return image;
}

Image<std::uint16_t> rampDepth(int w, int h) {
  Image<std::uint16_t> image(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) image(x, y) = std::uint16_t(500 + 97 * x + 1013 * y);  // uses both bytes
  return image;
}

int entryCount(const std::filesystem::path& dir) {
  int entries = 0;
  for ([[maybe_unused]] const auto& entry : std::filesystem::directory_iterator(dir)) ++entries;
  return entries;
}

std::string errorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(Png, ColourRoundTripIsExactAtEveryLevel) {
  const auto image = gradientColor(67, 41);
  for (int level : {0, 1, 6, 9}) EXPECT_EQ(decodePngRgb(encodePng(image, {level}), "mem"), image) << level;
}

TEST(Png, EveryStrategyRoundTripsExactly) {
  for (PngStrategy strategy : {PngStrategy::Default, PngStrategy::HuffmanOnly, PngStrategy::Rle}) {
    const PngWriteOptions options{1, strategy};
    EXPECT_EQ(decodePngRgb(encodePng(gradientColor(50, 20), options), "c"), gradientColor(50, 20));
    EXPECT_EQ(decodePngGray16(encodePng(rampDepth(50, 20), options), "d"), rampDepth(50, 20));
  }
}

TEST(Png, SixteenBitRoundTripKeepsByteOrder) {
  const auto image = rampDepth(64, 48);
  const auto decoded = decodePngGray16(encodePng(image), "mem");
  EXPECT_EQ(decoded, image);
  EXPECT_EQ(decoded(1, 0), 597);
}

TEST(Png, EightBitGreyRoundTrip) {
  Image<std::uint8_t> image(10, 3, 200);
  image(4, 1) = 3;
  EXPECT_EQ(decodePngGray8(encodePng(image), "mem"), image);
}

TEST(Png, FileWriteIsAtomicAndReadsBack) {
  const auto dir = test::freshTempDir("png");
  writePng(dir / "c.png", gradientColor(20, 10));
  EXPECT_EQ(readPngRgb(dir / "c.png"), gradientColor(20, 10));
  EXPECT_EQ(entryCount(dir), 1) << "a temporary file was left behind";
}

TEST(Png, EightBitDepthWhereSixteenIsExpectedIsNamed) {
  const auto dir = test::freshTempDir("png");
  writePng(dir / "depth.png", Image<std::uint8_t>(8, 8, 1));
  const std::string message = errorOf([&] { readPngGray16(dir / "depth.png"); });
  EXPECT_NE(message.find("depth.png"), std::string::npos) << message;
  EXPECT_NE(message.find("expected a 16-bit grey PNG"), std::string::npos) << message;
  EXPECT_NE(message.find("8-bit grey"), std::string::npos) << message;
}

TEST(Png, ColourWhereGreyIsExpectedIsAnError) {
  EXPECT_NE(errorOf([] { decodePngGray16(encodePng(gradientColor(4, 4)), "mask.png"); }).find("8-bit RGB"),
            std::string::npos);
  EXPECT_THROW(decodePngGray8(encodePng(rampDepth(4, 4)), "x.png"), Error);
}

TEST(Png, GreyAndSixteenBitFilesConvertToColour) {
  Image<std::uint8_t> grey(3, 2, 77);
  const auto colour = decodePngRgb(encodePng(grey), "g.png");
  EXPECT_EQ(colour(2, 1), (Rgb8{77, 77, 77}));
  Image<std::uint16_t> deep(3, 2, 0xFFFF);
  EXPECT_EQ(decodePngRgb(encodePng(deep), "d.png")(0, 0), (Rgb8{255, 255, 255}));
}

TEST(Png, MissingFileIsNamed) {
  const std::string message = errorOf([] { readPngRgb("/nonexistent/frame-000001.color.png"); });
  EXPECT_NE(message.find("frame-000001.color.png"), std::string::npos) << message;
  EXPECT_NE(message.find("does not exist"), std::string::npos) << message;
}

TEST(Png, TruncatedFileIsCorruptNotACrash) {
  const auto bytes = encodePng(gradientColor(64, 64), {0});
  for (std::size_t keep : {std::size_t(0), std::size_t(7), std::size_t(8), std::size_t(40), bytes.size() / 2,
                           bytes.size() - 13}) {
    const std::vector<std::uint8_t> cut(bytes.begin(), bytes.begin() + std::ptrdiff_t(keep));
    const std::string message = errorOf([&] { decodePngRgb(cut, "cut.png"); });
    EXPECT_NE(message.find("cut.png"), std::string::npos) << keep << ": " << message;
  }
}

TEST(Png, FlippedBytesAreReportedAsCorrupt) {
  auto bytes = encodePng(gradientColor(32, 32), {6});
  for (std::size_t i = 40; i < bytes.size(); i += 29) bytes[i] ^= 0x5A;
  EXPECT_NE(errorOf([&] { decodePngRgb(bytes, "bad.png"); }).find("corrupt PNG"), std::string::npos);
}

TEST(Png, NotAPngIsSaidSo) {
  const std::string text = "hello, I am a text file";
  const std::vector<std::uint8_t> bytes(text.begin(), text.end());
  EXPECT_NE(errorOf([&] { decodePngRgb(bytes, "t.png"); }).find("not a PNG"), std::string::npos);
}

TEST(Png, WriteIntoAMissingFolderFailsCleanly) {
  const auto dir = test::freshTempDir("png");
  const std::string message = errorOf([&] { writePng(dir / "no" / "such" / "x.png", gradientColor(2, 2)); });
  EXPECT_NE(message.find("x.png"), std::string::npos) << message;
}

TEST(Png, FailedWriteKeepsThePreviousFile) {
  if (::geteuid() == 0) GTEST_SKIP() << "root ignores folder permissions";
  const auto dir = test::freshTempDir("png");
  writePng(dir / "keep.png", gradientColor(4, 4));
  ::chmod(dir.c_str(), 0555);
  EXPECT_THROW(writePng(dir / "keep.png", gradientColor(8, 8)), Error);
  ::chmod(dir.c_str(), 0755);
  EXPECT_EQ(readPngRgb(dir / "keep.png"), gradientColor(4, 4));
}

TEST(AtomicFile, FailedRenameLeavesNoTemporaryBehind) {
  const auto dir = test::freshTempDir("atomic");
  std::filesystem::create_directories(dir / "target" / "occupied");  // a non-empty folder cannot be replaced
  const std::string message = errorOf([&] { writeFileAtomic(dir / "target", std::string(100, 'x')); });
  EXPECT_NE(message.find("target"), std::string::npos) << message;
  EXPECT_NE(message.find("rename"), std::string::npos) << message;
  EXPECT_EQ(entryCount(dir), 1) << "a temporary file was left behind";
}

// A file-size limit makes write() fail part-way with EFBIG, as a full disk fails with
// ENOSPC: the earlier file under the name must survive and no temporary may remain.
TEST(AtomicFile, WriteThatFailsPartWayKeepsThePreviousFile) {
  const auto dir = test::freshTempDir("atomic");
  writeFileAtomic(dir / "frame.json", std::string("[]"));
  rlimit saved{};
  ASSERT_EQ(::getrlimit(RLIMIT_FSIZE, &saved), 0);
  auto* previousHandler = std::signal(SIGXFSZ, SIG_IGN);
  rlimit small = saved;
  small.rlim_cur = 4096;
  ASSERT_EQ(::setrlimit(RLIMIT_FSIZE, &small), 0);
  const std::string message = errorOf([&] { writeFileAtomic(dir / "frame.json", std::string(100000, 'x')); });
  ::setrlimit(RLIMIT_FSIZE, &saved);
  std::signal(SIGXFSZ, previousHandler);
  EXPECT_NE(message.find("frame.json"), std::string::npos) << message;
  EXPECT_EQ(readFileText(dir / "frame.json"), "[]");
  EXPECT_EQ(entryCount(dir), 1) << "a temporary file was left behind";
}

TEST(Jpeg, SevenScenesColourFrameDecodes) {
  if (!jpegSupported()) GTEST_SKIP() << "built without JPEG";
  HF_REQUIRE_SHARED_DATA(dir, "7scenes-redkitchen-000-299/data");
  const Image<Rgb8> image = readColorImage(dir / "frame-000000.color.jpg");
  EXPECT_EQ(image.width(), 640);
  EXPECT_EQ(image.height(), 480);
  long sum = 0;
  for (int i = 0; i < 640; ++i) sum += image(i, 240).r + image(i, 240).g + image(i, 240).b;
  EXPECT_GT(sum, 0) << "decoded an all-black row";
}

TEST(Jpeg, TruncatedAndNonJpegAreErrors) {
  if (!jpegSupported()) GTEST_SKIP() << "built without JPEG";
  HF_REQUIRE_SHARED_DATA(dir, "7scenes-redkitchen-000-299/data");
  auto bytes = readFileBytes(dir / "frame-000000.color.jpg");
  bytes.resize(bytes.size() / 3);
  // libjpeg pads a truncated stream with grey and warns; either a clean image or an error is fine,
  // a crash is not.
  try {
    const auto image = decodeJpegRgb(bytes, "cut.jpg");
    EXPECT_EQ(image.width(), 640);
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("cut.jpg"), std::string::npos);
  }
  EXPECT_NE(errorOf([] { decodeJpegRgb(std::vector<std::uint8_t>{1, 2, 3, 4, 5}, "n.jpg"); }).find("not a JPEG"),
            std::string::npos);
  EXPECT_NE(errorOf([] { readColorImage("x.bmp"); }).find("unknown colour image type"), std::string::npos);
}

}  // namespace
}  // namespace hf::io
