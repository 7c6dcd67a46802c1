#pragma once
// Backend entry points of detection; every pointer is in the backend's memory.

#include <cstdint>
#include <vector>

#include "detect/DetectKernels.h"
#include "detect/HoughReduceKernels.h"
#include "detect/MeanShiftKernels.h"
#include "detect/WalkKernels.h"

namespace hf::detect::detail {

using kernels::u64;

/// The CPU voting pass's own grids (one per thread after the first), kept between
/// frames so they are allocated once and all zero between calls; and whether it walks
/// the trees with the SIMD walk (WalkSimd.h, where the CPU has it) or in scalar code.
struct CpuVoteScratch {
  std::vector<std::vector<u64>> grids;
  bool simd = false;
};

/// Zeroes `grid` and votes into it; fills `reached`.
void voteCpu(const kernels::ForestView& forest, const forest::FeatureImagesView& images, const kernels::VoteParams& p,
             std::int32_t* reached, u64* grid, CpuVoteScratch& scratch);
void retrieveCpu(const kernels::ForestView& forest, const forest::FeatureImagesView& images,
                 const kernels::VoteParams& p, const std::int32_t* reached, const kernels::RegionKernel* regions,
                 int regionCount, int classCount, int orientationBins, bool classOrientations, u64* regionMass,
                 u64* regionClass, u64* regionOrientation);
void blockClassesCpu(const kernels::ForestView& forest, const forest::FeatureImagesView& images,
                     const kernels::VoteParams& p, const std::int32_t* reached, int blockSize, int bx, int by,
                     int classCount, u64* blockClass);
/// The summed-area table of the grid (MeanShiftKernels.h); `sat` holds
/// satCornerCount(g) · 4 values whose X, Y or Z = 0 corners are zero.
void summedAreaCpu(const u64* grid, const HoughGeometry& g, u64* sat);
void meanShiftCpu(const u64* sat, const HoughGeometry& g, int spacing, int radius, int maxIterations, int starts,
                  kernels::MeanShiftResult* out);

/// Votes into `grid` (zeroed by the caller) with integer atomics; fills `reached`.
void voteCuda(const kernels::ForestView& forest, const forest::FeatureImagesView& images, const kernels::VoteParams& p,
              std::int32_t* reached, u64* grid);
void retrieveCuda(const kernels::ForestView& forest, const forest::FeatureImagesView& images,
                  const kernels::VoteParams& p, const std::int32_t* reached, const kernels::RegionKernel* regions,
                  int regionCount, int classCount, int orientationBins, bool classOrientations, u64* regionMass,
                  u64* regionClass, u64* regionOrientation);
void blockClassesCuda(const kernels::ForestView& forest, const forest::FeatureImagesView& images,
                      const kernels::VoteParams& p, const std::int32_t* reached, int blockSize, int bx, int by,
                      int classCount, u64* blockClass);
/// As summedAreaCpu, on the device (queued, no synchronisation).
void summedAreaCuda(const u64* grid, const HoughGeometry& g, u64* sat);
/// All starts at once, one thread each; `out` in device memory (queued).
void meanShiftCuda(const u64* sat, const HoughGeometry& g, int spacing, int radius, int maxIterations, int starts,
                   kernels::MeanShiftResult* out);

/// A tree's walk nodes at `maxDepth` from those at the leaves (WalkKernels.h).
void walkAtDepthCpu(const kernels::WalkNode* full, const std::int32_t* nodeDepth, std::int64_t nodeCount, int maxDepth,
                    kernels::WalkNode* walk);
void walkAtDepthCuda(const kernels::WalkNode* full, const std::int32_t* nodeDepth, std::int64_t nodeCount,
                     int maxDepth, kernels::WalkNode* walk);

/// The grid summed along z (alongZ; out [ny, nx]) or y (out [nz, nx]), normalised by
/// `scale` (HoughReduceKernels.h).
void projectionCpu(const u64* grid, const HoughGeometry& g, bool alongZ, double scale, float* out);
void projectionCuda(const u64* grid, const HoughGeometry& g, bool alongZ, double scale, float* out);
/// Per grid row (iy + ny·iz), the cells whose normalised mass reaches `threshold`.
void rowCountsCpu(const u64* grid, const HoughGeometry& g, double scale, float threshold, std::int32_t* counts);
void rowCountsCuda(const u64* grid, const HoughGeometry& g, double scale, float threshold, std::int32_t* counts);
/// Those cells, in index order, at out[rowStart[row]] ... (up to `capacity`).
void compactCpu(const u64* grid, const HoughGeometry& g, double scale, float threshold, const std::int64_t* rowStart,
                std::int64_t capacity, kernels::CellValue* out);
void compactCuda(const u64* grid, const HoughGeometry& g, double scale, float threshold, const std::int64_t* rowStart,
                 std::int64_t capacity, kernels::CellValue* out);

}  // namespace hf::detect::detail
