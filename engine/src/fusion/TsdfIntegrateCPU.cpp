#include "fusion/FusionBackends.h"
#include "fusion/TsdfIntegrateKernels.h"

namespace hf::fusion::detail {

void integrateCpu(const IntegrateParams& params, const float* depth, const Rgb8* color, TsdfVoxel* tsdf,
                  ColorVoxel* colors) {
  const int n = params.volume.n;
  // Rows of columns in dynamic chunks: a static split gives one thread the columns
  // outside the frustum, which do nothing. x fastest, as integrateImpl.
#pragma omp parallel for schedule(dynamic, 2)
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x) integrateColumn(x, y, params, depth, color, tsdf, colors);
}

}  // namespace hf::fusion::detail
