// The GPU's feature planes, in the planar layout: the per-pixel values by the shared
// element-parallel pass, then the prefix sums by scan kernels of their own. The generic
// passes (one thread walking a whole row or column) took 0.47 ms of a 640×480 frame on an
// H200 (ncu), most of a detection frame's preprocessing; these keep every warp's
// accesses contiguous and every thread's chain short. Sums modulo 2^32: the same planes
// in any order of summation.

#include <cuda_runtime.h>

#include "forest/FeatureImagesBackends.h"
#include "forest/FeatureImagesImpl.h"
#include "hf/core/CudaCheck.h"

namespace hf::forest::detail {
namespace {

constexpr unsigned kFullMask = 0xffffffffu;
constexpr int kRowThreads = 256;
constexpr int kColumnSegments = 32;  // row segments of a column, one thread each
constexpr int kColumnBatch = 8;      // loads in flight per thread before its stores

/// Prefix sums along x: one warp per (row, plane), 32 elements at a time with a warp scan.
__global__ void rowPrefixKernel(std::uint32_t* planes, PlaneLayout layout, int w, int h) {
  const int warp = int((std::int64_t(blockIdx.x) * blockDim.x + threadIdx.x) / 32);
  const int lane = int(threadIdx.x % 32);
  if (warp >= h * kFeaturePlaneCount) return;  // whole warps leave together
  const int p = warp % kFeaturePlaneCount;
  const std::int64_t row = std::int64_t(warp / kFeaturePlaneCount + 1) * (w + 1);
  std::uint32_t carry = 0;
  for (int x0 = 1; x0 <= w; x0 += 32) {
    const int x = x0 + lane;
    std::uint32_t* e = x <= w ? planes + layout.index(p, row + x) : nullptr;
    std::uint32_t v = e ? *e : 0u;
    for (int offset = 1; offset < 32; offset *= 2) {
      const std::uint32_t up = __shfl_up_sync(kFullMask, v, offset);
      if (lane >= offset) v += up;
    }
    v += carry;
    if (e) *e = v;
    carry = __shfl_sync(kFullMask, v, 31);
  }
}

/// Prefix sums along y: a block per 32 columns of one plane, a thread per (column, row
/// segment). Each thread sums its segment, takes the totals of the segments above from
/// shared memory, and rewrites its segment, loading a batch before storing it.
__global__ void columnPrefixKernel(std::uint32_t* planes, PlaneLayout layout, int w, int h) {
  __shared__ std::uint32_t totals[kColumnSegments][32];
  const int x = int(blockIdx.x) * 32 + int(threadIdx.x) + 1;
  const int p = int(blockIdx.y), segment = int(threadIdx.y);
  const int rows = (h + kColumnSegments - 1) / kColumnSegments;
  const int y0 = 1 + segment * rows, y1 = min(h, y0 + rows - 1);
  const std::int64_t rowPixels = w + 1;
  std::uint32_t sum = 0;
  if (x <= w)
    for (int y = y0; y <= y1; ++y) sum += planes[layout.index(p, y * rowPixels + x)];
  totals[segment][threadIdx.x] = sum;
  __syncthreads();
  if (x > w) return;
  std::uint32_t running = 0;
  for (int s = 0; s < segment; ++s) running += totals[s][threadIdx.x];
  for (int y = y0; y <= y1; y += kColumnBatch) {
    std::uint32_t v[kColumnBatch];
#pragma unroll
    for (int k = 0; k < kColumnBatch; ++k)
      v[k] = y + k <= y1 ? planes[layout.index(p, (y + k) * rowPixels + x)] : 0u;
#pragma unroll
    for (int k = 0; k < kColumnBatch; ++k) {
      running += v[k];
      if (y + k <= y1) planes[layout.index(p, (y + k) * rowPixels + x)] = running;
    }
  }
}

}  // namespace

void featurePlanesCuda(const Rgb8* color, const float* depthIn, float* depthOut, std::uint32_t* planes,
                       const float* linear, int w, int h, bool lab, bool fill, std::int16_t* pixelColour) {
  const PlaneLayout layout = PlaneLayout::planar(w, h);
  featurePlaneValues<Backend::Cuda>(color, depthIn, depthOut, planes, linear, w, h, lab, fill, layout, pixelColour);
  const std::int64_t rowWarps = std::int64_t(h) * kFeaturePlaneCount;
  rowPrefixKernel<<<unsigned((rowWarps * 32 + kRowThreads - 1) / kRowThreads), kRowThreads>>>(planes, layout, w, h);
  HF_CUDA_CHECK_LAUNCH();
  const dim3 columnGrid(unsigned((w + 31) / 32), unsigned(kFeaturePlaneCount));
  columnPrefixKernel<<<columnGrid, dim3(32, kColumnSegments)>>>(planes, layout, w, h);
  HF_CUDA_CHECK_LAUNCH();
}

}  // namespace hf::forest::detail
