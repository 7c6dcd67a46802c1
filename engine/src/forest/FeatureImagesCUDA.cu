#include "forest/FeatureImagesBackends.h"
#include "forest/FeatureImagesImpl.h"

namespace hf::forest::detail {

void featurePlanesCuda(const Rgb8* color, const float* depthIn, float* depthOut, std::uint32_t* planes,
                       const float* linear, int w, int h, bool lab, bool fill) {
  featurePlanesImpl<Backend::Cuda>(color, depthIn, depthOut, planes, linear, w, h, lab, fill);
}

}  // namespace hf::forest::detail
