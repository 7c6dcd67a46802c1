// An annotation session and a detection session on one device, alone and side by side
// on two threads (the window's case: annotating one video while detecting in another).
// Each session is thread-confined and, on CUDA, its thread has its own default stream,
// so on one GPU their kernels and copies can overlap; the legacy default stream would
// serialise them.
//
// One benchmark iteration runs, back to back: the annotation session alone over the
// frames, the detection session alone over the same frames, then both at once on two
// threads. Counters (ms): annotate_alone, detect_alone, together (wall of the pair), and
// overlap = (annotate_alone + detect_alone) / together: 1 = no overlap, 2 = perfect.
// Frames are decoded into memory first, so reading does not hide the overlap.
//
// Workload: one chairs-train video (640x480, Kinect noise, ground-truth poses, its
// boxes), HF_BENCH_OVERLAP_FRAMES frames (default 30 on CUDA, 4 on the CPU); the
// annotation session integrates at the ground-truth poses into a 256^3 volume fitted to
// the boxes and renders masks; the detection session runs three random depth-15 trees
// whose nodes all vote (as trained ones cost) at stride 1.

#include <benchmark/benchmark.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "../../engine/detect/DetectTestSupport.h"
#include "hf/annotate/AnnotationProject.h"
#include "hf/annotate/BoxesFile.h"
#include "hf/core/Device.h"
#include "hf/io/FrameSource.h"
#include "hf/session/AnnotationSession.h"
#include "hf/session/DetectionSession.h"
#include "hf/synth/Presets.h"
#include "hf/synth/SyntheticSequenceWriter.h"

namespace hf::bench {
namespace {

namespace fs = std::filesystem;

// Frames held in memory; each session gets its own copy, as from its own sensor.
class MemorySource : public io::FrameSource {
 public:
  MemorySource(std::vector<io::Frame> frames, Intrinsics intrinsics, std::string location)
      : frames_(std::move(frames)), intrinsics_(intrinsics), location_(std::move(location)) {}
  std::optional<io::Frame> next() override {
    if (next_ >= frames_.size()) return std::nullopt;
    return frames_[next_++];
  }
  std::optional<std::int64_t> frameCount() const override { return std::int64_t(frames_.size()); }
  void seek(std::int64_t index) override { next_ = std::size_t(index); }
  std::int64_t position() const override { return std::int64_t(next_); }
  Intrinsics intrinsics() const override { return intrinsics_; }
  bool hasGroundTruth() const override { return true; }
  io::SourceKind kind() const override { return io::SourceKind::Tum; }
  std::string location() const override { return location_; }

 private:
  std::vector<io::Frame> frames_;
  std::size_t next_ = 0;
  Intrinsics intrinsics_;
  std::string location_;
};

struct Video {
  std::vector<io::Frame> frames;
  Intrinsics intrinsics;
  std::vector<annotate::WorldBox> boxes;
  std::string location;
};

Video loadVideo(int frames) {
  const char* tmp = std::getenv("TMPDIR");
  const fs::path root = fs::path(tmp ? tmp : "/tmp") / ("hf-bench-overlap-" + std::to_string(frames));
  synth::PresetOptions options;
  options.frames = frames;
  const fs::path models = fs::path(HF_SHARED_DATA) / "models";
  if (fs::is_directory(models)) options.modelsFolder = models;
  synth::SceneSet set = synth::makePreset("chairs-train", options);
  set.scenes.resize(1);
  set.scenes[0].sequences.resize(1);
  const fs::path folder = root / "tum" / synth::sequenceFolderName(set.scenes[0], set.scenes[0].sequences[0]);
  if (!fs::exists(root / "scene.json")) {
    fs::remove_all(root);
    synth::writeSyntheticDataset(set, root, synth::SynthOutputOptions{}, Progress());
  }
  Video video;
  const auto source = io::openFrameSource(folder.string());
  video.intrinsics = source->intrinsics();
  video.location = source->location();
  while (std::optional<io::Frame> frame = source->next()) video.frames.push_back(std::move(*frame));
  video.boxes = annotate::readBoxesFile(folder / "boxes.json");
  return video;
}

std::unique_ptr<session::AnnotationSession> annotationSession(const Video& video, const Device& device) {
  annotate::AnnotationProject project;
  project.source = video.location;
  project.useGroundTruthPoses = true;
  for (const annotate::WorldBox& box : video.boxes) project.setBox(0, box);
  session::AnnotationSessionOptions options;
  options.modelParts = fusion::ModelViewPart::Depth;  // what the masks need; a window asks for more
  return std::make_unique<session::AnnotationSession>(
      std::make_unique<MemorySource>(video.frames, video.intrinsics, video.location), project, device, options);
}

std::unique_ptr<session::DetectionSession> detectionSession(const Video& video, const Device& device) {
  std::vector<forest::Tree> trees;
  for (int t = 0; t < 3; ++t) trees.push_back(detect::test::randomTree(t, 15));
  return std::make_unique<session::DetectionSession>(
      std::make_unique<MemorySource>(video.frames, video.intrinsics, video.location), std::move(trees), device);
}

template <class Session>
double secondsToEnd(Session& s) {
  const auto start = std::chrono::steady_clock::now();
  while (s.step()) {
  }
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

void sessionOverlap(benchmark::State& state, Device device) {
  const char* text = std::getenv("HF_BENCH_OVERLAP_FRAMES");
  const int frames = text ? std::max(2, std::atoi(text)) : (device.isCuda() ? 30 : 4);
  static const Video video = loadVideo(frames);
  {  // warm up: the device's context, allocations, OpenMP teams
    auto a = annotationSession(video, device);
    a->step();
    auto d = detectionSession(video, device);
    d->step();
  }
  double annotateAlone = 0, detectAlone = 0, together = 0;
  for (auto _ : state) {
    auto a = annotationSession(video, device);
    auto d = detectionSession(video, device);
    annotateAlone += secondsToEnd(*a);
    detectAlone += secondsToEnd(*d);
    a = annotationSession(video, device);
    d = detectionSession(video, device);
    const auto start = std::chrono::steady_clock::now();
    std::exception_ptr failure;
    std::thread other([&] {
      try {
        secondsToEnd(*d);
      } catch (...) {
        failure = std::current_exception();
      }
    });
    secondsToEnd(*a);
    other.join();
    together += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (failure) std::rethrow_exception(failure);
  }
  const double n = double(state.iterations()) * frames;
  state.counters["frames"] = frames;
  state.counters["annotate_alone_ms"] = 1e3 * annotateAlone / n;
  state.counters["detect_alone_ms"] = 1e3 * detectAlone / n;
  state.counters["together_ms"] = 1e3 * together / n;
  state.counters["overlap"] = together > 0 ? (annotateAlone + detectAlone) / together : 0.0;
  state.SetLabel(device.describe());
}

void registerBenchmarks() {
  std::vector<Device> devices{Device::cpu()};
  for (int i = 0; i < cudaDeviceCount(); ++i) devices.push_back(Device::cuda(i));
  for (const Device& device : devices)
    benchmark::RegisterBenchmark(("BM_SessionOverlap/" + device.toString()).c_str(), sessionOverlap, device)
        ->Unit(benchmark::kMillisecond)
        ->Iterations(device.isCuda() ? 3 : 1)
        ->UseRealTime();
}

const bool registered = (registerBenchmarks(), true);

}  // namespace
}  // namespace hf::bench
