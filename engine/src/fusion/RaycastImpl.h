#pragma once
// Raycasting written once against parallelFor<B> (RaycastCPU.cpp, RaycastCUDA.cu):
// one thread per pixel; every output pointer may be null.

#include "fusion/RaycastKernels.h"
#include "hf/core/ParallelFor.h"

namespace hf::fusion::detail {

template <Backend B>
void raycastImpl(const RaycastParams& params,
                 const TsdfVoxel* tsdf,     // [n, n, n]
                 const ColorVoxel* colors,  // [n, n, n] or null
                 const float* hintDepth,    // [height, width] metres, or null
                 Float3* vertices,          // [height, width] world frame, or null
                 Float3* normals,           // [height, width] world frame, or null
                 float* depth,              // [height, width] metres, or null
                 Rgb8* shaded,              // [height, width] or null
                 Rgb8* color) {             // [height, width] or null
  const int w = params.width;
  parallelFor<B>(std::int64_t(w) * params.height, [=] HF_HD(std::int64_t i) {
    const RayHit hit = raycastPixel(params, tsdf, int(i % w), int(i / w), hintDepth ? hintDepth[i] : 0.0f);
    if (vertices) vertices[i] = hit.hit ? hit.vertex : Float3::invalid();
    if (normals) normals[i] = hit.hit ? hit.normal : Float3::invalid();
    if (depth) depth[i] = hit.depth;
    if (shaded) shaded[i] = shadePixel(hit, params.cameraFromWorld);
    if (color) color[i] = (hit.hit && colors) ? colorAt(params.volume, colors, hit.vertex) : Rgb8{};
  });
}

}  // namespace hf::fusion::detail
