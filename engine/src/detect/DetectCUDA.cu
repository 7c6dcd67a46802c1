#include "detect/DetectBackends.h"
#include "detect/DetectImpl.h"
#include "detect/HoughReduceImpl.h"
#include "hf/core/CudaCheck.h"

namespace hf::detect::detail {
namespace {

constexpr unsigned kFullMask = 0xffffffffu;
constexpr int kMeanShiftThreads = 128;
constexpr int kScanThreads = 256;

// Row prefix (along x) of the 4 channels: one warp per row (iy, iz), 32 cells at a time
// with a warp scan; writes corners (X = ix+1, Y = iy+1, Z = iz+1).
__global__ void satRowsKernel(const u64* grid,  // [nz, ny, nx]
                              HoughGeometry g,
                              u64* sat) {  // [(nz+1), (ny+1), (nx+1), 4]
  const std::int64_t rows = std::int64_t(g.ny) * g.nz;
  const std::int64_t row = (std::int64_t(blockIdx.x) * blockDim.x + threadIdx.x) / 32;
  const int lane = threadIdx.x % 32;
  if (row >= rows) return;  // whole warps leave together: rows are warp-uniform
  const int iy = int(row % g.ny), iz = int(row / g.ny);
  const u64* line = grid + cellIndex(g, 0, iy, iz);
  u64 carry[kernels::kSatChannels] = {0, 0, 0, 0};
  for (int x0 = 0; x0 < g.nx; x0 += 32) {
    const int ix = x0 + lane;
    u64 v[kernels::kSatChannels] = {0, 0, 0, 0};
    if (ix < g.nx) kernels::cellChannels(line[ix], ix, iy, iz, v);
    for (int c = 0; c < kernels::kSatChannels; ++c) {
      for (int offset = 1; offset < 32; offset *= 2) {
        const u64 up = __shfl_up_sync(kFullMask, v[c], offset);
        if (lane >= offset) v[c] += up;
      }
      v[c] += carry[c];
      carry[c] = __shfl_sync(kFullMask, v[c], 31);
    }
    if (ix < g.nx) {
      u64* out = sat + kernels::satIndex(g, ix + 1, iy + 1, iz + 1);
      for (int c = 0; c < kernels::kSatChannels; ++c) out[c] = v[c];
    }
  }
}

// Prefix along y (axis 1) or z (axis 2) of every channel of the corners X, Y, Z >= 1: one
// thread per (X, channel) and per Z (axis 1) or Y (axis 2), so a warp reads contiguously.
__global__ void satScanKernel(HoughGeometry g, int axis,
                              u64* sat) {  // [(nz+1), (ny+1), (nx+1), 4]
  const std::int64_t lanes = std::int64_t(g.nx) * kernels::kSatChannels;
  const std::int64_t i = std::int64_t(blockIdx.x) * blockDim.x + threadIdx.x;
  const int other = axis == 1 ? g.nz : g.ny;
  if (i >= lanes * other) return;
  const int X = int((i % lanes) / kernels::kSatChannels) + 1, c = int(i % kernels::kSatChannels);
  const int fixed = int(i / lanes) + 1;
  const int n = axis == 1 ? g.ny : g.nz;
  u64 sum = 0;
  for (int k = 1; k <= n; ++k) {
    u64* p = sat + (axis == 1 ? kernels::satIndex(g, X, k, fixed) : kernels::satIndex(g, X, fixed, k)) + c;
    sum += *p;
    *p = sum;
  }
}

__global__ void meanShiftKernel(const u64* sat,  // [(nz+1), (ny+1), (nx+1), 4]
                                HoughGeometry g, int spacing, int radius, int maxIterations, int starts,
                                kernels::MeanShiftResult* out) {  // [starts]
  const int k = blockIdx.x * blockDim.x + threadIdx.x;
  if (k >= starts) return;
  kernels::MeanShiftResult result;
  kernels::meanShiftStart(sat, g, spacing, radius, maxIterations, k, result);
  out[k] = result;
}

unsigned blocksFor(std::int64_t n, int threads) { return unsigned((n + threads - 1) / threads); }

}  // namespace

void voteCuda(const kernels::ForestView& forest, const forest::FeatureImagesView& images, const kernels::VoteParams& p,
              std::int32_t* reached, u64* grid) {
  voteImpl<Backend::Cuda>(forest, images, p, reached, grid);
}

void retrieveCuda(const kernels::ForestView& forest, const forest::FeatureImagesView& images,
                  const kernels::VoteParams& p, const std::int32_t* reached, const kernels::RegionKernel* regions,
                  int regionCount, int classCount, int orientationBins, bool classOrientations, u64* regionMass,
                  u64* regionClass, u64* regionOrientation) {
  retrieveImpl<Backend::Cuda>(forest, images, p, reached, regions, regionCount, classCount, orientationBins,
                              classOrientations, regionMass, regionClass, regionOrientation);
}

void blockClassesCuda(const kernels::ForestView& forest, const forest::FeatureImagesView& images,
                      const kernels::VoteParams& p, const std::int32_t* reached, int blockSize, int bx, int by,
                      int classCount, u64* blockClass) {
  blockClassesImpl<Backend::Cuda>(forest, images, p, reached, blockSize, bx, by, classCount, blockClass);
}

void summedAreaCuda(const u64* grid, const HoughGeometry& g, u64* sat) {
  const std::int64_t rows = std::int64_t(g.ny) * g.nz;
  if (rows <= 0 || g.nx <= 0) return;
  satRowsKernel<<<blocksFor(rows * 32, kScanThreads), kScanThreads>>>(grid, g, sat);
  HF_CUDA_CHECK_LAUNCH();
  const std::int64_t lanes = std::int64_t(g.nx) * kernels::kSatChannels;
  satScanKernel<<<blocksFor(lanes * g.nz, kScanThreads), kScanThreads>>>(g, 1, sat);
  HF_CUDA_CHECK_LAUNCH();
  satScanKernel<<<blocksFor(lanes * g.ny, kScanThreads), kScanThreads>>>(g, 2, sat);
  HF_CUDA_CHECK_LAUNCH();
}

void meanShiftCuda(const u64* sat, const HoughGeometry& g, int spacing, int radius, int maxIterations, int starts,
                   kernels::MeanShiftResult* out) {
  if (starts <= 0) return;
  meanShiftKernel<<<blocksFor(starts, kMeanShiftThreads), kMeanShiftThreads>>>(sat, g, spacing, radius, maxIterations,
                                                                               starts, out);
  HF_CUDA_CHECK_LAUNCH();
}

void walkAtDepthCuda(const kernels::WalkNode* full, const std::int32_t* nodeDepth, std::int64_t nodeCount, int maxDepth,
                     kernels::WalkNode* walk) {
  walkAtDepthImpl<Backend::Cuda>(full, nodeDepth, nodeCount, maxDepth, walk);
}

void projectionCuda(const u64* grid, const HoughGeometry& g, bool alongZ, double scale, float* out) {
  projectionImpl<Backend::Cuda>(grid, g, alongZ, scale, out);
}

void rowCountsCuda(const u64* grid, const HoughGeometry& g, double scale, float threshold, std::int32_t* counts) {
  rowCountsImpl<Backend::Cuda>(grid, g, scale, threshold, counts);
}

void compactCuda(const u64* grid, const HoughGeometry& g, double scale, float threshold, const std::int64_t* rowStart,
                 std::int64_t capacity, kernels::CellValue* out) {
  compactImpl<Backend::Cuda>(grid, g, scale, threshold, rowStart, capacity, out);
}

}  // namespace hf::detect::detail
