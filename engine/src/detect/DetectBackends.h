#pragma once
// Backend entry points of detection; every pointer is in the backend's memory.

#include <cstdint>

#include "detect/DetectKernels.h"

namespace hf::detect::detail {

using kernels::u64;

void voteCpu(const kernels::ForestView& forest, const forest::FeatureImagesView& images, const kernels::VoteParams& p,
             std::int32_t* reached, u64* grid);
void retrieveCpu(const kernels::ForestView& forest, const forest::FeatureImagesView& images,
                 const kernels::VoteParams& p, const std::int32_t* reached, const kernels::RegionKernel* regions,
                 int regionCount, int classCount, int orientationBins, u64* regionMass, u64* regionClass,
                 u64* regionOrientation);
void blockClassesCpu(const kernels::ForestView& forest, const forest::FeatureImagesView& images,
                     const kernels::VoteParams& p, const std::int32_t* reached, int blockSize, int bx, int by,
                     int classCount, u64* blockClass);
void meanShiftCpu(const u64* grid, const HoughGeometry& g, int spacing, int radius, int maxIterations, int starts,
                  kernels::MeanShiftResult* out);
u64 sumCpu(const u64* values, std::int64_t n);

void voteCuda(const kernels::ForestView& forest, const forest::FeatureImagesView& images, const kernels::VoteParams& p,
              std::int32_t* reached, u64* grid);
void retrieveCuda(const kernels::ForestView& forest, const forest::FeatureImagesView& images,
                  const kernels::VoteParams& p, const std::int32_t* reached, const kernels::RegionKernel* regions,
                  int regionCount, int classCount, int orientationBins, u64* regionMass, u64* regionClass,
                  u64* regionOrientation);
void blockClassesCuda(const kernels::ForestView& forest, const forest::FeatureImagesView& images,
                      const kernels::VoteParams& p, const std::int32_t* reached, int blockSize, int bx, int by,
                      int classCount, u64* blockClass);
/// All starts at once, one thread block each; `out` in device memory.
void meanShiftCuda(const u64* grid, const HoughGeometry& g, int spacing, int radius, int maxIterations, int starts,
                   kernels::MeanShiftResult* out);
/// Sum into *result (device memory, zeroed here).
void sumCuda(const u64* values, std::int64_t n, u64* result);

}  // namespace hf::detect::detail
