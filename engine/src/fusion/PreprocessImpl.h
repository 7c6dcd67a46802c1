#pragma once
// Depth preprocessing written once against parallelFor<B> (PreprocessCPU.cpp,
// PreprocessCUDA.cu). Pointers are in the backend's memory.

#include <cstdint>

#include "fusion/PreprocessKernels.h"
#include "hf/core/ParallelFor.h"

namespace hf::fusion::detail {

template <Backend B>
void cleanDepthImpl(const float* raw,  // [h, w] metres
                    float* clean,      // [h, w]
                    std::int64_t pixels, float minDepth, float maxDepth) {
  parallelFor<B>(pixels, [=] HF_HD(std::int64_t i) { clean[i] = cleanDepth(raw[i], minDepth, maxDepth); });
}

template <Backend B>
void bilateralFilterImpl(const float* depth,  // [h, w] cleaned
                         float* out,          // [h, w]
                         int w, int h, float sigmaSpace, float sigmaDepth) {
  const float invSpace2 = 1.0f / (2.0f * sigmaSpace * sigmaSpace);
  const float invDepth2 = 1.0f / (2.0f * sigmaDepth * sigmaDepth);
  parallelFor<B>(std::int64_t(w) * h, [=] HF_HD(std::int64_t i) {
    out[i] = bilateralPixel(depth, w, h, int(i % w), int(i / w), invSpace2, invDepth2);
  });
}

template <Backend B>
void downsampleImpl(const float* depth,  // [h, w]
                    float* out,          // [h / 2, w / 2]
                    int w, int h, float sigmaDepth) {
  const int ow = w / 2, oh = h / 2;
  parallelFor<B>(std::int64_t(ow) * oh, [=] HF_HD(std::int64_t i) {
    out[i] = downsamplePixel(depth, w, int(i % ow), int(i / ow), sigmaDepth);
  });
}

template <Backend B>
void vertexNormalMapImpl(const float* depth,  // [h, w]
                         Float3* vertices,    // [h, w] camera frame
                         Float3* normals,     // [h, w] camera frame
                         int w, int h, float fx, float fy, float cx, float cy, float depthJump) {
  const std::int64_t n = std::int64_t(w) * h;
  parallelFor<B>(n, [=] HF_HD(std::int64_t i) {
    vertices[i] = vertexPixel(depth[i], int(i % w), int(i / w), fx, fy, cx, cy);
  });
  parallelFor<B>(n, [=] HF_HD(std::int64_t i) {
    normals[i] = normalPixel(vertices, w, h, int(i % w), int(i / w), depthJump);
  });
}

template <Backend B>
void intensityImpl(const Rgb8* color,  // [h, w]
                   float* out,         // [h, w]
                   int w, int h) {
  parallelFor<B>(std::int64_t(w) * h, [=] HF_HD(std::int64_t i) { out[i] = intensityPixel(color, w, h, int(i % w), int(i / w)); });
}

template <Backend B>
void downsampleIntensityImpl(const float* intensity,  // [h, w]
                             float* out,              // [h / 2, w / 2]
                             int w, int h) {
  const int ow = w / 2, oh = h / 2;
  parallelFor<B>(std::int64_t(ow) * oh,
                 [=] HF_HD(std::int64_t i) { out[i] = downsampleIntensityPixel(intensity, w, h, int(i % ow), int(i / ow)); });
}

}  // namespace hf::fusion::detail
