#pragma once
// The object mask written once against parallelFor<B>; instantiated by MaskCPU.cpp and
// MaskCUDA.cu. Pointers are in the backend's memory.

#include "annotate/MaskKernels.h"
#include "hf/core/ParallelFor.h"

namespace hf::annotate::detail {

template <Backend B>
void maskImpl(const MaskParams& p,
              const MaskBox* boxes,            // [boxCount]
              const fusion::Float3* vertices,  // [H, W] world frame, or null
              const float* modelDepth,         // [H, W] camera z, or null (one of the two)
              const float* liveDepth,          // [H, W] or null
              std::uint16_t* labels,           // [H, W] scratch: pass one's labels
              std::uint16_t* mask,             // [H, W] out
              std::int32_t* chunkCounts,       // [chunks, boxCount, kMaskCounters] scratch
              std::int64_t* totals) {          // [boxCount, kMaskCounters] out
  const std::int64_t chunks = maskChunkCount(p.pixelCount);
  // Pass two reads pass one's labels of neighbouring chunks: two loops (two launches).
  parallelFor<B>(chunks, [=] HF_HD(std::int64_t c) { maskChunk(c, p, boxes, vertices, modelDepth, liveDepth, labels, chunkCounts); });
  parallelFor<B>(chunks,
                 [=] HF_HD(std::int64_t c) { gapChunk(c, p, boxes, vertices, modelDepth, liveDepth, labels, mask, chunkCounts); });
  const int boxCount = p.boxCount;
  parallelFor<B>(std::int64_t(boxCount) * kMaskCounters,
                 [=] HF_HD(std::int64_t k) { totals[k] = sumMaskCounter(int(k), chunks, boxCount, chunkCounts); });
}

}  // namespace hf::annotate::detail
