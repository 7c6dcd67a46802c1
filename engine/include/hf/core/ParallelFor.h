#pragma once
// parallelFor<Backend>(n, f): calls f(i) for i in [0, n). The CPU backend is an
// OpenMP loop; the CUDA backend, available in .cu translation units, is a
// grid-stride kernel. An algorithm's implementation header is written once against
// parallelFor<B> and instantiated by a CPU .cpp and a CUDA .cu file (STYLE.md):
//
//   template <Backend B> void scaleImpl(float* v, std::int64_t n, float s) {  // v: [n]
//     parallelFor<B>(n, [=] HF_HD (std::int64_t i) { v[i] *= s; });
//   }
//
// f must be a copyable functor; on CUDA it is copied to the device by value.

#include <cstdint>
#include <type_traits>

#include "hf/core/HostDevice.h"

#if defined(__CUDACC__)
#include "hf/core/CudaCheck.h"
#endif

namespace hf {

enum class Backend { Cpu, Cuda };

/// Below this many elements the loop runs on the calling thread: waking the team
/// costs more than a few hundred cheap iterations.
inline constexpr std::int64_t kParallelForCpuMinimum = 256;

template <class F>
void parallelForCpu(std::int64_t n, const F& f) {
#pragma omp parallel for schedule(static) if (n >= kParallelForCpuMinimum)
  for (std::int64_t i = 0; i < n; ++i) f(i);
}

#if defined(__CUDACC__)
namespace detail {
template <class F>
__global__ void parallelForKernel(std::int64_t n, F f) {
  const std::int64_t stride = std::int64_t(blockDim.x) * gridDim.x;
  for (std::int64_t i = std::int64_t(blockIdx.x) * blockDim.x + threadIdx.x; i < n; i += stride) f(i);
}
}  // namespace detail

/// Launches f over [0, n) on the current device and stream; checks the launch.
template <class F>
void parallelForCuda(std::int64_t n, const F& f, cudaStream_t stream = nullptr) {
  if (n <= 0) return;
  constexpr int kBlock = 256;
  // Enough blocks to fill any current GPU; beyond that the grid-stride loop takes over.
  constexpr std::int64_t kMaxBlocks = 132 * 64;
  const std::int64_t blocks = (n + kBlock - 1) / kBlock;
  const unsigned grid = unsigned(blocks < kMaxBlocks ? blocks : kMaxBlocks);
  detail::parallelForKernel<<<grid, kBlock, 0, stream>>>(n, f);
  HF_CUDA_CHECK_LAUNCH();
}
#endif

template <Backend B, class F>
void parallelFor(std::int64_t n, const F& f) {
  if constexpr (B == Backend::Cpu) {
    parallelForCpu(n, f);
  } else {
#if defined(__CUDACC__)
    parallelForCuda(n, f);
#else
    static_assert(B == Backend::Cpu, "parallelFor<Backend::Cuda> is only available in .cu files");
#endif
  }
}

}  // namespace hf
