// Phase 1 of the CPU histogram pass alone (LevelCPU.cpp): the AVX2 responses of 248
// thesis-sized features (offsets ±60, regions 0..3 pixel·metres, sorted by type and
// channels as the trainer sorts them) at 2000 depth pixels of each of 24 chairs-train
// frames, samples in the trainer's order (image, 64×64 tile, row, column), responses
// stored block-major as the trainer stores them. Thread CPU time per response; samePixel:1
// puts every sample at the first one's pixel (no cache misses on the planes), the floor
// of the arithmetic and loads; wide:0 / scalarLoads:0 turn off the AVX-512 lanes and the
// scalar corner loads where the CPU would use them. HF_BENCH_TILE_SHIFT=k orders by 2^k-pixel tiles instead
// of 64 (k = 6). Run with --benchmark_enable_random_interleaving=true
// --benchmark_repetitions=N for ratios under a shared machine's load. Needs the
// chairs-train set of ForestBench.cpp.

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <random>
#include <tuple>

#include "forest/ResponsesSimd.h"
#include "hf/forest/FeatureImages.h"
#include "hf/io/DatasetReader.h"

namespace hf::bench {
namespace {

struct Phase1Data {
  std::vector<forest::FeatureImages> images;
  struct Sample {
    int image, x, y;
    float depth;
  };
  std::vector<Sample> samples;
  std::vector<forest::Feature> features;
};

int tileShift() {
  const char* t = std::getenv("HF_BENCH_TILE_SHIFT");
  return t ? std::atoi(t) : 6;
}

const Phase1Data* phase1Data() {
  static const Phase1Data* data = [] {
    std::filesystem::path folder;
    if (const char* given = std::getenv("HF_BENCH_CHAIRS_TRAIN")) folder = given;
    else folder = std::filesystem::temp_directory_path() / "hf-bench-cache" / "chairs-train-312" / "dataset";
    if (!io::DatasetReader::isDataset(folder)) return static_cast<Phase1Data*>(nullptr);
    auto* d = new Phase1Data;
    const io::DatasetReader reader(folder);
    std::mt19937 rng(5);
    const int frames = 24;
    for (int i = 0; i < frames; ++i) {
      const io::DatasetFrame frame = reader.read(std::int64_t(i) * (reader.frameCount() / frames));
      const Image<float> depth = forest::depthMetresFromMillimetres(frame.depthMm);
      d->images.push_back(forest::computeFeatureImages(frame.color.view(), depth.view(), {}));
      std::vector<std::tuple<std::uint64_t, int, int>> picked;
      while (picked.size() < 2000) {
        const int x = int(rng() % std::uint32_t(depth.width())), y = int(rng() % std::uint32_t(depth.height()));
        if (!(depth(x, y) > 0.0f)) continue;
        const int t = tileShift();
        const std::uint64_t key = (std::uint64_t(y >> t) << 40) | (std::uint64_t(x >> t) << 30) |
                                  (std::uint64_t(y & ((1 << t) - 1)) << 12) | std::uint64_t(x & ((1 << t) - 1));
        picked.emplace_back(key, x, y);
      }
      std::sort(picked.begin(), picked.end());
      for (const auto& [key, x, y] : picked) d->samples.push_back({i, x, y, depth(x, y)});
    }
    for (int f = 0; f < 248; ++f) {
      forest::Feature ft;
      ft.type = rng() % 2 == 0 ? forest::FeatureType::Depth : forest::FeatureType::Colour;
      if (ft.type == forest::FeatureType::Colour) ft.channel1 = std::uint8_t(rng() % 3), ft.channel2 = std::uint8_t(rng() % 3);
      auto offset = [&] { return std::int16_t(int(rng() % 121) - 60); };
      auto extent = [&] { return std::int16_t(rng() % 4); };
      ft.offset1x = offset(), ft.offset1y = offset(), ft.region1x = extent(), ft.region1y = extent();
      ft.offset2x = offset(), ft.offset2y = offset(), ft.region2x = extent(), ft.region2y = extent();
      d->features.push_back(ft);
    }
    std::stable_sort(d->features.begin(), d->features.end(), [](const forest::Feature& a, const forest::Feature& b) {
      return std::tuple(int(a.type), a.channel1, a.channel2) < std::tuple(int(b.type), b.channel1, b.channel2);
    });
    return d;
  }();
  return data;
}

void BM_ForestPhase1(benchmark::State& state) {
  if (!forest::detail::cpuHasSimdResponses()) {
    state.SkipWithError("no AVX2");
    return;
  }
  const Phase1Data* d = phase1Data();
  if (d == nullptr) {
    state.SkipWithError("no chairs-train set (run BM_FastForest once, or set HF_BENCH_CHAIRS_TRAIN)");
    return;
  }
  const bool samePixel = state.range(0) != 0;  // every sample at the first one's pixel: no misses on the planes
  forest::detail::FeatureLanes lanes = forest::detail::makeFeatureLanes(d->features);
  lanes.wide = lanes.wide && state.range(1) != 0;              // 16 lanes where the CPU has AVX-512
  lanes.scalarLoads = lanes.scalarLoads && state.range(2) != 0;  // scalar loads where the CPU prefers them
  const int block = 64, blocks = (lanes.count + block - 1) / block;
  const std::int64_t rows = std::int64_t(d->samples.size()), blockStride = rows * block;
  std::vector<float> out(std::size_t(blocks * blockStride));
  for (auto _ : state) {
    for (std::int64_t k = 0; k < rows; ++k) {
      const auto& s = d->samples[samePixel ? 0 : std::size_t(k)];
      forest::detail::sampleResponsesSimd(lanes, d->images[std::size_t(s.image)].view(),
                                          s.x, s.y,
                                          forest::exact::div(1.0f, s.depth), out.data() + k * block, block,
                                          blockStride);
    }
    benchmark::DoNotOptimize(out.data());
  }
  state.counters["ns_per_response"] = benchmark::Counter(
      double(rows) * lanes.count, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

BENCHMARK(BM_ForestPhase1)
    ->ArgNames({"samePixel", "wide", "scalarLoads"})
    ->ArgsProduct({{0, 1}, {0, 1}, {0, 1}})
    ->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace hf::bench
