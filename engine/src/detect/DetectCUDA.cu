#include "detect/DetectBackends.h"
#include "detect/DetectImpl.h"
#include "hf/core/CudaCheck.h"

namespace hf::detect::detail {
namespace {

constexpr int kMeanShiftThreads = 128;
constexpr unsigned kFullMask = 0xffffffffu;

__device__ __forceinline__ u64 warpSum(u64 v) {
  for (int offset = 16; offset > 0; offset /= 2) v += __shfl_down_sync(kFullMask, v, offset);
  return v;
}

// One block per start; the block's threads share the window, thread 0 moves it.
__global__ void meanShiftKernel(const u64* grid,              // [nz, ny, nx]
                                const std::uint8_t* occupied,  // [bz, by, bx]
                                HoughGeometry g, int spacing, int radius, int maxIterations, int starts,
                                kernels::MeanShiftResult* out) {  // [starts]
  const int k = blockIdx.x;
  if (k >= starts) return;
  constexpr int kWarps = kMeanShiftThreads / 32;
  __shared__ u64 partial[4][kWarps];
  __shared__ int centre[3];
  __shared__ int iterations;
  __shared__ int done;
  const int lane = threadIdx.x % 32, warp = threadIdx.x / 32;
  if (threadIdx.x == 0) {
    kernels::startCell(g, spacing, k, centre[0], centre[1], centre[2]);
    iterations = 0;
    done = 0;
    if (!kernels::windowMayHoldVotes(occupied, g, spacing, centre[0], centre[1], centre[2], radius)) {
      kernels::MeanShiftResult result;
      result.cell[0] = centre[0];
      result.cell[1] = centre[1];
      result.cell[2] = centre[2];
      out[k] = result;
      done = 1;
    }
  }
  __syncthreads();
  if (done) return;
  while (true) {
    kernels::WindowSums local;
    kernels::addWindowCells(grid, g, centre[0], centre[1], centre[2], radius, threadIdx.x, blockDim.x, local);
    local.m = warpSum(local.m);
    local.mx = warpSum(local.mx);
    local.my = warpSum(local.my);
    local.mz = warpSum(local.mz);
    if (lane == 0) {
      partial[0][warp] = local.m;
      partial[1][warp] = local.mx;
      partial[2][warp] = local.my;
      partial[3][warp] = local.mz;
    }
    __syncthreads();
    if (threadIdx.x == 0) {
      kernels::WindowSums sums;
      for (int w = 0; w < kWarps; ++w) {
        sums.m += partial[0][w];
        sums.mx += partial[1][w];
        sums.my += partial[2][w];
        sums.mz += partial[3][w];
      }
      int nx = centre[0], ny = centre[1], nz = centre[2];
      if (!kernels::centroidCell(sums, nx, ny, nz) || iterations >= maxIterations ||
          (nx == centre[0] && ny == centre[1] && nz == centre[2])) {
        done = 1;
        kernels::MeanShiftResult result;
        result.cell[0] = centre[0];
        result.cell[1] = centre[1];
        result.cell[2] = centre[2];
        result.iterations = iterations;
        result.sums = sums;
        out[k] = result;
      } else {
        centre[0] = nx;
        centre[1] = ny;
        centre[2] = nz;
        ++iterations;
      }
    }
    __syncthreads();
    if (done) break;
  }
}

__global__ void sumKernel(const u64* grid,  // [nz, ny, nx]
                          HoughGeometry g, int spacing, u64* result,
                          std::uint8_t* occupied) {  // [bz, by, bx]
  u64 local = 0;
  const std::int64_t n = g.cellCount();
  const std::int64_t stride = std::int64_t(blockDim.x) * gridDim.x;
  for (std::int64_t i = std::int64_t(blockIdx.x) * blockDim.x + threadIdx.x; i < n; i += stride) {
    const u64 v = grid[i];
    if (v) {
      local += v;
      occupied[kernels::occupancyBlockOfCell(g, spacing, i)] = 1;
    }
  }
  local = warpSum(local);
  if (threadIdx.x % 32 == 0 && local) atomicAdd(result, local);
}

}  // namespace

void voteCuda(const kernels::ForestView& forest, const forest::FeatureImagesView& images, const kernels::VoteParams& p,
              std::int32_t* reached, u64* grid) {
  voteImpl<Backend::Cuda>(forest, images, p, reached, grid);
}

void retrieveCuda(const kernels::ForestView& forest, const forest::FeatureImagesView& images,
                  const kernels::VoteParams& p, const std::int32_t* reached, const kernels::RegionKernel* regions,
                  int regionCount, int classCount, int orientationBins, u64* regionMass, u64* regionClass,
                  u64* regionOrientation) {
  retrieveImpl<Backend::Cuda>(forest, images, p, reached, regions, regionCount, classCount, orientationBins, regionMass,
                              regionClass, regionOrientation);
}

void blockClassesCuda(const kernels::ForestView& forest, const forest::FeatureImagesView& images,
                      const kernels::VoteParams& p, const std::int32_t* reached, int blockSize, int bx, int by,
                      int classCount, u64* blockClass) {
  blockClassesImpl<Backend::Cuda>(forest, images, p, reached, blockSize, bx, by, classCount, blockClass);
}

void meanShiftCuda(const u64* grid, const std::uint8_t* occupied, const HoughGeometry& g, int spacing, int radius,
                   int maxIterations, int starts, kernels::MeanShiftResult* out) {
  if (starts <= 0) return;
  meanShiftKernel<<<starts, kMeanShiftThreads>>>(grid, occupied, g, spacing, radius, maxIterations, starts, out);
  HF_CUDA_CHECK_LAUNCH();
}

void sumCuda(const u64* grid, const HoughGeometry& g, int spacing, u64* result, std::uint8_t* occupied) {
  HF_CUDA_CHECK(cudaMemsetAsync(result, 0, sizeof(u64)));
  const std::int64_t n = g.cellCount();
  const std::int64_t occupancy = std::int64_t(kernels::blocksAlong(g.nx, spacing)) * kernels::blocksAlong(g.ny, spacing) *
                                 kernels::blocksAlong(g.nz, spacing);
  HF_CUDA_CHECK(cudaMemsetAsync(occupied, 0, std::size_t(occupancy)));
  if (n <= 0) return;
  const std::int64_t blocks = std::min<std::int64_t>((n + 255) / 256, 132 * 8);
  sumKernel<<<unsigned(blocks), 256>>>(grid, g, spacing, result, occupied);
  HF_CUDA_CHECK_LAUNCH();
}

}  // namespace hf::detect::detail
