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

void meanShiftCpu(const u64* grid, const std::uint8_t* occupied, const HoughGeometry& g, int spacing, int radius,
                  int maxIterations, int starts, kernels::MeanShiftResult* out) {
  // Dynamic schedule: most starts die at once, a few climb for many iterations.
#pragma omp parallel for schedule(dynamic, 16)
  for (int k = 0; k < starts; ++k)
    kernels::meanShiftStart(grid, occupied, g, spacing, radius, maxIterations, k, out[k]);
}

u64 sumCpu(const u64* grid, const HoughGeometry& g, int spacing, std::uint8_t* occupied) {
  u64 total = 0;
  const int rows = g.ny * g.nz;
  const int bx = kernels::blocksAlong(g.nx, spacing), by = kernels::blocksAlong(g.ny, spacing);
#pragma omp parallel for reduction(+ : total) schedule(static)
  for (int row = 0; row < rows; ++row) {
    const int iy = row % g.ny, iz = row / g.ny;
    const u64* line = grid + std::int64_t(row) * g.nx;
    std::uint8_t* blocks = occupied + std::int64_t(bx) * (iy / spacing + std::int64_t(by) * (iz / spacing));
    for (int ix = 0; ix < g.nx; ++ix)
      if (line[ix]) {
        total += line[ix];
        blocks[ix / spacing] = 1;  // several threads may write 1 to one block: a benign race of equal bytes
      }
  }
  return total;
}

}  // namespace hf::detect::detail
