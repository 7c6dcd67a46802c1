// Dispatchers of the fusion stages: the CPU backend, or CUDA when built (never a
// silent fallback).

#include "fusion/FusionBackends.h"

#include <string>

#include "hf/Config.h"
#include "hf/core/Error.h"

namespace hf::fusion::detail {
namespace {

[[maybe_unused]] [[noreturn]] void noCuda(const char* stage, const Device& device) {
  throw Error(std::string("fusion ") + stage + ": device " + device.toString() +
              " needs CUDA, but this build of HoughFusion was built without CUDA");
}

}  // namespace

#if HF_HAVE_CUDA
#define HF_FUSION_DISPATCH(stage, cpuCall, cudaCall) \
  do {                                               \
    if (device.isCpu()) {                            \
      cpuCall;                                       \
    } else {                                         \
      cudaCall;                                      \
    }                                                \
  } while (0)
#else
#define HF_FUSION_DISPATCH(stage, cpuCall, cudaCall) \
  do {                                               \
    if (device.isCpu()) {                            \
      cpuCall;                                       \
    } else {                                         \
      noCuda(stage, device);                         \
    }                                                \
  } while (0)
#endif

void cleanDepth(const Device& device, const float* raw, float* clean, std::int64_t pixels, float minDepth,
                float maxDepth) {
  HF_FUSION_DISPATCH("cleanDepth", cleanDepthCpu(raw, clean, pixels, minDepth, maxDepth),
                     cleanDepthCuda(raw, clean, pixels, minDepth, maxDepth));
}

void bilateralFilter(const Device& device, const float* depth, float* out, int w, int h, float sigmaSpace,
                     float sigmaDepth) {
  HF_FUSION_DISPATCH("bilateralFilter", bilateralFilterCpu(depth, out, w, h, sigmaSpace, sigmaDepth),
                     bilateralFilterCuda(depth, out, w, h, sigmaSpace, sigmaDepth));
}

void downsample(const Device& device, const float* depth, float* out, int w, int h, float sigmaDepth) {
  HF_FUSION_DISPATCH("downsample", downsampleCpu(depth, out, w, h, sigmaDepth),
                     downsampleCuda(depth, out, w, h, sigmaDepth));
}

void vertexNormalMap(const Device& device, const float* depth, Float3* vertices, Float3* normals, int w, int h,
                     float fx, float fy, float cx, float cy, float depthJump) {
  HF_FUSION_DISPATCH("vertexNormalMap", vertexNormalMapCpu(depth, vertices, normals, w, h, fx, fy, cx, cy, depthJump),
                     vertexNormalMapCuda(depth, vertices, normals, w, h, fx, fy, cx, cy, depthJump));
}

void intensity(const Device& device, const Rgb8* color, float* out, int w, int h) {
  HF_FUSION_DISPATCH("intensity", intensityCpu(color, out, w, h), intensityCuda(color, out, w, h));
}

void downsampleIntensity(const Device& device, const float* intensity, float* out, int w, int h) {
  HF_FUSION_DISPATCH("downsampleIntensity", downsampleIntensityCpu(intensity, out, w, h),
                     downsampleIntensityCuda(intensity, out, w, h));
}

void integrate(const Device& device, const IntegrateParams& params, const float* depth, const Rgb8* color,
               TsdfVoxel* tsdf, ColorVoxel* colors) {
  HF_FUSION_DISPATCH("integrate", integrateCpu(params, depth, color, tsdf, colors),
                     integrateCuda(params, depth, color, tsdf, colors));
}

void raycast(const Device& device, const RaycastParams& params, const TsdfVoxel* tsdf, const ColorVoxel* colors,
             const float* hintDepth, const float* priorDepth, Float3* vertices, Float3* normals, float* depth, Rgb8* shaded, Rgb8* color) {
  HF_FUSION_DISPATCH("raycast",
                     raycastCpu(params, tsdf, colors, hintDepth, priorDepth, vertices, normals, depth, shaded, color),
                     raycastCuda(params, tsdf, colors, hintDepth, priorDepth, vertices, normals, depth, shaded, color));
}

void icpReduce(const Device& device, const IcpParams& params, const Float3* liveVertices, const Float3* liveNormals,
               const Float3* modelVertices, const Float3* modelNormals, double* scratch, double sums[kIcpTerms]) {
  HF_FUSION_DISPATCH("icpReduce",
                     icpReduceCpu(params, liveVertices, liveNormals, modelVertices, modelNormals, scratch, sums),
                     icpReduceCuda(params, liveVertices, liveNormals, modelVertices, modelNormals, scratch, sums));
}

#undef HF_FUSION_DISPATCH

}  // namespace hf::fusion::detail
