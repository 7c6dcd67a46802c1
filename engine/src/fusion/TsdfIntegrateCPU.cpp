#include "fusion/FusionBackends.h"
#include "fusion/TsdfIntegrateImpl.h"

namespace hf::fusion::detail {

void integrateCpu(const IntegrateParams& params, const float* depth, const Rgb8* color, TsdfVoxel* tsdf,
                  ColorVoxel* colors) {
  integrateImpl<Backend::Cpu>(params, depth, color, tsdf, colors);
}

}  // namespace hf::fusion::detail
