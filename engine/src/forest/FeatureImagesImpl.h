#pragma once
// Feature planes of one image (compile-twice: FeatureImagesCPU.cpp, FeatureImagesCUDA.cu).
// Pixel values first, then row prefix sums, then column prefix sums, all modulo 2^32,
// so any order gives the same planes.

#include <cstdint>

#include "forest/FeatureImagesKernels.h"
#include "hf/core/ParallelFor.h"

namespace hf::forest::detail {

inline constexpr int kDepthFillRadius = 8;

template <Backend B>
void featurePlanesImpl(const Rgb8* color,      // [h, w]
                       const float* depthIn,   // [h, w] metres
                       float* depthOut,        // [h, w] metres, filled when fill
                       std::uint32_t* planes,  // [h+1, w+1, kFeaturePlaneCount]
                       const float* linear,    // [256] sRGB → linear (CIELab only)
                       int w, int h, bool lab, bool fill) {
  const std::int64_t rowStride = std::int64_t(w + 1) * kFeaturePlaneCount;
  parallelFor<B>(std::int64_t(w) * h, [=] HF_HD(std::int64_t i) {
    const int x = int(i % w), y = int(i / w);
    depthOut[i] = fill ? filledDepth(depthIn, w, x, y, kDepthFillRadius) : (depthIn[i] > 0.0f ? depthIn[i] : 0.0f);
  });
  parallelFor<B>(std::int64_t(w + 1) * (h + 1), [=] HF_HD(std::int64_t i) {
    const int x = int(i % (w + 1)) - 1, y = int(i / (w + 1)) - 1;
    std::uint32_t* out = planes + i * kFeaturePlaneCount;
    if (x < 0 || y < 0) {
      for (int p = 0; p < kFeaturePlaneCount; ++p) out[p] = 0;
      return;
    }
    const std::int64_t pixel = std::int64_t(y) * w + x;
    const std::uint32_t mm = depthMillimetres(depthOut[pixel]);
    out[kDepthPlane] = mm;
    out[kValidPlane] = mm > 0 ? 1u : 0u;
    const Rgb8 c = color[pixel];
    if (lab) {
      std::int32_t v[3];
      labFixedPoint(c, linear, v);
      for (int k = 0; k < 3; ++k) out[kColourPlane0 + k] = std::uint32_t(v[k]);
    } else {
      out[kColourPlane0 + 0] = c.r;
      out[kColourPlane0 + 1] = c.g;
      out[kColourPlane0 + 2] = c.b;
    }
  });
  // Row prefix sums: one element per (row, plane).
  parallelFor<B>(std::int64_t(h) * kFeaturePlaneCount, [=] HF_HD(std::int64_t i) {
    const int y = int(i / kFeaturePlaneCount) + 1, p = int(i % kFeaturePlaneCount);
    std::uint32_t* row = planes + y * rowStride + p;
    std::uint32_t sum = 0;
    for (int x = 1; x <= w; ++x) {
      sum += row[x * kFeaturePlaneCount];
      row[x * kFeaturePlaneCount] = sum;
    }
  });
  // Column prefix sums: one element per (column, plane).
  parallelFor<B>(std::int64_t(w) * kFeaturePlaneCount, [=] HF_HD(std::int64_t i) {
    const std::int64_t column = (i / kFeaturePlaneCount + 1) * kFeaturePlaneCount + i % kFeaturePlaneCount;
    std::uint32_t sum = 0;
    for (int y = 1; y <= h; ++y) {
      sum += planes[y * rowStride + column];
      planes[y * rowStride + column] = sum;
    }
  });
}

}  // namespace hf::forest::detail
