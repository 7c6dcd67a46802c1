#include "hf/io/DatasetWriter.h"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <linux/fs.h>
#include <sys/ioctl.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <thread>

#include "IoTestHelpers.h"
#include "TestSupport.h"
#include "hf/io/AtomicFile.h"
#include "hf/io/CameraFile.h"
#include "hf/io/DatasetReader.h"

namespace hf::io {
namespace {

using test::errorOf;
using test::smallCamera;
using test::syntheticFrame;

// Makes a folder unwritable while alive: by permissions, or for root (who ignores
// them) by the ext4/xfs immutable flag.
class UnwritableFolder {
 public:
  explicit UnwritableFolder(const std::filesystem::path& folder) : folder_(folder) {
    if (::geteuid() != 0) {
      std::filesystem::permissions(folder_, std::filesystem::perms::owner_read | std::filesystem::perms::owner_exec);
      active_ = true;
    } else {
      active_ = setImmutable(true);
    }
  }
  ~UnwritableFolder() {
    if (!active_) return;
    if (::geteuid() != 0)
      std::filesystem::permissions(folder_, std::filesystem::perms::owner_all);
    else
      setImmutable(false);
  }
  bool active() const { return active_; }

 private:
  bool setImmutable(bool on) {
    const int fd = ::open(folder_.c_str(), O_RDONLY | O_DIRECTORY);
    if (fd < 0) return false;
    int flags = 0;
    bool ok = ::ioctl(fd, FS_IOC_GETFLAGS, &flags) == 0;
    flags = on ? (flags | FS_IMMUTABLE_FL) : (flags & ~FS_IMMUTABLE_FL);
    ok = ok && ::ioctl(fd, FS_IOC_SETFLAGS, &flags) == 0;
    ::close(fd);
    return ok;
  }
  std::filesystem::path folder_;
  bool active_ = false;
};

void expectSameFrame(const DatasetFrame& read, const DatasetFrame& written) {
  EXPECT_EQ(read.color, written.color);
  EXPECT_EQ(read.depthMm, written.depthMm);
  EXPECT_EQ(read.mask, written.mask);
  ASSERT_EQ(read.objects.size(), written.objects.size());
  for (std::size_t i = 0; i < read.objects.size(); ++i) {
    EXPECT_EQ(read.objects[i].id, written.objects[i].id);
    EXPECT_EQ(read.objects[i].classId, written.objects[i].classId);
    EXPECT_EQ(read.objects[i].size, written.objects[i].size);
    EXPECT_TRUE(read.objects[i].cameraFromObject.isApprox(written.objects[i].cameraFromObject, 1e-6f));
  }
}

TEST(DatasetWriter, WrittenFramesReadBackExactly) {
  const auto dir = hf::test::freshTempDir("dataset");
  std::vector<DatasetFrame> frames;
  for (int i = 0; i < 12; ++i) frames.push_back(syntheticFrame(32, 24, i));
  {
    DatasetWriter writer(dir, smallCamera(), test::writerOptions(3, 4));
    for (const auto& frame : frames) writer.write(frame);
    writer.close();
    EXPECT_EQ(writer.framesWritten(), 12);
  }
  const DatasetReader reader(dir);
  ASSERT_EQ(reader.frameCount(), 12);
  EXPECT_EQ(reader.info(), smallCamera());
  for (int i = 0; i < 12; ++i) {
    const DatasetFrame read = reader.read(i);
    EXPECT_EQ(read.index, i);
    expectSameFrame(read, frames[std::size_t(i)]);
  }
  EXPECT_EQ(test::temporaryFiles(dir), 0);
}

TEST(DatasetWriter, FilesAreNamedAsDesignMdSays) {
  const auto dir = hf::test::freshTempDir("dataset");
  DatasetWriter writer(dir, smallCamera());
  writer.write(syntheticFrame(32, 24, 0));
  writer.close();
  for (const char* name : {"camera.json", "frame-000000.color.png", "frame-000000.depth.png", "frame-000000.mask.png",
                           "frame-000000.json"})
    EXPECT_TRUE(std::filesystem::exists(dir / name)) << name;
}

TEST(DatasetWriter, ColourMayHaveItsOwnCompressionLevel) {
  const auto dir = hf::test::freshTempDir("dataset");
  const DatasetFrame frame = syntheticFrame(32, 24, 3);
  DatasetWriter::Options options = test::writerOptions(1);
  options.png.compressionLevel = 9;
  options.colorPng = PngWriteOptions{0};
  {
    DatasetWriter writer(dir, smallCamera(), options);
    writer.write(frame);
  }
  // Level 0 stores the 32x24x3 bytes uncompressed.
  EXPECT_GT(std::filesystem::file_size(dir / "frame-000000.color.png"), 32u * 24u * 3u);
  EXPECT_LT(std::filesystem::file_size(dir / "frame-000000.mask.png"), 32u * 24u * 2u);
  expectSameFrame(DatasetReader(dir).read(0), frame);
}

TEST(DatasetWriter, EmptyMaskIsWrittenAsAllBackground) {
  const auto dir = hf::test::freshTempDir("dataset");
  DatasetFrame frame = syntheticFrame(32, 24, 1);
  frame.mask = {};
  {
    DatasetWriter writer(dir, smallCamera());
    writer.write(frame);
  }
  EXPECT_EQ(DatasetReader(dir).read(0).mask, Image<std::uint16_t>(32, 24, 0));
}

TEST(DatasetWriter, CameraJsonIsWrittenBeforeAnyFrame) {
  const auto dir = hf::test::freshTempDir("dataset");
  DatasetWriter writer(dir / "new" / "nested", smallCamera());
  EXPECT_EQ(readCameraFile(dir / "new" / "nested" / "camera.json"), smallCamera());
}

TEST(DatasetWriter, AFolderHoldingADatasetIsRefusedWithoutAppend) {
  const auto dir = hf::test::freshTempDir("dataset");
  { DatasetWriter(dir, smallCamera()).write(syntheticFrame(32, 24, 0)); }
  const std::string message = errorOf([&] { DatasetWriter writer(dir, smallCamera()); });
  EXPECT_NE(message.find("already holds a dataset"), std::string::npos) << message;
  EXPECT_NE(message.find(dir.string()), std::string::npos) << message;
  EXPECT_EQ(DatasetReader(dir).frameCount(), 1);  // untouched
}

TEST(DatasetWriter, AppendContinuesNumberingAfterTheLastFrame) {
  const auto dir = hf::test::freshTempDir("dataset");
  {
    DatasetWriter writer(dir, smallCamera());
    writer.write(syntheticFrame(32, 24, 0));
    writer.write(syntheticFrame(32, 24, 1));
  }
  {
    DatasetWriter writer(dir, smallCamera(), test::writerOptions(0, 32, true));
    EXPECT_EQ(writer.write(syntheticFrame(32, 24, 5)), 2);
  }
  const DatasetReader reader(dir);
  ASSERT_EQ(reader.frameCount(), 3);
  EXPECT_EQ(reader.read(2).color, syntheticFrame(32, 24, 5).color);
}

TEST(DatasetWriter, AppendWithOtherIntrinsicsIsRefused) {
  const auto dir = hf::test::freshTempDir("dataset");
  { DatasetWriter(dir, smallCamera()).write(syntheticFrame(32, 24, 0)); }
  DatasetInfo other = smallCamera();
  other.intrinsics.fx += 1;
  const std::string message = errorOf([&] { DatasetWriter writer(dir, other, test::writerOptions(0, 32, true)); });
  EXPECT_NE(message.find("cannot append"), std::string::npos) << message;
  EXPECT_EQ(readCameraFile(dir / "camera.json"), smallCamera());
}

TEST(DatasetWriter, KeepFrameIndexNamesFilesAfterTheFrameAndRefusesDuplicates) {
  const auto dir = hf::test::freshTempDir("dataset");
  DatasetWriter writer(dir, smallCamera(), test::writerOptions(0, 32, false, true));
  DatasetFrame frame = syntheticFrame(32, 24, 0);
  frame.index = 40;
  EXPECT_EQ(writer.write(frame), 40);
  EXPECT_NE(errorOf([&] { writer.write(frame); }).find("frame-000040 already exists"), std::string::npos);
  writer.close();
  EXPECT_TRUE(std::filesystem::exists(dir / "frame-000040.json"));
  EXPECT_EQ(DatasetReader(dir).read(0).index, 40);
}

TEST(DatasetWriter, AFrameOfAnotherSizeIsRefusedAtWrite) {
  const auto dir = hf::test::freshTempDir("dataset");
  DatasetWriter writer(dir, smallCamera());
  DatasetFrame frame = syntheticFrame(32, 24, 0);
  frame.mask = Image<std::uint16_t>(16, 24);
  const std::string message = errorOf([&] { writer.write(frame); });
  EXPECT_NE(message.find("mask is 16x24, camera.json says 32x24"), std::string::npos) << message;
}

TEST(DatasetWriter, APathUnderARegularFileIsAnErrorNamingIt) {
  const auto dir = hf::test::freshTempDir("dataset");
  test::writeText(dir / "file", "x");
  const std::string message = errorOf([&] { DatasetWriter writer(dir / "file" / "dataset", smallCamera()); });
  EXPECT_NE(message.find((dir / "file" / "dataset").string()), std::string::npos) << message;
  EXPECT_EQ(test::temporaryFiles(dir), 0);
}

TEST(DatasetWriter, AReadOnlyFolderIsAnErrorLeavingNoFiles) {
  const auto dir = hf::test::freshTempDir("dataset");
  std::string message;
  {
    const UnwritableFolder guard(dir);
    if (!guard.active()) GTEST_SKIP() << "cannot make a folder unwritable here (root without the immutable flag)";
    message = errorOf([&] { DatasetWriter writer(dir, smallCamera()); });
  }
  EXPECT_NE(message.find((dir / "camera.json").string()), std::string::npos) << message;
  EXPECT_TRUE(std::filesystem::is_empty(dir));
}

TEST(DatasetWriter, AFolderThatBecomesReadOnlyFailsTheFrameAndLeavesNoFiles) {
  const auto dir = hf::test::freshTempDir("dataset");
  DatasetWriter writer(dir, smallCamera(), test::writerOptions(1));
  std::string message;
  {
    const UnwritableFolder guard(dir);
    if (!guard.active()) GTEST_SKIP() << "cannot make a folder unwritable here (root without the immutable flag)";
    writer.write(syntheticFrame(32, 24, 0));
    message = errorOf([&] { writer.close(); });
  }
  EXPECT_NE(message.find((dir / "frame-000000.color.png").string()), std::string::npos) << message;
  EXPECT_EQ(std::vector<std::filesystem::path>(std::filesystem::directory_iterator(dir), {}),
            std::vector<std::filesystem::path>{dir / "camera.json"});
}

TEST(DatasetWriter, AFailedFrameLeavesNoPartialFilesAndCloseReportsIt) {
  const auto dir = hf::test::freshTempDir("dataset");
  DatasetWriter writer(dir, smallCamera(), test::writerOptions(1));
  // The mask cannot be renamed onto a folder: colour and depth get written first.
  std::filesystem::create_directories(dir / "frame-000000.mask.png" / "blocker");
  writer.write(syntheticFrame(32, 24, 0));
  const std::string message = errorOf([&] { writer.close(); });
  EXPECT_NE(message.find("frame-000000.mask.png"), std::string::npos) << message;
  EXPECT_FALSE(std::filesystem::exists(dir / "frame-000000.color.png"));
  EXPECT_FALSE(std::filesystem::exists(dir / "frame-000000.depth.png"));
  EXPECT_FALSE(std::filesystem::exists(dir / "frame-000000.json"));
  EXPECT_EQ(test::temporaryFiles(dir), 0);
  EXPECT_EQ(writer.framesWritten(), 0);
}

TEST(DatasetWriter, WritesAfterAWorkerFailureThrowTheWorkersError) {
  const auto dir = hf::test::freshTempDir("dataset");
  DatasetWriter writer(dir, smallCamera(), test::writerOptions(1, 1));
  std::filesystem::create_directories(dir / "frame-000000.color.png" / "blocker");
  writer.write(syntheticFrame(32, 24, 0));
  std::string message;
  for (int i = 1; i < 200 && message.empty(); ++i) {
    try {
      writer.write(syntheticFrame(32, 24, i));
    } catch (const Error& e) {
      message = e.what();
    }
  }
  EXPECT_NE(message.find("frame-000000.color.png"), std::string::npos) << message;
  EXPECT_NO_THROW(writer.close());  // already reported
}

TEST(DatasetWriter, DestructorOfAFailedWriterDoesNotThrow) {
  const auto dir = hf::test::freshTempDir("dataset");
  std::filesystem::create_directories(dir / "frame-000000.json" / "blocker");
  EXPECT_NO_THROW({
    DatasetWriter writer(dir, smallCamera());
    writer.write(syntheticFrame(32, 24, 0));
  });
}

TEST(DatasetWriter, ASmallQueueBlocksTheProducerAndNeverDropsFrames) {
  const auto dir = hf::test::freshTempDir("dataset");
  constexpr int kFrames = 40;
  std::vector<DatasetFrame> frames;
  for (int i = 0; i < kFrames; ++i) frames.push_back(syntheticFrame(64, 48, i));
  DatasetWriter writer(dir, smallCamera(64, 48), test::writerOptions(1, 2));
  // Copying a frame is far faster than encoding it, so without back-pressure the
  // producer would run ahead by nearly all frames.
  int maxAhead = 0;
  for (int i = 0; i < kFrames; ++i) {
    writer.write(frames[std::size_t(i)]);
    maxAhead = std::max(maxAhead, int(i + 1 - writer.framesWritten()));
  }
  // At most the queue's capacity plus the frame the worker is encoding.
  EXPECT_LE(maxAhead, 2 + 1);
  writer.close();
  EXPECT_EQ(writer.framesWritten(), kFrames);
  const DatasetReader reader(dir);
  ASSERT_EQ(reader.frameCount(), kFrames);
  for (int i = 0; i < kFrames; ++i) EXPECT_EQ(reader.read(i).color, frames[std::size_t(i)].color) << i;
}

TEST(DatasetWriter, QueuedCountsFramesAcceptedButNotYetWritten) {
  const auto dir = hf::test::freshTempDir("dataset");
  constexpr int kFrames = 40;
  DatasetWriter writer(dir, smallCamera(64, 48), test::writerOptions(1, 2));
  EXPECT_EQ(writer.queued(), 0);
  std::int64_t maxQueued = 0;
  for (int i = 0; i < kFrames; ++i) {
    writer.write(syntheticFrame(64, 48, i));
    // queued() first: frames can only move from queued to written in between.
    const std::int64_t queued = writer.queued();
    const std::int64_t written = writer.framesWritten();
    EXPECT_GE(queued + written, i + 1) << i;
    EXPECT_LE(queued, 2 + 1) << i;  // the queue's capacity plus the frame being encoded
    maxQueued = std::max(maxQueued, queued);
  }
  EXPECT_GE(maxQueued, 1);  // encoding is slower than handing over a frame
  writer.close();
  EXPECT_EQ(writer.queued(), 0);
  EXPECT_EQ(writer.framesWritten(), kFrames);
}

TEST(DatasetWriter, QueuedIsZeroAfterAWorkerFailure) {
  const auto dir = hf::test::freshTempDir("dataset");
  DatasetWriter writer(dir, smallCamera(), test::writerOptions(1, 4));
  std::filesystem::create_directories(dir / "frame-000000.color.png" / "blocker");
  // Writes after the failure throw its error; those queued before it are dropped.
  for (int i = 0; i < 3; ++i) {
    try {
      writer.write(syntheticFrame(32, 24, i));
    } catch (const Error&) {
      break;
    }
  }
  try {
    writer.close();
  } catch (const Error&) {
  }
  EXPECT_EQ(writer.queued(), 0);  // the failed frame and those dropped after it
  EXPECT_EQ(writer.framesWritten(), 0);
}

TEST(DatasetWriter, WriteAfterCloseIsAnError) {
  const auto dir = hf::test::freshTempDir("dataset");
  DatasetWriter writer(dir, smallCamera());
  writer.close();
  EXPECT_NE(errorOf([&] { writer.write(syntheticFrame(32, 24, 0)); }).find("after close"), std::string::npos);
}

// --- re-writing a frame's labels -------------------------------------------------

std::vector<std::filesystem::path> filesOf(const std::filesystem::path& folder) {
  std::vector<std::filesystem::path> files;
  for (const auto& entry : std::filesystem::directory_iterator(folder)) files.push_back(entry.path().filename());
  std::sort(files.begin(), files.end());
  return files;
}

std::filesystem::path writeThreeFrames(const std::string& name) {
  const auto folder = hf::test::freshTempDir(name) / "ds";
  DatasetWriter writer(folder, smallCamera(), test::writerOptions(1));
  for (int i = 0; i < 3; ++i) writer.write(syntheticFrame(32, 24, i));
  writer.close();
  return folder;
}

TEST(DatasetWriter, RewriteFrameLabelsReplacesTheMaskAndJsonOfChosenFramesOnly) {
  const auto folder = writeThreeFrames("relabel");
  const auto colorBefore = readFileBytes(folder / "frame-000001.color.png");
  const auto frame2Mask = readFileBytes(folder / "frame-000002.mask.png");
  const auto frame2Json = readFileText(folder / "frame-000002.json");
  FrameLabels labels;
  labels.index = 1;
  labels.mask = Image<std::uint16_t>(32, 24, 7);
  ObjectAnnotation object = syntheticFrame(32, 24, 1).objects[0];
  object.id = 7;
  labels.objects = {object};
  FrameLabels cleared;
  cleared.index = 0;  // no mask, no objects: the frame keeps no labels
  rewriteFrameLabels(folder, {labels, cleared});

  const DatasetReader reader(folder);
  ASSERT_EQ(reader.frameCount(), 3);
  const DatasetFrame one = reader.read(1);
  EXPECT_EQ(one.mask, labels.mask);
  ASSERT_EQ(one.objects.size(), 1u);
  EXPECT_EQ(one.objects[0].id, 7);
  const DatasetFrame zero = reader.read(0);
  EXPECT_TRUE(zero.objects.empty());
  EXPECT_EQ(zero.mask, Image<std::uint16_t>(32, 24, 0));
  EXPECT_EQ(readFileBytes(folder / "frame-000001.color.png"), colorBefore) << "colour untouched";
  EXPECT_EQ(readFileBytes(folder / "frame-000002.mask.png"), frame2Mask) << "frames not named untouched";
  EXPECT_EQ(readFileText(folder / "frame-000002.json"), frame2Json);
  EXPECT_TRUE(datasetFrameComplete(folder, 2));
  EXPECT_FALSE(datasetFrameComplete(folder, 3));
  EXPECT_EQ(readDatasetFrameDepth(folder, 1), syntheticFrame(32, 24, 1).depthMm);
}

TEST(DatasetWriter, ARefusedRewriteLeavesEveryOldFile) {
  const auto folder = writeThreeFrames("relabel-refused");
  const auto before = filesOf(folder);
  const auto mask0 = readFileBytes(folder / "frame-000000.mask.png");
  const auto json0 = readFileText(folder / "frame-000000.json");
  FrameLabels good;
  good.index = 0;
  good.mask = Image<std::uint16_t>(32, 24, 3);
  FrameLabels missing;
  missing.index = 5;
  EXPECT_NE(errorOf([&] { rewriteFrameLabels(folder, {good, missing}); }).find("frame-000005 is not in the folder"),
            std::string::npos);
  FrameLabels wrongSize;
  wrongSize.index = 1;
  wrongSize.mask = Image<std::uint16_t>(16, 12, 1);
  EXPECT_NE(errorOf([&] { rewriteFrameLabels(folder, {good, wrongSize}); }).find("16x12"), std::string::npos);
  EXPECT_THROW(rewriteFrameLabels(folder, {good, good}), Error) << "a frame twice";
  EXPECT_EQ(readFileBytes(folder / "frame-000000.mask.png"), mask0);
  EXPECT_EQ(readFileText(folder / "frame-000000.json"), json0);
  EXPECT_EQ(filesOf(folder), before) << "no temporary left behind";

  // A folder that cannot be written: the new files cannot be made, the old ones stay.
  UnwritableFolder locked(folder);
  if (!locked.active()) GTEST_SKIP() << "cannot make the folder unwritable here";
  EXPECT_THROW(rewriteFrameLabels(folder, {good}), Error);
  EXPECT_EQ(readFileBytes(folder / "frame-000000.mask.png"), mask0);
  EXPECT_EQ(filesOf(folder), before);
}

}  // namespace
}  // namespace hf::io
