// Dataset folder throughput: the multi-threaded DatasetWriter (640x480 RGB + 16-bit depth
// + 16-bit mask + JSON per frame, every file atomic) and DatasetReader. Frames are the
// first 7-Scenes redkitchen frames when ../shared/data is present (real sensor noise
// decides PNG cost), else a smooth gradient with noise. Targets (issue 2): writing
// >= 150 frames/s and reading >= 300 frames/s on a 2-core machine.

#include <benchmark/benchmark.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <random>
#include <thread>

#include "hf/io/DatasetReader.h"
#include "hf/io/DatasetWriter.h"
#include "hf/io/Jpeg.h"
#include "hf/io/Png.h"

namespace hf::bench {
namespace {

using io::DatasetFrame;

constexpr int kWidth = 640, kHeight = 480;
constexpr int kDistinctFrames = 8;
constexpr int kFramesPerRun = 96;

// A mask that is mostly background with one object blob, as the annotator writes.
Image<std::uint16_t> blobMask(int seed) {
  Image<std::uint16_t> mask(kWidth, kHeight, 0);
  const float cx = 300.0f + 10.0f * float(seed), cy = 260.0f, rx = 90.0f, ry = 130.0f;
  for (int y = 0; y < kHeight; ++y)
    for (int x = 0; x < kWidth; ++x) {
      const float dx = (float(x) - cx) / rx, dy = (float(y) - cy) / ry;
      if (dx * dx + dy * dy < 1.0f) mask(x, y) = 1;
    }
  return mask;
}

DatasetFrame syntheticFrame(int seed) {
  std::mt19937 rng{std::uint32_t(seed)};
  std::normal_distribution<float> noise(0.0f, 3.0f);
  DatasetFrame frame;
  frame.color = Image<Rgb8>(kWidth, kHeight);
  frame.depthMm = Image<std::uint16_t>(kWidth, kHeight);
  for (int y = 0; y < kHeight; ++y)
    for (int x = 0; x < kWidth; ++x) {
      auto channel = [&](float v) { return std::uint8_t(std::clamp(v + noise(rng), 0.0f, 255.0f)); };
      frame.color(x, y) = Rgb8{channel(0.3f * float(x)), channel(0.4f * float(y)), channel(128.0f)};
      frame.depthMm(x, y) = std::uint16_t(std::max(0.0f, 1200.0f + 2.0f * float(y) + 4.0f * noise(rng)));
    }
  return frame;
}

// 7-Scenes frame `i` as a dataset frame (65535 = no depth becomes 0), or nothing.
std::optional<DatasetFrame> sevenScenesFrame(int i) {
  const std::filesystem::path data = std::filesystem::path(HF_SHARED_DATA) / "7scenes-redkitchen-000-299/data";
  char stem[32];
  std::snprintf(stem, sizeof stem, "frame-%06d", i);
  const auto color = data / (std::string(stem) + ".color.jpg");
  const auto depth = data / (std::string(stem) + ".depth.png");
  if (!io::jpegSupported() || !std::filesystem::exists(color) || !std::filesystem::exists(depth)) return std::nullopt;
  DatasetFrame frame;
  frame.color = io::readColorImage(color);
  frame.depthMm = io::readPngGray16(depth);
  for (std::int64_t p = 0; p < frame.depthMm.pixelCount(); ++p)
    if (frame.depthMm.data()[p] == 65535) frame.depthMm.data()[p] = 0;
  return frame;
}

struct Frames {
  std::vector<DatasetFrame> frames;
  bool real = false;
};

Frames loadFrames(bool wantReal) {
  Frames result;
  result.real = wantReal;
  for (int i = 0; wantReal && i < kDistinctFrames; ++i) {
    std::optional<DatasetFrame> frame = sevenScenesFrame(i * 5);
    if (!frame) {
      result.real = false;
      result.frames.clear();
      break;
    }
    result.frames.push_back(std::move(*frame));
  }
  if (!result.real)
    for (int i = 0; i < kDistinctFrames; ++i) result.frames.push_back(syntheticFrame(i));
  for (int i = 0; i < kDistinctFrames; ++i) {
    DatasetFrame& frame = result.frames[std::size_t(i)];
    frame.mask = blobMask(i);
    io::ObjectAnnotation object;
    object.id = 1;
    object.classId = 2;
    object.cameraFromObject = poseFromTum(0.1f, -0.05f, 1.8f + 0.01f * float(i), 0.1f, 0.2f, 0.3f, 0.9f);
    object.size = Eigen::Vector3f(0.45f, 0.5f, 0.9f);
    frame.objects.push_back(object);
  }
  return result;
}

// 7-Scenes frames when the shared data is present, else synthetic ones.
const Frames& inputFrames(bool synthetic = false) {
  static const Frames real = loadFrames(true);
  static const Frames generated = loadFrames(false);
  return synthetic ? generated : real;
}

io::DatasetInfo camera() {
  io::DatasetInfo info;
  info.intrinsics = Intrinsics{585, 585, 320, 240, kWidth, kHeight};
  return info;
}

std::filesystem::path benchFolder(const std::string& name) {
  return std::filesystem::temp_directory_path() / ("hf-bench-" + std::to_string(::getpid()) + "-" + name);
}

std::uintmax_t folderBytes(const std::filesystem::path& folder) {
  std::uintmax_t bytes = 0;
  for (const auto& entry : std::filesystem::directory_iterator(folder))
    if (entry.is_regular_file()) bytes += entry.file_size();
  return bytes;
}

// Args: worker threads (0 = one per core), PNG compression level, content (0: 7-Scenes
// if present, 1: synthetic), mask (1: an object blob, 0: none, as `hf convert` writes),
// colour level (-1: the writer's default, stored).
void BM_DatasetWrite(benchmark::State& state) {
  const Frames& input = inputFrames(state.range(2) == 1);
  const bool withMask = state.range(3) != 0;
  std::vector<DatasetFrame> frames = input.frames;
  if (!withMask)
    for (auto& frame : frames) {
      frame.mask = {};
      frame.objects.clear();
    }
  io::DatasetWriter::Options options;
  options.threads = int(state.range(0));
  options.png.compressionLevel = int(state.range(1));
  if (state.range(4) >= 0) options.colorPng = io::PngWriteOptions{int(state.range(4))};
  const std::filesystem::path folder = benchFolder("write");
  std::uintmax_t bytes = 0;
  for (auto _ : state) {
    state.PauseTiming();
    std::filesystem::remove_all(folder);
    state.ResumeTiming();
    io::DatasetWriter writer(folder, camera(), options);
    for (int i = 0; i < kFramesPerRun; ++i) writer.write(frames[std::size_t(i % kDistinctFrames)]);
    writer.close();
    state.PauseTiming();
    bytes = folderBytes(folder);
    state.ResumeTiming();
  }
  std::filesystem::remove_all(folder);
  state.counters["frames/s"] = benchmark::Counter(double(state.iterations() * kFramesPerRun), benchmark::Counter::kIsRate);
  state.counters["KiB/frame"] = double(bytes) / 1024.0 / kFramesPerRun;
  state.SetLabel(input.real ? "7-Scenes frames" : "synthetic frames");
}
BENCHMARK(BM_DatasetWrite)->ArgNames({"threads", "level", "synthetic", "mask", "colourLevel"})
    ->Args({0, 1, 0, 1, -1})->Args({1, 1, 0, 1, -1})->Args({0, 1, 0, 0, -1})->Args({0, 1, 1, 1, -1})
    ->Args({0, 1, 0, 1, 1})->Args({0, 0, 0, 1, 0})->Args({0, 6, 0, 1, 6})
    ->UseRealTime()->Unit(benchmark::kMillisecond);

// The time a writer's caller spends per frame: only the copy into the queue, as long
// as the workers keep up (a queue larger than the run).
void BM_DatasetWriteCallerCost(benchmark::State& state) {
  const Frames& input = inputFrames();
  const std::filesystem::path folder = benchFolder("caller");
  std::filesystem::remove_all(folder);
  io::DatasetWriter::Options options;
  options.queueCapacity = 1u << 20;
  io::DatasetWriter writer(folder, camera(), options);
  std::int64_t n = 0;
  for (auto _ : state) writer.write(input.frames[std::size_t(n++ % kDistinctFrames)]);
  writer.close();
  std::filesystem::remove_all(folder);
  state.counters["frames/s"] = benchmark::Counter(double(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_DatasetWriteCallerCost)->Iterations(200)->UseRealTime()->Unit(benchmark::kMicrosecond);

// A dataset of kFramesPerRun frames, its colour PNGs at `colourLevel`, the rest at 1.
std::filesystem::path writeReadFolder(int colourLevel) {
  const std::filesystem::path path = benchFolder("read-" + std::to_string(colourLevel));
  std::filesystem::remove_all(path);
  io::DatasetWriter::Options options;
  options.colorPng = io::PngWriteOptions{colourLevel};
  io::DatasetWriter writer(path, camera(), options);
  for (int i = 0; i < kFramesPerRun; ++i) writer.write(inputFrames().frames[std::size_t(i % kDistinctFrames)]);
  writer.close();
  return path;
}

// Args: reader threads sharing one DatasetReader (read() is const and thread-safe),
// colour PNG level of the dataset.
void BM_DatasetRead(benchmark::State& state) {
  const std::filesystem::path folder = writeReadFolder(int(state.range(1)));
  const io::DatasetReader reader(folder);
  const int threads = int(state.range(0));
  for (auto _ : state) {
    std::atomic<std::int64_t> next{0};
    std::vector<std::thread> workers;
    for (int t = 0; t < threads; ++t)
      workers.emplace_back([&] {
        for (std::int64_t i = next++; i < reader.frameCount(); i = next++) benchmark::DoNotOptimize(reader.read(i));
      });
    for (auto& worker : workers) worker.join();
  }
  std::filesystem::remove_all(folder);
  state.counters["frames/s"] =
      benchmark::Counter(double(state.iterations() * reader.frameCount()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_DatasetRead)->ArgNames({"threads", "colourLevel"})->ArgsProduct({{1, 2}, {1, 0}})
    ->UseRealTime()->Unit(benchmark::kMillisecond);

// Where a frame's write time goes, single-threaded: each encoder on its own.
void BM_EncodeFrameParts(benchmark::State& state) {
  const DatasetFrame& frame = inputFrames().frames[0];
  const io::PngWriteOptions png{int(state.range(1))};
  const int part = int(state.range(0));
  for (auto _ : state) {
    switch (part) {
      case 0: benchmark::DoNotOptimize(io::encodePng(frame.color, png)); break;
      case 1: benchmark::DoNotOptimize(io::encodePng(frame.depthMm, png)); break;
      case 2: benchmark::DoNotOptimize(io::encodePng(frame.mask, png)); break;
    }
  }
  state.SetLabel(part == 0 ? "colour" : part == 1 ? "depth" : "mask");
}
BENCHMARK(BM_EncodeFrameParts)->ArgNames({"part", "level"})->ArgsProduct({{0, 1, 2}, {0, 1}})
    ->Unit(benchmark::kMillisecond);

// The same for decoding.
void BM_DecodeFrameParts(benchmark::State& state) {
  const DatasetFrame& frame = inputFrames().frames[0];
  const int part = int(state.range(0));
  const std::vector<std::uint8_t> bytes =
      part == 0 ? io::encodePng(frame.color) : part == 1 ? io::encodePng(frame.depthMm) : io::encodePng(frame.mask);
  for (auto _ : state) {
    if (part == 0)
      benchmark::DoNotOptimize(io::decodePngRgb(bytes, "colour"));
    else
      benchmark::DoNotOptimize(io::decodePngGray16(bytes, "depth"));
  }
  state.SetLabel(part == 0 ? "colour" : part == 1 ? "depth" : "mask");
}
BENCHMARK(BM_DecodeFrameParts)->ArgName("part")->DenseRange(0, 2)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace hf::bench
