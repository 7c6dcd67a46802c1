// ICP reduction on CUDA: a fixed grid of blocks; each thread sums its grid-stride
// pixels into registers, each block reduces by warp shuffles and shared memory (fixed
// tree order), and a second one-block kernel adds the block partials in block order.
// The result is deterministic from run to run (the order differs from the CPU's, so
// the two agree to rounding).

#include "fusion/FusionBackends.h"
#include "hf/core/CudaCheck.h"

namespace hf::fusion::detail {
namespace {

constexpr int kBlock = 256;
constexpr int kGrid = 264;  // 2 blocks per SM of an H100; fixed so the sum order is fixed

__global__ void icpBlockKernel(IcpParams params, const Float3* liveVertices, const Float3* liveNormals,
                               const Float3* modelVertices, const Float3* modelNormals,
                               double* partials) {  // [kGrid, kIcpTerms]
  double sums[kIcpTerms];
#pragma unroll
  for (int k = 0; k < kIcpTerms; ++k) sums[k] = 0.0;
  const std::int64_t n = std::int64_t(params.liveWidth) * params.liveHeight;
  for (std::int64_t i = std::int64_t(blockIdx.x) * blockDim.x + threadIdx.x; i < n;
       i += std::int64_t(blockDim.x) * gridDim.x)
    icpAccumulate(params, i, liveVertices, liveNormals, modelVertices, modelNormals, sums);

  __shared__ double warpSums[kBlock / 32][kIcpTerms];
  const int lane = threadIdx.x & 31, warp = threadIdx.x >> 5;
#pragma unroll
  for (int k = 0; k < kIcpTerms; ++k) {
    double v = sums[k];
    for (int offset = 16; offset > 0; offset >>= 1) v += __shfl_down_sync(0xffffffffu, v, offset);
    if (lane == 0) warpSums[warp][k] = v;
  }
  __syncthreads();
  if (threadIdx.x < kIcpTerms) {
    double v = 0.0;
    for (int w = 0; w < kBlock / 32; ++w) v += warpSums[w][threadIdx.x];
    partials[std::int64_t(blockIdx.x) * kIcpTerms + threadIdx.x] = v;
  }
}

__global__ void icpFinalKernel(const double* partials,  // [kGrid, kIcpTerms]
                               double* out) {            // [kIcpTerms]
  if (threadIdx.x < kIcpTerms) {
    double v = 0.0;
    for (int b = 0; b < kGrid; ++b) v += partials[b * kIcpTerms + threadIdx.x];
    out[threadIdx.x] = v;
  }
}

}  // namespace

void icpReduceCuda(const IcpParams& params, const Float3* liveVertices, const Float3* liveNormals,
                   const Float3* modelVertices, const Float3* modelNormals, double* scratch,
                   double sums[kIcpTerms]) {
  static_assert(kIcpScratchDoubles >= (kGrid + 1) * kIcpTerms, "ICP scratch too small for the CUDA grid");
  double* partials = scratch;
  double* result = scratch + std::int64_t(kGrid) * kIcpTerms;
  icpBlockKernel<<<kGrid, kBlock>>>(params, liveVertices, liveNormals, modelVertices, modelNormals, partials);
  HF_CUDA_CHECK_LAUNCH();
  icpFinalKernel<<<1, 64>>>(partials, result);  // one thread a term
  static_assert(kIcpTerms <= 64 && kIcpTerms <= kBlock, "ICP reduction: one thread a term");
  HF_CUDA_CHECK_LAUNCH();
  HF_CUDA_CHECK(cudaMemcpy(sums, result, kIcpTerms * sizeof(double), cudaMemcpyDeviceToHost));
}

}  // namespace hf::fusion::detail

namespace hf::fusion::detail {
void useCudaDevice(int index) { HF_CUDA_CHECK(cudaSetDevice(index)); }
}  // namespace hf::fusion::detail
