#include "fusion/FusionBackends.h"
#include "fusion/RaycastImpl.h"

namespace hf::fusion::detail {

void raycastCuda(const RaycastParams& params, const TsdfVoxel* tsdf, const ColorVoxel* colors, const float* hintDepth,
                Float3* vertices, Float3* normals, float* depth, Rgb8* shaded, Rgb8* color) {
  raycastImpl<Backend::Cuda>(params, tsdf, colors, hintDepth, vertices, normals, depth, shaded, color);
}

}  // namespace hf::fusion::detail
