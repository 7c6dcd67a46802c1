#include "fusion/FusionBackends.h"
#include "fusion/RaycastImpl.h"

namespace hf::fusion::detail {

void raycastCuda(const RaycastParams& params, const TsdfVoxel* tsdf, const ColorVoxel* colors,
                const float* hintDepth, const float* priorDepth,
                Float3* vertices, Float3* normals, float* depth, Rgb8* shaded, Rgb8* color) {
  const RaycastPixels pixels{params, tsdf, colors, hintDepth, priorDepth, vertices, normals, depth, shaded, color};
  parallelFor<Backend::Cuda>(std::int64_t(params.width) * params.height, pixels);
}

}  // namespace hf::fusion::detail
