// session::Recorder: the dataset it writes (what hf convert writes), its limits, append,
// status and cancelling a live recording from another thread.

#include "hf/session/Recorder.h"

#include <gtest/gtest.h>

#include <atomic>
#include <fstream>
#include <functional>
#include <iterator>
#include <map>
#include <thread>

#include "TestSupport.h"
#include "hf/core/Error.h"
#include "hf/io/CameraFile.h"
#include "hf/io/DatasetReader.h"
#include "hf/io/DepthConversion.h"
#include "hf/session/Sources.h"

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

std::unique_ptr<io::FrameSource> tinySource(int frames) {
  SourceOptions options;
  options.frames = frames;
  return openSource("synth:tiny/tiny-walk", options);
}

RecorderOptions oneThread() {
  RecorderOptions options;
  options.writer.threads = 1;
  return options;
}

// A live source (no frame count) that makes a frame every millisecond until
// interrupted; counts the interrupts.
class EndlessSource final : public io::FrameSource {
 public:
  std::optional<io::Frame> next() override { return read(std::chrono::milliseconds(1000)).frame; }
  io::FrameRead read(std::chrono::milliseconds) override {
    io::FrameRead result;
    if (interrupted_.exchange(false)) {
      result.status = io::ReadStatus::Interrupted;
      return result;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
    io::Frame frame;
    frame.index = position_++;
    frame.color = Image<Rgb8>(16, 12, Rgb8{std::uint8_t(frame.index), 0, 0});
    frame.depth = Image<float>(16, 12, 1.5f);
    result.status = io::ReadStatus::Frame;
    result.frame = std::move(frame);
    return result;
  }
  void interrupt() override {
    ++interrupts;
    interrupted_ = true;
  }
  std::optional<std::int64_t> frameCount() const override { return std::nullopt; }
  void seek(std::int64_t) override { throw Error("a live source cannot seek"); }
  std::int64_t position() const override { return position_; }
  Intrinsics intrinsics() const override { return Intrinsics{20.0f, 20.0f, 7.5f, 5.5f, 16, 12}; }
  bool hasGroundTruth() const override { return false; }
  io::SourceKind kind() const override { return io::SourceKind::OpenNIDevice; }
  std::string location() const override { return "endless"; }
  std::atomic<int> interrupts{0};

 private:
  std::atomic<bool> interrupted_{false};
  std::int64_t position_ = 0;
};

TEST(Recorder, WritesEveryKthFrameAsColourMillimetreDepthAndAnEmptyMask) {
  const auto dir = test::freshTempDir("dataset");
  RecorderOptions options = oneThread();
  options.every = 3;
  Recorder recorder(tinySource(7), dir, options);
  EXPECT_EQ(recorder.status().expectedFrames, 3);
  const RecorderStatus status = recorder.run();
  EXPECT_TRUE(status.finished);
  EXPECT_FALSE(status.cancelled);
  EXPECT_EQ(status.framesRead, 7);
  EXPECT_EQ(status.framesWritten, 3);
  EXPECT_EQ(status.framesOnDisk, 3);
  EXPECT_EQ(status.queued, 0);

  const auto reference = tinySource(7);
  const io::DatasetReader dataset(dir);
  EXPECT_EQ(io::readCameraFile(dir / "camera.json").intrinsics, reference->intrinsics());
  ASSERT_EQ(dataset.frameCount(), 3);
  for (std::int64_t i = 0; i < 3; ++i) {
    SCOPED_TRACE(i);
    reference->seek(3 * i);
    const auto frame = reference->next();
    ASSERT_TRUE(frame.has_value());
    const io::DatasetFrame stored = dataset.read(i);
    EXPECT_EQ(stored.color, frame->color);
    EXPECT_EQ(stored.depthMm, io::depthImageToMillimetres(frame->depth));
    EXPECT_EQ(stored.mask, Image<std::uint16_t>(80, 60, 0));
    EXPECT_TRUE(stored.objects.empty());
  }
}

// Relative path -> bytes of every file in a folder.
std::map<std::string, std::string> folderBytes(const std::filesystem::path& folder) {
  std::map<std::string, std::string> files;
  for (const auto& entry : std::filesystem::directory_iterator(folder)) {
    std::ifstream in(entry.path(), std::ios::binary);
    files[entry.path().filename().string()] =
        std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  return files;
}

TEST(Recorder, WritesTheBytesThatWritingEachKeptFrameByHandDoes) {
  const auto recorded = test::freshTempDir("recorded"), byHand = test::freshTempDir("by-hand");
  RecorderOptions options = oneThread();
  options.every = 2;
  Recorder(tinySource(5), recorded, options).run();
  {
    // What hf convert did frame by frame: every 2nd frame, mm depth, an all-zero mask.
    const auto source = tinySource(5);
    io::DatasetWriter writer(byHand, io::DatasetInfo{source->intrinsics(), io::kMillimetre}, options.writer);
    for (std::int64_t read = 0; auto frame = source->next(); ++read) {
      if (read % 2 != 0) continue;
      io::DatasetFrame out;
      out.depthMm = io::depthImageToMillimetres(frame->depth);
      out.mask = Image<std::uint16_t>(frame->depth.width(), frame->depth.height(), 0);
      out.color = std::move(frame->color);
      writer.write(std::move(out));
    }
  }
  const auto a = folderBytes(recorded), b = folderBytes(byHand);
  EXPECT_EQ(a.size(), 1u + 3u * 4u);  // camera.json and frames 0, 2, 4
  EXPECT_TRUE(a == b);
}

TEST(Recorder, StopsAtMaxFramesAndStepsReportTheEnd) {
  const auto dir = test::freshTempDir("dataset");
  RecorderOptions options = oneThread();
  options.maxFrames = 2;
  Recorder recorder(tinySource(5), dir, options);
  EXPECT_EQ(recorder.status().expectedFrames, 2);
  EXPECT_TRUE(recorder.step());
  EXPECT_EQ(recorder.status().framesWritten, 1);
  EXPECT_FALSE(recorder.step());  // the second frame is the last one asked for
  EXPECT_FALSE(recorder.step());
  EXPECT_EQ(recorder.status().framesRead, 2);
  recorder.finish();
  EXPECT_EQ(recorder.status().framesOnDisk, 2);
  EXPECT_EQ(io::DatasetReader(dir).frameCount(), 2);
}

TEST(Recorder, AppendAddsFramesAfterTheLastAndAFolderWithADatasetIsRefusedOtherwise) {
  const auto dir = test::freshTempDir("dataset");
  Recorder(tinySource(3), dir, oneThread()).run();
  EXPECT_NE(errorOf([&] { Recorder(tinySource(3), dir, oneThread()); }).find("already holds a dataset"),
            std::string::npos);
  RecorderOptions append = oneThread();
  append.writer.append = true;
  Recorder(tinySource(3), dir, append).run();
  EXPECT_EQ(io::DatasetReader(dir).frameCount(), 6);
}

TEST(Recorder, BadOptionsAreErrorsNamingTheSource) {
  const auto dir = test::freshTempDir("dataset");
  RecorderOptions options = oneThread();
  options.every = 0;
  const std::string message = errorOf([&] { Recorder(tinySource(3), dir, options); });
  EXPECT_NE(message.find("synth:tiny/tiny-walk"), std::string::npos) << message;
  EXPECT_NE(message.find("at least 1"), std::string::npos) << message;
}

TEST(Recorder, RunReportsProgressToTheEnd) {
  const auto dir = test::freshTempDir("dataset");
  std::vector<double> fractions;
  Progress progress([&](const ProgressReport& report) { fractions.push_back(report.fraction); });
  Recorder(tinySource(4), dir, oneThread()).run(progress);
  ASSERT_FALSE(fractions.empty());
  EXPECT_DOUBLE_EQ(fractions.back(), 1.0);
  EXPECT_TRUE(std::is_sorted(fractions.begin(), fractions.end()));
}

TEST(Recorder, CancelFromAnotherThreadEndsALiveRecordingKeepingItsFrames) {
  const auto dir = test::freshTempDir("dataset");
  auto source = std::make_unique<EndlessSource>();
  EndlessSource* live = source.get();
  Recorder recorder(std::move(source), dir, oneThread());
  EXPECT_FALSE(recorder.status().expectedFrames.has_value());
  RecorderStatus status;
  std::thread worker([&] { status = recorder.run(); });
  while (recorder.status().framesWritten < 5) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  recorder.cancel();
  worker.join();
  EXPECT_TRUE(status.cancelled);
  EXPECT_TRUE(status.finished);
  EXPECT_GE(status.framesWritten, 5);
  EXPECT_EQ(status.framesOnDisk, status.framesWritten);
  EXPECT_GE(live->interrupts.load(), 1);
  EXPECT_EQ(io::DatasetReader(dir).frameCount(), status.framesWritten);
}

TEST(Recorder, CancellingTheProgressStopsRun) {
  const auto dir = test::freshTempDir("dataset");
  Progress progress;
  progress.cancel();
  const RecorderStatus status = Recorder(std::make_unique<EndlessSource>(), dir, oneThread()).run(progress);
  EXPECT_TRUE(status.cancelled);
  EXPECT_LE(status.framesWritten, 1);  // the frame in hand when the cancel was seen
}

}  // namespace
}  // namespace hf::session
