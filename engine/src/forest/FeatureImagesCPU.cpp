#include "forest/FeatureImagesBackends.h"
#include "forest/FeatureImagesImpl.h"

namespace hf::forest::detail {

void featurePlanesCpu(const Rgb8* color, const float* depthIn, float* depthOut, std::uint32_t* planes,
                      const float* linear, int w, int h, bool lab, bool fill) {
  featurePlanesRows(color, depthIn, depthOut, planes, linear, w, h, lab, fill);
}

}  // namespace hf::forest::detail
