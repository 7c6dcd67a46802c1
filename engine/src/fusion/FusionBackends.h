#pragma once
// Backend entry points of the fusion stages (preprocess, integrate, raycast, ICP);
// pointers are in the backend's memory. The *Cpu functions are defined in *CPU.cpp,
// the *Cuda ones in *CUDA.cu; Dispatch.cpp picks by Device.

#include <cstdint>

#include "fusion/IcpKernels.h"
#include "fusion/RaycastKernels.h"
#include "fusion/TsdfIntegrateKernels.h"
#include "hf/core/Device.h"
#include "hf/fusion/Float3.h"

namespace hf::fusion::detail {

void cleanDepthCpu(const float* raw, float* clean, std::int64_t pixels, float minDepth, float maxDepth);
void bilateralFilterCpu(const float* depth, float* out, int w, int h, float sigmaSpace, float sigmaDepth);
void downsampleCpu(const float* depth, float* out, int w, int h, float sigmaDepth);
void vertexNormalMapCpu(const float* depth, Float3* vertices, Float3* normals, int w, int h, float fx, float fy,
                       float cx, float cy, float depthJump);
void intensityCpu(const Rgb8* color, float* out, int w, int h);
void downsampleIntensityCpu(const float* intensity, float* out, int w, int h);
void integrateCpu(const IntegrateParams& params, const float* depth, const Rgb8* color, TsdfVoxel* tsdf,
                 ColorVoxel* colors);
void raycastCpu(const RaycastParams& params, const TsdfVoxel* tsdf, const ColorVoxel* colors,
                const float* hintDepth, const float* priorDepth,
               Float3* vertices, Float3* normals, float* depth, Rgb8* shaded, Rgb8* color);
void icpReduceCpu(const IcpParams& params, const Float3* liveVertices, const Float3* liveNormals,
                 const Float3* modelVertices, const Float3* modelNormals, double* scratch, double sums[kIcpTerms]);

void cleanDepthCuda(const float* raw, float* clean, std::int64_t pixels, float minDepth, float maxDepth);
void bilateralFilterCuda(const float* depth, float* out, int w, int h, float sigmaSpace, float sigmaDepth);
void downsampleCuda(const float* depth, float* out, int w, int h, float sigmaDepth);
void vertexNormalMapCuda(const float* depth, Float3* vertices, Float3* normals, int w, int h, float fx, float fy,
                       float cx, float cy, float depthJump);
void intensityCuda(const Rgb8* color, float* out, int w, int h);
void downsampleIntensityCuda(const float* intensity, float* out, int w, int h);
void integrateCuda(const IntegrateParams& params, const float* depth, const Rgb8* color, TsdfVoxel* tsdf,
                 ColorVoxel* colors);
void raycastCuda(const RaycastParams& params, const TsdfVoxel* tsdf, const ColorVoxel* colors,
                const float* hintDepth, const float* priorDepth,
               Float3* vertices, Float3* normals, float* depth, Rgb8* shaded, Rgb8* color);
void icpReduceCuda(const IcpParams& params, const Float3* liveVertices, const Float3* liveNormals,
                 const Float3* modelVertices, const Float3* modelNormals, double* scratch, double sums[kIcpTerms]);

// Dispatchers: run on `device` (pointers in its memory); throw hf::Error for CUDA in a
// build without it.
void cleanDepth(const Device& device, const float* raw, float* clean, std::int64_t pixels, float minDepth,
                float maxDepth);
void bilateralFilter(const Device& device, const float* depth, float* out, int w, int h, float sigmaSpace,
                     float sigmaDepth);
void downsample(const Device& device, const float* depth, float* out, int w, int h, float sigmaDepth);
void vertexNormalMap(const Device& device, const float* depth, Float3* vertices, Float3* normals, int w, int h,
                     float fx, float fy, float cx, float cy, float depthJump);
/// Grey intensity (5x5 binomial) of a colour image, and its low-passed next pyramid level.
void intensity(const Device& device, const Rgb8* color, float* out, int w, int h);
void downsampleIntensity(const Device& device, const float* intensity, float* out, int w, int h);
void integrate(const Device& device, const IntegrateParams& params, const float* depth, const Rgb8* color,
               TsdfVoxel* tsdf, ColorVoxel* colors);
void raycast(const Device& device, const RaycastParams& params, const TsdfVoxel* tsdf, const ColorVoxel* colors,
             const float* hintDepth, const float* priorDepth, Float3* vertices, Float3* normals, float* depth, Rgb8* shaded, Rgb8* color);
/// The kIcpTerms sums over all live pixels, in a fixed order (deterministic per backend);
/// scratch: kIcpScratchDoubles in the device's memory (unused on the CPU).
void icpReduce(const Device& device, const IcpParams& params, const Float3* liveVertices, const Float3* liveNormals,
               const Float3* modelVertices, const Float3* modelNormals, double* scratch, double sums[kIcpTerms]);

}  // namespace hf::fusion::detail

namespace hf::fusion::detail {
/// Makes CUDA GPU `index` current for the calling thread (CUDA builds only).
void useCudaDevice(int index);
}  // namespace hf::fusion::detail
