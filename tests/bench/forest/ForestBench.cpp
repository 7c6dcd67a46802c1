// Hough-forest training end to end (images on disk → forest files on disk) on 300
// images of the `chairs-train` synthetic set (640x480), as the issue measures it:
//
//   BM_FastForest/<device>      thesis Table 7.2 (3 trees, 250 features, 20 thresholds,
//                               2000 samples/image, depth 15, min 200, radius 60,
//                               region 3, 80% offset objective, RGB)
//   BM_StandardForest/cuda      thesis Table 7.1 (10 trees, 5750 features, 4500
//                               samples/image, CIELab); CUDA only (hours on 2 cores)
//
// Data: HF_BENCH_CHAIRS_TRAIN=DIR uses an existing dataset folder (e.g. the `dataset`
// folder of `hf synth --preset chairs-train --frames 13 --out X`, 24 sequences x 13 =
// 312 frames; the trainer takes 300 of them). Otherwise the benchmark generates that set
// once into $HF_BENCH_CACHE/chairs-train-312 and reuses it. HF_BENCH_CACHE defaults to
// hf-bench-cache in the system temp folder, so a run never writes into the checkout.
// Counters: seconds (wall, end to end), one "<stage>_s" per training stage, trees,
// nodes. Each benchmark runs once (Iterations(1)): it is long, and its first run is the
// number a user sees (the page cache holds the PNGs after generation).

#include <benchmark/benchmark.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>

#include "hf/core/Device.h"
#include "hf/core/Timing.h"
#include "hf/forest/ForestFile.h"
#include "hf/forest/Trainer.h"
#include "hf/io/DatasetReader.h"
#include "hf/synth/Presets.h"
#include "hf/synth/SyntheticSequenceWriter.h"

namespace hf::bench {
namespace {

std::filesystem::path chairsTrain() {
  if (const char* given = std::getenv("HF_BENCH_CHAIRS_TRAIN")) return given;
  const char* cache = std::getenv("HF_BENCH_CACHE");
  const std::filesystem::path base =
      cache ? std::filesystem::path(cache) : std::filesystem::temp_directory_path() / "hf-bench-cache";
  const std::filesystem::path root = base / "chairs-train-312";
  if (io::DatasetReader::isDataset(root / "dataset")) return root / "dataset";
  std::filesystem::remove_all(root);
  synth::PresetOptions options;
  options.frames = 13;
  const std::filesystem::path models = std::filesystem::path(HF_SHARED_DATA) / "models";
  if (std::filesystem::is_directory(models)) options.modelsFolder = models;
  synth::writeSyntheticDataset(synth::makePreset("chairs-train", options), root, synth::SynthOutputOptions{},
                               Progress());
  return root / "dataset";
}

void trainEndToEnd(benchmark::State& state, forest::TrainingParameters p, const Device& device) {
  const std::filesystem::path data = chairsTrain();
  const std::filesystem::path out = std::filesystem::temp_directory_path() / "hf-bench-forest";
  StageTimings timings;
  double seconds = 0.0;
  long nodes = 0;
  for (auto _ : state) {
    timings.clear();
    std::filesystem::remove_all(out);
    const auto start = std::chrono::steady_clock::now();
    const std::vector<forest::Tree> trees = forest::trainForest(data, p, device, Progress(), &timings);
    {
      ScopedTimer timer(&timings, "writing");
      forest::writeForest(out, trees);
    }
    seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    nodes = 0;
    for (const auto& t : trees) nodes += t.nodeCount();
  }
  state.counters["seconds"] = seconds;
  state.counters["trees"] = p.trees;
  state.counters["nodes"] = double(nodes);
  state.counters["images"] = p.maxTrainingSamples;
  for (const StageTiming& s : timings.stages()) {
    std::string name = s.name;
    for (char& c : name)
      if (c == ' ') c = '_';
    state.counters[name + "_s"] = s.totalSeconds;
  }
  state.SetLabel(device.describe());
}

Device deviceOf(benchmark::State& state) { return state.range(0) == 0 ? Device::cpu() : Device::cuda(0); }

void BM_FastForest(benchmark::State& state) {
  if (state.range(0) == 1 && cudaDeviceCount() == 0) {
    state.SkipWithError("no CUDA GPU");
    return;
  }
  trainEndToEnd(state, forest::TrainingParameters::fast(), deviceOf(state));
}

void BM_StandardForest(benchmark::State& state) {
  if (cudaDeviceCount() == 0) {
    state.SkipWithError("no CUDA GPU (the standard forest is benchmarked on CUDA only)");
    return;
  }
  trainEndToEnd(state, forest::TrainingParameters::standard(), Device::cuda(0));
}

BENCHMARK(BM_FastForest)->ArgName("cuda")->Arg(0)->Arg(1)->Iterations(1)->Unit(benchmark::kSecond)->UseRealTime();
BENCHMARK(BM_StandardForest)->Iterations(1)->Unit(benchmark::kSecond)->UseRealTime();

}  // namespace
}  // namespace hf::bench
