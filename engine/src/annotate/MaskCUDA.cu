#include "annotate/MaskBackends.h"
#include "annotate/MaskImpl.h"

namespace hf::annotate::detail {

void maskCuda(const MaskParams& p, const MaskBox* boxes, const fusion::Float3* vertices, const float* modelDepth,
              const float* liveDepth, std::uint16_t* labels, std::uint16_t* mask, std::int32_t* chunkCounts,
              std::int64_t* totals) {
  maskImpl<Backend::Cuda>(p, boxes, vertices, modelDepth, liveDepth, labels, mask, chunkCounts, totals);
}

}  // namespace hf::annotate::detail
