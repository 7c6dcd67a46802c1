#include "hf/io/OpenNISource.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <thread>
#include <vector>

#include "IoTestHelpers.h"
#include "TestSupport.h"
#include "hf/Config.h"
#include "hf/core/Error.h"

namespace hf::io {
namespace {

using test::errorOf;

constexpr const char* kTestOni = "oni/bin/data/test.oni";

#define HF_REQUIRE_OPENNI2() \
  if (!HF_HAVE_OPENNI2) GTEST_SKIP() << "built without OpenNI2"

double validFraction(const Image<float>& depth) {
  const auto valid = std::count_if(depth.data(), depth.data() + depth.pixelCount(), [](float d) { return d > 0; });
  return double(valid) / double(depth.pixelCount());
}

std::vector<Frame> readAll(FrameSource& source) {
  std::vector<Frame> frames;
  while (auto frame = source.next()) frames.push_back(std::move(*frame));
  return frames;
}

TEST(OpenNISource, PlaysTheTwelveVgaFramesOfTheTestRecordingOnce) {
  HF_REQUIRE_OPENNI2();
  HF_REQUIRE_SHARED_DATA(path, kTestOni);
  auto source = openOpenNISource(path.string());

  EXPECT_EQ(source->kind(), SourceKind::Oni);
  EXPECT_EQ(source->location(), path.string());
  EXPECT_FALSE(source->hasGroundTruth());
  ASSERT_TRUE(source->frameCount().has_value());
  EXPECT_EQ(*source->frameCount(), 12);

  const std::vector<Frame> frames = readAll(*source);
  ASSERT_EQ(frames.size(), 12u);
  EXPECT_FALSE(source->next().has_value()) << "playback must not repeat";
  for (std::size_t i = 0; i < frames.size(); ++i) {
    const Frame& frame = frames[i];
    EXPECT_EQ(frame.index, std::int64_t(i));
    ASSERT_EQ(frame.depth.width(), 640);
    ASSERT_EQ(frame.depth.height(), 480);
    EXPECT_TRUE(frame.color.sameSize(frame.depth));
    EXPECT_GT(validFraction(frame.depth), 0.5) << "frame " << i;
    if (i > 0) {
      // 30 Hz recording: about 33 ms apart, in seconds.
      EXPECT_NEAR(frame.timestamp - frames[i - 1].timestamp, 1.0 / 30.0, 0.005) << "frame " << i;
    }
  }
}

TEST(OpenNISource, DepthIsInMetresWithinTheKinectRange) {
  HF_REQUIRE_OPENNI2();
  HF_REQUIRE_SHARED_DATA(path, kTestOni);
  auto source = openOpenNISource(path.string());
  const auto frame = source->next();
  ASSERT_TRUE(frame.has_value());
  float lo = 1e9f, hi = 0.0f;
  for (std::int64_t i = 0; i < frame->depth.pixelCount(); ++i) {
    const float d = frame->depth.data()[i];
    ASSERT_TRUE(std::isfinite(d));
    if (d > 0) lo = std::min(lo, d), hi = std::max(hi, d);
  }
  EXPECT_GT(lo, 0.3f);
  EXPECT_LT(hi, 10.0f);
  EXPECT_LT(lo, hi);
}

TEST(OpenNISource, ColourIsDecoded) {
  HF_REQUIRE_OPENNI2();
  HF_REQUIRE_SHARED_DATA(path, kTestOni);
  auto source = openOpenNISource(path.string());
  const auto frame = source->next();
  ASSERT_TRUE(frame.has_value());
  double sum = 0;
  for (std::int64_t i = 0; i < frame->color.pixelCount(); ++i) {
    const Rgb8 p = frame->color.data()[i];
    sum += p.r + p.g + p.b;
  }
  EXPECT_GT(sum / double(3 * frame->color.pixelCount()), 10.0) << "colour is (nearly) black";
}

TEST(OpenNISource, IntrinsicsComeFromTheFieldOfView) {
  HF_REQUIRE_OPENNI2();
  HF_REQUIRE_SHARED_DATA(path, kTestOni);
  const Intrinsics intrinsics = openOpenNISource(path.string())->intrinsics();
  EXPECT_EQ(intrinsics.width, 640);
  EXPECT_EQ(intrinsics.height, 480);
  // A Kinect v1 / PrimeSense camera: fields of view of about 58-63 x 45-49 degrees.
  EXPECT_GT(intrinsics.fx, 500.0f);
  EXPECT_LT(intrinsics.fx, 600.0f);
  EXPECT_NEAR(intrinsics.fy, intrinsics.fx, 0.02f * intrinsics.fx);
  EXPECT_FLOAT_EQ(intrinsics.cx, 319.5f);
  EXPECT_FLOAT_EQ(intrinsics.cy, 239.5f);
}

TEST(OpenNISource, SeeksBackwardsForwardsAndAfterTheEnd) {
  HF_REQUIRE_OPENNI2();
  HF_REQUIRE_SHARED_DATA(path, kTestOni);
  auto source = openOpenNISource(path.string());
  const std::vector<Frame> frames = readAll(*source);
  ASSERT_EQ(frames.size(), 12u);

  source->seek(3);  // after the end of playback
  auto frame = source->next();
  ASSERT_TRUE(frame.has_value());
  EXPECT_EQ(frame->index, 3);
  EXPECT_DOUBLE_EQ(frame->timestamp, frames[3].timestamp);
  EXPECT_TRUE(frame->depth == frames[3].depth);

  source->seek(9);  // forwards
  frame = source->next();
  ASSERT_TRUE(frame.has_value());
  EXPECT_EQ(frame->index, 9);
  EXPECT_DOUBLE_EQ(frame->timestamp, frames[9].timestamp);

  source->seek(0);  // backwards
  EXPECT_EQ(readAll(*source).size(), 12u);

  source->seek(12);  // the end
  EXPECT_FALSE(source->next().has_value());
}

TEST(OpenNISource, SeekOutsideTheRecordingIsAnError) {
  HF_REQUIRE_OPENNI2();
  HF_REQUIRE_SHARED_DATA(path, kTestOni);
  auto source = openOpenNISource(path.string());
  EXPECT_THROW(source->seek(13), Error);
  EXPECT_THROW(source->seek(-1), Error);
}

TEST(OpenNISource, SourcesOfTheSameRecordingPlayIndependently) {
  HF_REQUIRE_OPENNI2();
  HF_REQUIRE_SHARED_DATA(path, kTestOni);
  auto first = openOpenNISource(path.string());
  auto second = openOpenNISource(path.string());
  // OpenNI2 would hand both the same player; reading one must not advance the other.
  for (std::int64_t i = 0; i < 12; ++i) {
    const auto a = first->next();
    const auto b = second->next();
    ASSERT_TRUE(a && b) << "frame " << i;
    EXPECT_EQ(a->index, i);
    EXPECT_EQ(b->index, i);
    EXPECT_DOUBLE_EQ(a->timestamp, b->timestamp);
  }
  EXPECT_FALSE(first->next().has_value());
}

TEST(OpenNISource, ClosingOneSourceLeavesTheRuntimeToTheOthers) {
  HF_REQUIRE_OPENNI2();
  HF_REQUIRE_SHARED_DATA(path, kTestOni);
  auto first = openOpenNISource(path.string());
  ASSERT_TRUE(openOpenNISource(path.string())->next().has_value());
  EXPECT_EQ(readAll(*first).size(), 12u);
  first.reset();
  // The last source shut OpenNI2 down; a new one must bring it up again.
  EXPECT_EQ(readAll(*openOpenNISource(path.string())).size(), 12u);
}

TEST(OpenNISource, MissingFileIsAClearError) {
  HF_REQUIRE_OPENNI2();
  try {
    openOpenNISource("/nonexistent/recording.oni");
    FAIL() << "expected hf::Error";
  } catch (const Error& error) {
    EXPECT_NE(std::string(error.what()).find("/nonexistent/recording.oni"), std::string::npos) << error.what();
    EXPECT_NE(std::string(error.what()).find("no such file"), std::string::npos) << error.what();
  }
}

TEST(OpenNISource, NoLiveDeviceIsAClearError) {
  HF_REQUIRE_OPENNI2();
  try {
    auto source = openOpenNISource("openni");
    GTEST_SKIP() << "a live OpenNI2 device is connected";
  } catch (const Error& error) {
    EXPECT_NE(std::string(error.what()).find("no OpenNI2 device found"), std::string::npos) << error.what();
    EXPECT_NE(std::string(error.what()).find("plugged in"), std::string::npos) << error.what();
  }
}

TEST(OpenNISource, AnOpenRecordingIsNotTakenForALiveDevice) {
  HF_REQUIRE_OPENNI2();
  HF_REQUIRE_SHARED_DATA(path, kTestOni);
  // OpenNI2 lists open recordings among its devices; "openni" must still mean a sensor.
  auto recording = openOpenNISource(path.string());
  try {
    auto live = openOpenNISource("openni");
    EXPECT_EQ(live->kind(), SourceKind::OpenNIDevice);
    EXPECT_FALSE(live->frameCount().has_value()) << "a live device was opened as a recording";
  } catch (const Error& error) {
    EXPECT_NE(std::string(error.what()).find("no OpenNI2 device found"), std::string::npos) << error.what();
  }
}

TEST(OpenNISource, InterruptOnARecordingLosesNoFrame) {
  HF_REQUIRE_OPENNI2();
  HF_REQUIRE_SHARED_DATA(path, kTestOni);
  auto source = openOpenNISource(path.string());
  // An interrupt before a read makes that read return at once, the frame left for the next.
  source->interrupt();
  const FrameRead interrupted = source->read(std::chrono::milliseconds(1000));
  EXPECT_EQ(interrupted.status, ReadStatus::Interrupted);
  EXPECT_FALSE(interrupted.frame.has_value());
  EXPECT_EQ(source->position(), 0);
  // Interrupts from another thread while playing: every frame still comes, once, in order.
  std::atomic<bool> done{false};
  std::thread interrupter([&] {
    while (!done) {
      source->interrupt();
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
  });
  std::vector<std::int64_t> indices;
  int interruptions = 0;
  for (int reads = 0; reads < 10000; ++reads) {
    const FrameRead read = source->read(std::chrono::milliseconds(1000));
    if (read.status == ReadStatus::End) break;
    if (read.status == ReadStatus::Interrupted) {
      ++interruptions;
      continue;
    }
    ASSERT_EQ(read.status, ReadStatus::Frame);
    indices.push_back(read.frame->index);
  }
  done = true;
  interrupter.join();
  ASSERT_EQ(indices.size(), 12u) << interruptions << " interruptions";
  for (std::size_t i = 0; i < indices.size(); ++i) EXPECT_EQ(indices[i], std::int64_t(i));
}

TEST(OpenNISource, NextOnARecordingIgnoresInterrupt) {
  HF_REQUIRE_OPENNI2();
  HF_REQUIRE_SHARED_DATA(path, kTestOni);
  auto source = openOpenNISource(path.string());
  source->interrupt();
  EXPECT_EQ(readAll(*source).size(), 12u);
}

TEST(OpenNISource, ListingDevicesWithoutOneIsEmptyAndSkipsRecordings) {
  // An open recording is among OpenNI2's devices; the listing is of sensors only.
  const std::filesystem::path path = hf::test::sharedData(kTestOni);
  std::unique_ptr<FrameSource> recording;
  if (HF_HAVE_OPENNI2 && !path.empty()) recording = openOpenNISource(path.string());
  const std::vector<OpenNIDeviceInfo> devices = listOpenNIDevices();
  for (const OpenNIDeviceInfo& device : devices) {
    EXPECT_FALSE(device.uri.empty());
    EXPECT_NE(device.uri.front(), '/') << device.uri;
  }
  if (!HF_HAVE_OPENNI2) {
    EXPECT_TRUE(devices.empty());
  }
}

TEST(OpenNISource, AnUnknownDeviceUriIsAClearError) {
  HF_REQUIRE_OPENNI2();
  const std::string message = errorOf([] { openOpenNISource("openni:ffff/ffff@99/99"); });
  EXPECT_NE(message.find("no OpenNI2 device with URI \"ffff/ffff@99/99\""), std::string::npos) << message;
  if (listOpenNIDevices().empty()) {
    EXPECT_NE(message.find("none is connected"), std::string::npos) << message;
  }
  EXPECT_NE(errorOf([] { openOpenNISource("openni:"); }).find("no device URI"), std::string::npos);
  EXPECT_EQ(detectSourceKind("openni:ffff/ffff@99/99"), SourceKind::OpenNIDevice);
}

TEST(OpenNISource, WithoutOpenNI2TheErrorSaysHowToGetIt) {
  if (HF_HAVE_OPENNI2) GTEST_SKIP() << "built with OpenNI2";
  try {
    openOpenNISource("openni");
    FAIL() << "expected hf::Error";
  } catch (const Error& error) {
    EXPECT_NE(std::string(error.what()).find("libopenni2-dev"), std::string::npos) << error.what();
  }
}

}  // namespace
}  // namespace hf::io
