#include "detect/DetectBackends.h"
#include "detect/DetectImpl.h"

namespace hf::detect::detail {

void voteCpu(const kernels::ForestView& forest, const forest::FeatureImagesView& images, const kernels::VoteParams& p,
             std::int32_t* reached, u64* grid) {
  voteImpl<Backend::Cpu>(forest, images, p, reached, grid);
}

void retrieveCpu(const kernels::ForestView& forest, const forest::FeatureImagesView& images,
                 const kernels::VoteParams& p, const std::int32_t* reached, const kernels::RegionKernel* regions,
                 int regionCount, int classCount, int orientationBins, u64* regionMass, u64* regionClass,
                 u64* regionOrientation) {
  retrieveImpl<Backend::Cpu>(forest, images, p, reached, regions, regionCount, classCount, orientationBins, regionMass,
                             regionClass, regionOrientation);
}

void blockClassesCpu(const kernels::ForestView& forest, const forest::FeatureImagesView& images,
                     const kernels::VoteParams& p, const std::int32_t* reached, int blockSize, int bx, int by,
                     int classCount, u64* blockClass) {
  blockClassesImpl<Backend::Cpu>(forest, images, p, reached, blockSize, bx, by, classCount, blockClass);
}

void meanShiftCpu(const u64* grid, const HoughGeometry& g, int spacing, int radius, int maxIterations, int starts,
                  kernels::MeanShiftResult* out) {
  // Dynamic schedule: most starts die at once, a few climb for many iterations.
#pragma omp parallel for schedule(dynamic, 16)
  for (int k = 0; k < starts; ++k) kernels::meanShiftStart(grid, g, spacing, radius, maxIterations, k, out[k]);
}

u64 sumCpu(const u64* values, std::int64_t n) {
  u64 total = 0;
#pragma omp parallel for reduction(+ : total) schedule(static)
  for (std::int64_t i = 0; i < n; ++i) total += values[i];
  return total;
}

}  // namespace hf::detect::detail
