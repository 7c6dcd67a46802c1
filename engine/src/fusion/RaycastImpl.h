#pragma once
// Raycasting written once (RaycastCPU.cpp, RaycastCUDA.cu): RaycastPixels is the work
// of one pixel, which both backends run for every pixel; every output pointer may be
// null. CUDA runs it through parallelFor; the CPU hands out image rows dynamically,
// because rays differ widely in cost (a miss marches through the whole volume).

#include "fusion/RaycastKernels.h"
#include "hf/core/ParallelFor.h"

namespace hf::fusion::detail {

struct RaycastPixels {
  RaycastParams params;
  const TsdfVoxel* tsdf;     // [n, n, n]
  const ColorVoxel* colors;  // [n, n, n] or null
  const float* hintDepth;    // [height, width] metres (the frame just integrated), or null
  const float* priorDepth;   // [height, width] metres (a recent view's depth; may be `depth`), or null
  Float3* vertices;          // [height, width] world frame, or null
  Float3* normals;           // [height, width] world frame, or null
  float* depth;              // [height, width] metres, or null
  Rgb8* shaded;              // [height, width] or null
  Rgb8* color;               // [height, width] or null

  HF_HD_INLINE void operator()(std::int64_t i) const {
    // Pixels without depth start near where a recent view saw the model (read before
    // this pixel's depth is written, so priorDepth may be the output).
    const float live = hintDepth ? hintDepth[i] : 0.0f;
    const bool carved = live > 0.0f;
    const float hint = carved ? live : (priorDepth ? priorDepth[i] : 0.0f);
    const RayHit hit = raycastPixel(params, tsdf, int(i % params.width), int(i / params.width), hint, carved);
    if (vertices) vertices[i] = hit.hit ? hit.vertex : Float3::invalid();
    if (normals) normals[i] = hit.hit ? hit.normal : Float3::invalid();
    if (depth) depth[i] = hit.depth;
    if (shaded) shaded[i] = shadePixel(hit, params.cameraFromWorld);
    if (color) color[i] = (hit.hit && colors) ? colorAt(params.volume, colors, hit.vertex) : Rgb8{};
  }
};

}  // namespace hf::fusion::detail
