#include "fusion/FusionBackends.h"
#include "fusion/PreprocessImpl.h"

namespace hf::fusion::detail {

void cleanDepthCuda(const float* raw, float* clean, std::int64_t pixels, float minDepth, float maxDepth) {
  cleanDepthImpl<Backend::Cuda>(raw, clean, pixels, minDepth, maxDepth);
}
void bilateralFilterCuda(const float* depth, float* out, int w, int h, float sigmaSpace, float sigmaDepth) {
  bilateralFilterImpl<Backend::Cuda>(depth, out, w, h, sigmaSpace, sigmaDepth);
}
void downsampleCuda(const float* depth, float* out, int w, int h, float sigmaDepth) {
  downsampleImpl<Backend::Cuda>(depth, out, w, h, sigmaDepth);
}
void vertexNormalMapCuda(const float* depth, Float3* vertices, Float3* normals, int w, int h, float fx, float fy,
                        float cx, float cy, float depthJump) {
  vertexNormalMapImpl<Backend::Cuda>(depth, vertices, normals, w, h, fx, fy, cx, cy, depthJump);
}

void intensityCuda(const Rgb8* color, float* out, int w, int h) { intensityImpl<Backend::Cuda>(color, out, w, h); }
void downsampleIntensityCuda(const float* intensity, float* out, int w, int h) {
  downsampleIntensityImpl<Backend::Cuda>(intensity, out, w, h);
}

}  // namespace hf::fusion::detail
