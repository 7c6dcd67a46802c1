#pragma once
// Backend entry points of the object mask (MaskImpl.h); pointers are in the backend's
// memory. The model is given either as a world-frame vertex map or as a depth image
// (camera z): exactly one of `vertices` and `modelDepth` is non-null.

#include "annotate/MaskKernels.h"

namespace hf::annotate::detail {

void maskCpu(const MaskParams& p, const MaskBox* boxes, const fusion::Float3* vertices, const float* modelDepth,
             const float* liveDepth, std::uint16_t* labels, std::uint16_t* mask, std::int32_t* chunkCounts,
             std::int64_t* totals);
void maskCuda(const MaskParams& p, const MaskBox* boxes, const fusion::Float3* vertices, const float* modelDepth,
              const float* liveDepth, std::uint16_t* labels, std::uint16_t* mask, std::int32_t* chunkCounts,
              std::int64_t* totals);

}  // namespace hf::annotate::detail
