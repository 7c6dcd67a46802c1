#include "fusion/FusionBackends.h"
#include "fusion/PreprocessImpl.h"

namespace hf::fusion::detail {

void cleanDepthCpu(const float* raw, float* clean, std::int64_t pixels, float minDepth, float maxDepth) {
  cleanDepthImpl<Backend::Cpu>(raw, clean, pixels, minDepth, maxDepth);
}
void bilateralFilterCpu(const float* depth, float* out, int w, int h, float sigmaSpace, float sigmaDepth) {
  bilateralFilterImpl<Backend::Cpu>(depth, out, w, h, sigmaSpace, sigmaDepth);
}
void downsampleCpu(const float* depth, float* out, int w, int h, float sigmaDepth) {
  downsampleImpl<Backend::Cpu>(depth, out, w, h, sigmaDepth);
}
void vertexNormalMapCpu(const float* depth, Float3* vertices, Float3* normals, int w, int h, float fx, float fy,
                        float cx, float cy, float depthJump) {
  vertexNormalMapImpl<Backend::Cpu>(depth, vertices, normals, w, h, fx, fy, cx, cy, depthJump);
}

void intensityCpu(const Rgb8* color, float* out, int w, int h) { intensityImpl<Backend::Cpu>(color, out, w, h); }
void downsampleIntensityCpu(const float* intensity, float* out, int w, int h) {
  downsampleIntensityImpl<Backend::Cpu>(intensity, out, w, h);
}

}  // namespace hf::fusion::detail
