// parallelFor and RNG throughput and overhead on the CPU and, where present, CUDA.
// Small sizes measure the fixed cost of one parallelFor (thread wake-up / kernel
// launch + sync); large sizes measure bandwidth.

#include <benchmark/benchmark.h>

#include <vector>

#include "CoreBenchKernels.h"
#include "core/RandomFillBackends.h"
#include "hf/Config.h"
#include "hf/core/DeviceBuffer.h"

namespace hf::bench {
namespace {

bool skipWithoutGpu(benchmark::State& state) {
  if (cudaDeviceCount() > 0) return false;
  state.SkipWithError(cudaBuilt() ? "no CUDA GPU present" : "built without CUDA");
  return true;
}

void BM_ParallelForCpu(benchmark::State& state) {
  const std::int64_t n = state.range(0);
  std::vector<float> x(std::size_t(n), 1.0f), y(std::size_t(n), 2.0f);
  for (auto _ : state) {
    saxpyImpl<Backend::Cpu>(n, 0.5f, x.data(), y.data());
    benchmark::DoNotOptimize(y.data());
  }
  state.SetItemsProcessed(state.iterations() * n);
  state.SetBytesProcessed(state.iterations() * n * 12);
}
BENCHMARK(BM_ParallelForCpu)->Arg(1)->Arg(1 << 10)->Arg(640 * 480)->Arg(1 << 24)->UseRealTime();

void BM_ParallelForCuda(benchmark::State& state) {
  if (skipWithoutGpu(state)) return;
#if HF_HAVE_CUDA
  const std::int64_t n = state.range(0);
  DeviceBuffer<float> x{std::size_t(n)}, y{std::size_t(n)};
  x.zero();
  y.zero();
  for (auto _ : state) saxpyCuda(n, 0.5f, x.data(), y.data());
  state.SetItemsProcessed(state.iterations() * n);
  state.SetBytesProcessed(state.iterations() * n * 12);
#endif
}
BENCHMARK(BM_ParallelForCuda)->Arg(1)->Arg(1 << 10)->Arg(640 * 480)->Arg(1 << 24)->UseRealTime();

void BM_RandomWordsCpu(benchmark::State& state) {
  const std::int64_t n = state.range(0);
  std::vector<std::uint32_t> out(std::size_t(n) * 4);
  for (auto _ : state) {
    detail::randomWordsCpu(out.data(), 1, 2, n, 4);
    benchmark::DoNotOptimize(out.data());
  }
  state.SetItemsProcessed(state.iterations() * n * 4);
}
BENCHMARK(BM_RandomWordsCpu)->Arg(1 << 20)->UseRealTime();

void BM_RandomWordsCuda(benchmark::State& state) {
  if (skipWithoutGpu(state)) return;
#if HF_HAVE_CUDA
  const std::int64_t n = state.range(0);
  DeviceBuffer<std::uint32_t> out(std::size_t(n) * 4);
  for (auto _ : state) {
    detail::randomWordsCuda(out.data(), 1, 2, n, 4);
    synchronize(Device::cuda());
  }
  state.SetItemsProcessed(state.iterations() * n * 4);
#endif
}
BENCHMARK(BM_RandomWordsCuda)->Arg(1 << 20)->Arg(1 << 24)->UseRealTime();

}  // namespace
}  // namespace hf::bench
