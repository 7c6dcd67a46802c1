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
void meanShiftCpu(const u64* grid, const std::uint8_t* occupied, const HoughGeometry& g, int spacing, int radius,
                  int maxIterations, int starts, kernels::MeanShiftResult* out);
/// Sum of the grid; marks the occupancy blocks (spacing^3 cells, zeroed) holding votes.
u64 sumCpu(const u64* grid, const HoughGeometry& g, int spacing, std::uint8_t* occupied);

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
void meanShiftCuda(const u64* grid, const std::uint8_t* occupied, const HoughGeometry& g, int spacing, int radius,
                   int maxIterations, int starts, kernels::MeanShiftResult* out);
/// Sum into *result (device memory, zeroed here); marks the occupancy blocks (zeroed).
void sumCuda(const u64* grid, const HoughGeometry& g, int spacing, u64* result, std::uint8_t* occupied);

}  // namespace hf::detect::detail
