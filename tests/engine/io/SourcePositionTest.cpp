// position(), seek() and read(timeout) alike for every file source kind: TUM, 7-Scenes,
// dataset and .oni.

#include <gtest/gtest.h>

#include <chrono>

#include "IoTestHelpers.h"
#include "TestSupport.h"
#include "hf/Config.h"
#include "hf/io/DatasetSource.h"
#include "hf/io/FrameSource.h"
#include "hf/io/OpenNISource.h"
#include "hf/io/SevenScenesSource.h"
#include "hf/io/TumSource.h"

namespace hf::io {
namespace {

constexpr std::chrono::milliseconds kNoWait{0};

// Reads, seeks back and forth and reads past the end, checking position() at each step.
void expectPositionsFollowReadsAndSeeks(FrameSource& source) {
  ASSERT_TRUE(source.frameCount().has_value());
  const std::int64_t count = *source.frameCount();
  ASSERT_GE(count, 3);
  EXPECT_EQ(source.position(), 0);
  auto frame = source.next();
  ASSERT_TRUE(frame.has_value());
  EXPECT_EQ(frame->index, 0);
  EXPECT_EQ(source.position(), 1);
  ASSERT_TRUE(source.next().has_value());
  EXPECT_EQ(source.position(), 2);

  source.seek(0);
  EXPECT_EQ(source.position(), 0);
  frame = source.next();
  ASSERT_TRUE(frame.has_value());
  EXPECT_EQ(frame->index, 0);

  source.seek(count - 1);
  EXPECT_EQ(source.position(), count - 1);
  FrameRead read = source.read(kNoWait);
  ASSERT_EQ(read.status, ReadStatus::Frame);
  EXPECT_EQ(read.frame->index, count - 1);
  EXPECT_EQ(source.position(), count);
  read = source.read(kNoWait);
  EXPECT_EQ(read.status, ReadStatus::End);
  EXPECT_FALSE(read.frame.has_value());
  EXPECT_EQ(source.position(), count);

  source.seek(1);
  read = source.read(kNoWait);
  ASSERT_EQ(read.status, ReadStatus::Frame);
  EXPECT_EQ(read.frame->index, 1);
  EXPECT_EQ(source.position(), 2);
}

TEST(SourcePosition, TumFolder) {
  HF_REQUIRE_SHARED_DATA(data, "tum/fr1-360-5frames");
  TumSource source(test::buildFr1Folder(data, hf::test::freshTempDir("tum")));
  expectPositionsFollowReadsAndSeeks(source);
}

TEST(SourcePosition, SevenScenesFolder) {
  HF_REQUIRE_SHARED_DATA(data, "7scenes-redkitchen-000-299/data");
  SevenScenesSource source(data);
  expectPositionsFollowReadsAndSeeks(source);
}

TEST(SourcePosition, DatasetFolder) {
  const auto dir = hf::test::freshTempDir("dataset");
  {
    DatasetWriter writer(dir, test::smallCamera(), test::writerOptions(1));
    for (int i = 0; i < 4; ++i) writer.write(test::syntheticFrame(32, 24, i));
  }
  DatasetSource source(dir);
  expectPositionsFollowReadsAndSeeks(source);
}

TEST(SourcePosition, OniRecording) {
  if (!HF_HAVE_OPENNI2) GTEST_SKIP() << "built without OpenNI2";
  HF_REQUIRE_SHARED_DATA(path, "oni/bin/data/test.oni");
  auto source = openOpenNISource(path.string());
  expectPositionsFollowReadsAndSeeks(*source);
}

TEST(SourcePosition, FileSourcesIgnoreInterrupt) {
  const auto dir = hf::test::freshTempDir("dataset");
  {
    DatasetWriter writer(dir, test::smallCamera(), test::writerOptions(1));
    writer.write(test::syntheticFrame(32, 24, 0));
  }
  DatasetSource source(dir);
  source.interrupt();
  EXPECT_EQ(source.read(kNoWait).status, ReadStatus::Frame);
  EXPECT_EQ(source.read(kNoWait).status, ReadStatus::End);
}

}  // namespace
}  // namespace hf::io
