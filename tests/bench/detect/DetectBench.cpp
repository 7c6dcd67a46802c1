// Detection per frame at 640x480 (issue 6, Table 5.1 of the thesis): 3 trees of depth 15,
// up to 100 mean-shift iterations, per stage (upload, preprocessing, voting, mean shift,
// second pass), at stride 1, 2 and 4, on every device present.
//
// The frame is a synthetic chairs-test view (procedural models). The forest is
// HF_BENCH_FOREST (a folder of tree-*.json.gz) when set, otherwise three random full
// trees of depth 15 whose nodes all carry statistics (48 voting bins each), which cost
// the same to traverse and vote with as trained ones. Counters: ms per stage and frame,
// frames/s, votes cast, CPU time of all threads per frame.
//
// BM_HoughView*: what a Hough-space view costs per frame after detection: the whole
// grid downloaded and projected on the host (houghSpace + projectHoughSpace) against
// the projection reduced where the grid lies (houghProjection), and the cells above a
// threshold compacted there (houghCellsAbove). Time per view; counters: bytes brought
// back, cells found.

#include <benchmark/benchmark.h>
#include <omp.h>

#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <memory>

#include "../../engine/detect/DetectTestSupport.h"
#include "hf/detect/Detector.h"
#include "hf/detect/Overlay.h"
#include "hf/forest/FeatureImages.h"
#include "hf/forest/ForestFile.h"
#include "hf/io/DatasetReader.h"
#include "hf/synth/Presets.h"
#include "hf/synth/SyntheticSequenceWriter.h"

namespace hf::bench {
namespace {

struct Fixture {
  Fixture() {
    const std::filesystem::path out = std::filesystem::temp_directory_path() / "hf-bench-detect-frame";
    if (!io::DatasetReader::isDataset(out / "dataset")) {
      std::filesystem::remove_all(out);
      synth::PresetOptions preset;
      preset.frames = 1;
      synth::SceneSet set = synth::makePreset("chairs-test", preset);
      set.scenes.resize(1);
      writeSyntheticDataset(set, out, {}, Progress());
    }
    const io::DatasetReader reader(out / "dataset");
    const io::DatasetFrame frame = reader.read(0);
    camera = reader.info(0).intrinsics;
    colour = frame.color;
    depth = forest::depthMetresFromMillimetres(frame.depthMm);
    if (const char* folder = std::getenv("HF_BENCH_FOREST")) {
      trees = forest::readForest({std::filesystem::path(folder)});
    } else {
      for (int t = 0; t < 3; ++t) trees.push_back(detect::test::randomTree(t, 15));
    }
  }
  Intrinsics camera;
  Image<Rgb8> colour;
  Image<float> depth;
  std::vector<forest::Tree> trees;
};

Fixture& fixture() {
  static Fixture f;
  return f;
}

void detectFrame(benchmark::State& state, Device device) {
  Fixture& f = fixture();
  detect::DetectorOptions options;
  options.stride = int(state.range(0));
  options.meanShift.maxIterations = 100;
  detect::Detector detector(f.trees, options, device);
  StageTimings timings;
  std::size_t detections = 0;
  detector.detect(f.colour, f.depth, f.camera);  // warm up (allocations)
  const std::clock_t cpuStart = std::clock();  // the process's CPU time: all threads
  for (auto _ : state) {
    const detect::FrameDetections found = detector.detect(f.colour, f.depth, f.camera, &timings);
    detections = found.detections.size();
    benchmark::DoNotOptimize(detections);
  }
  const double frames = double(state.iterations());
  // CPU time of all threads per frame: on a shared machine a thread count's wall time
  // depends on the load, its CPU time shows what the threads cost beyond one.
  state.counters["ms_cpu_all_threads"] = 1e3 * double(std::clock() - cpuStart) / CLOCKS_PER_SEC / frames;
  for (const StageTiming& stage : timings.stages()) {
    std::string name = stage.name;
    for (char& c : name)
      if (c == ' ') c = '_';
    state.counters["ms_" + name] = 1e3 * stage.totalSeconds / frames;
  }
  state.counters["ms_total"] = 1e3 * timings.totalSeconds() / frames;
  state.counters["fps"] = frames / timings.totalSeconds();
  state.counters["detections"] = double(detections);
  state.counters["trees"] = double(f.trees.size());
  state.counters["depth"] = double(detector.depth());
}

void BM_DetectCpu(benchmark::State& state) { detectFrame(state, Device::cpu()); }
BENCHMARK(BM_DetectCpu)->Arg(1)->Arg(2)->Arg(4)->Unit(benchmark::kMillisecond)->UseRealTime();

// The CPU at stride 1 on 1, 2 and 4 OpenMP threads in one run, so that the threads'
// scaling is a ratio of runs made back to back (args: stride, threads).
void BM_DetectCpuThreads(benchmark::State& state) {
  const int before = omp_get_max_threads();
  omp_set_num_threads(int(state.range(1)));
  detectFrame(state, Device::cpu());
  state.counters["threads"] = double(state.range(1));
  omp_set_num_threads(before);
}
BENCHMARK(BM_DetectCpuThreads)
    ->Args({1, 1})
    ->Args({1, 2})
    ->Args({1, 4})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

void BM_DetectCuda(benchmark::State& state) {
  if (cudaDeviceCount() == 0) {
    state.SkipWithError("no CUDA GPU");
    return;
  }
  detectFrame(state, Device::cuda());
}
BENCHMARK(BM_DetectCuda)->Arg(1)->Arg(2)->Arg(4)->Unit(benchmark::kMillisecond)->UseRealTime();

/// Args: 0 = houghSpace + projectHoughSpace on the host, 1 = houghProjection, 2 =
/// houghCellsAbove (cells of at least 2e-6 of the votes, about 8x a uniform cell's share).
void houghView(benchmark::State& state, Device device) {
  Fixture& f = fixture();
  detect::Detector detector(f.trees, {}, device);
  detector.detect(f.colour, f.depth, f.camera);
  const int way = int(state.range(0));
  double bytes = 0.0;
  for (auto _ : state) {
    if (way == 0) {
      const detect::HoughSpace space = detector.houghSpace();
      const detect::HoughProjection projection = detect::projectHoughSpace(space, detect::HoughView::AlongZ);
      benchmark::DoNotOptimize(projection.mass.data());
      bytes = double(space.mass.size() * sizeof(std::uint64_t));
    } else if (way == 1) {
      const detect::HoughProjection projection = detector.houghProjection(detect::HoughView::AlongZ);
      benchmark::DoNotOptimize(projection.mass.data());
      bytes = double(projection.mass.size() * sizeof(float));
    } else {
      const std::vector<detect::HoughCell> cells = detector.houghCellsAbove(2e-6f, 100000);
      benchmark::DoNotOptimize(cells.data());
      const detect::HoughGeometry& g = detector.options().grid;
      bytes = double(std::size_t(g.ny) * g.nz * sizeof(std::int32_t) + cells.size() * 16);
      state.counters["cells"] = double(cells.size());
    }
  }
  state.counters["bytes_back"] = bytes;
}

void BM_HoughViewCpu(benchmark::State& state) { houghView(state, Device::cpu()); }
BENCHMARK(BM_HoughViewCpu)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_HoughViewCuda(benchmark::State& state) {
  if (cudaDeviceCount() == 0) {
    state.SkipWithError("no CUDA GPU");
    return;
  }
  houghView(state, Device::cuda());
}
BENCHMARK(BM_HoughViewCuda)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace hf::bench
