#include "fusion/FusionBackends.h"
#include "fusion/RaycastImpl.h"

namespace hf::fusion::detail {

void raycastCpu(const RaycastParams& params, const TsdfVoxel* tsdf, const ColorVoxel* colors,
                const float* hintDepth, const float* priorDepth,
                Float3* vertices, Float3* normals, float* depth, Rgb8* shaded, Rgb8* color) {
  const RaycastPixels pixels{params, tsdf, colors, hintDepth, priorDepth, vertices, normals, depth, shaded, color};
  const int w = params.width, h = params.height;
  // Rows in small dynamic chunks: a static split would leave one thread the rows whose
  // rays miss (sky, holes) and march the whole volume.
#pragma omp parallel for schedule(dynamic, 4)
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) pixels(std::int64_t(y) * w + x);
}

}  // namespace hf::fusion::detail
