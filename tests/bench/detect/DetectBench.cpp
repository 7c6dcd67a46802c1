// Detection per frame at 640x480 (issue 6, Table 5.1 of the thesis): 3 trees of depth 15,
// up to 100 mean-shift iterations, per stage (upload, preprocessing, voting, mean shift,
// second pass), at stride 1, 2 and 4, on every device present.
//
// The frame is a synthetic chairs-test view (procedural models). The forest is
// HF_BENCH_FOREST (a folder of tree-*.json.gz) when set, otherwise three random full
// trees of depth 15 whose nodes all carry statistics (48 voting bins each), which cost
// the same to traverse and vote with as trained ones. Counters: ms per stage and frame,
// frames/s, votes cast.

#include <benchmark/benchmark.h>

#include <cstdlib>
#include <filesystem>
#include <memory>

#include "hf/core/Random.h"
#include "hf/detect/Detector.h"
#include "hf/forest/FeatureImages.h"
#include "hf/forest/ForestFile.h"
#include "hf/io/DatasetReader.h"
#include "hf/synth/Presets.h"
#include "hf/synth/SyntheticSequenceWriter.h"

namespace hf::bench {
namespace {

forest::Tree randomTree(int index, int depth) {
  forest::Tree tree;
  tree.index = index;
  tree.classCount = 4;
  tree.parameters = forest::TrainingParameters::fast();
  tree.parameters.maxDepth = depth;
  tree.parameters.trainAllDepths = true;
  CounterRng rng(1234, std::uint32_t(index), 0);
  const int nodes = (1 << depth) - 1;
  for (int i = 0; i < nodes; ++i) {
    forest::TreeNode n;
    int d = 1;
    while ((1 << d) - 1 <= i) ++d;
    n.depth = d;
    if (d < depth) {
      n.left = 2 * i + 1;
      const bool colour = rng.below(2) == 1;
      n.feature.type = colour ? forest::FeatureType::Colour : forest::FeatureType::Depth;
      n.feature.channel1 = colour ? std::uint8_t(rng.below(3)) : 0;
      n.feature.channel2 = colour ? std::uint8_t(rng.below(3)) : 0;
      n.feature.offset1x = std::int16_t(rng.between(-60, 60));
      n.feature.offset1y = std::int16_t(rng.between(-60, 60));
      n.feature.offset2x = std::int16_t(rng.between(-60, 60));
      n.feature.offset2y = std::int16_t(rng.between(-60, 60));
      n.feature.region1x = std::int16_t(rng.between(0, 3));
      n.feature.region1y = std::int16_t(rng.between(0, 3));
      n.feature.region2x = std::int16_t(rng.between(0, 3));
      n.feature.region2y = std::int16_t(rng.between(0, 3));
      n.threshold = colour ? rng.uniform() * 60.0f - 30.0f : rng.uniform() * 0.4f - 0.2f;
    }
    n.statistics = i;
    tree.nodes.push_back(n);
    // Class counts, 48 voting bins around the centre and 24 orientation bins.
    for (int c = 0; c < 4; ++c) tree.classCounts.push_back(1 + rng.below(100));
    std::uint32_t bin = rng.below(8);
    for (int k = 0; k < 48; ++k) {
      bin += 1 + rng.below(9);
      if (bin >= 512) break;
      tree.voteBin.push_back(bin);
      tree.voteCount.push_back(1 + rng.below(50));
    }
    tree.voteBegin.push_back(std::uint32_t(tree.voteBin.size()));
    std::uint32_t o = rng.below(20);
    for (int k = 0; k < 24; ++k) {
      o += 1 + rng.below(50);
      if (o >= 1331) break;
      tree.orientationBin.push_back(o);
      tree.orientationCount.push_back(1 + rng.below(20));
    }
    tree.orientationBegin.push_back(std::uint32_t(tree.orientationBin.size()));
  }
  tree.validate("random tree");
  return tree;
}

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
      for (int t = 0; t < 3; ++t) trees.push_back(randomTree(t, 15));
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
  for (auto _ : state) {
    const detect::FrameDetections found = detector.detect(f.colour, f.depth, f.camera, &timings);
    detections = found.detections.size();
    benchmark::DoNotOptimize(detections);
  }
  const double frames = double(state.iterations());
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

void BM_DetectCuda(benchmark::State& state) {
  if (cudaDeviceCount() == 0) {
    state.SkipWithError("no CUDA GPU");
    return;
  }
  detectFrame(state, Device::cuda());
}
BENCHMARK(BM_DetectCuda)->Arg(1)->Arg(2)->Arg(4)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace hf::bench
