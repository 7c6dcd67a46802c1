#pragma once
// Feature planes of one image (compile-twice: FeatureImagesCPU.cpp, FeatureImagesCUDA.cu).
// The per-pixel values are the shared kernels of FeatureImagesKernels.h; the sums are
// modulo 2^32, so any order of summation gives the same planes. CUDA runs the
// element-parallel value pass here, then scan kernels of its own (FeatureImagesCUDA.cu);
// featurePlanesPasses is their plain reference. The CPU walks the image once row by row
// (each row's prefix sums plus the row above), which touches every plane element once
// instead of four times.

#include <cstdint>

#include "forest/FeatureImagesKernels.h"
#include "hf/core/ParallelFor.h"

namespace hf::forest::detail {

/// CPU: rows in parallel (depth, values and row prefix sums of row y into plane row
/// y + 1), then the column sums as "row += row above", column chunks in parallel.
inline void featurePlanesRows(const Rgb8* color,      // [h, w]
                              const float* depthIn,   // [h, w] metres
                              float* depthOut,        // [h, w] metres, filled when fill
                              std::uint32_t* planes,  // [h+1, w+1, kFeaturePlaneCount]
                              const float* linear,    // [256] sRGB → linear (CIELab only)
                              int w, int h, bool lab, bool fill) {
  const std::int64_t rowStride = std::int64_t(w + 1) * kFeaturePlaneCount;
  for (std::int64_t j = 0; j < rowStride; ++j) planes[j] = 0;
  parallelFor<Backend::Cpu>(h, [=](std::int64_t y) {
    const std::int64_t first = y * w;
    for (int x = 0; x < w; ++x) depthOut[first + x] = planeDepth(depthIn, w, x, int(y), fill);
    std::uint32_t* row = planes + (y + 1) * rowStride;
    std::uint32_t sum[kFeaturePlaneCount] = {};
    for (int p = 0; p < kFeaturePlaneCount; ++p) row[p] = 0;
    for (int x = 0; x < w; ++x) {
      std::uint32_t v[kFeaturePlaneCount];
      pixelPlaneValues(color[first + x], depthOut[first + x], linear, lab, v);
      std::uint32_t* out = row + std::int64_t(x + 1) * kFeaturePlaneCount;
      for (int p = 0; p < kFeaturePlaneCount; ++p) {
        sum[p] += v[p];
        out[p] = sum[p];
      }
    }
  });
  constexpr std::int64_t kChunk = 1024;  // elements of a row per task (cache lines stay whole)
  const std::int64_t chunks = (rowStride + kChunk - 1) / kChunk;
  parallelFor<Backend::Cpu>(chunks, [=](std::int64_t c) {
    const std::int64_t j0 = c * kChunk, j1 = j0 + kChunk < rowStride ? j0 + kChunk : rowStride;
    for (int y = 2; y <= h; ++y) {
      std::uint32_t* row = planes + std::int64_t(y) * rowStride;
      const std::uint32_t* above = row - rowStride;
      for (std::int64_t j = j0; j < j1; ++j) row[j] += above[j];
    }
  });
}

/// The depth used for queries and the per-pixel plane values (before summation), into
/// planes of any layout; the border row and column are zero.
template <Backend B>
void featurePlaneValues(const Rgb8* color,      // [h, w]
                        const float* depthIn,   // [h, w] metres
                        float* depthOut,        // [h, w] metres, filled when fill
                        std::uint32_t* planes,  // [(h+1) · (w+1) · kFeaturePlaneCount] in `layout`
                        const float* linear,    // [256] sRGB → linear (CIELab only)
                        int w, int h, bool lab, bool fill, PlaneLayout layout,
                        std::int16_t* pixelColour = nullptr) {  // [3, h, w] or null
  const std::int64_t rowPixels = w + 1, pixels = std::int64_t(w) * h;
  parallelFor<B>(pixels, [=] HF_HD(std::int64_t i) {
    depthOut[i] = planeDepth(depthIn, w, int(i % w), int(i / w), fill);
  });
  parallelFor<B>(rowPixels * (h + 1), [=] HF_HD(std::int64_t i) {
    const int x = int(i % rowPixels) - 1, y = int(i / rowPixels) - 1;
    std::uint32_t v[kFeaturePlaneCount] = {};
    if (x >= 0 && y >= 0) {
      const std::int64_t pixel = std::int64_t(y) * w + x;
      pixelPlaneValues(color[pixel], depthOut[pixel], linear, lab, v);
      if (pixelColour)
        for (int c = 0; c < 3; ++c) pixelColour[c * pixels + pixel] = std::int16_t(std::int32_t(v[kColourPlane0 + c]));
    }
    for (int p = 0; p < kFeaturePlaneCount; ++p) planes[layout.index(p, i)] = v[p];
  });
}

/// Element-parallel passes, into planes of any layout (the reference for CUDA's own
/// scan kernels, FeatureImagesCUDA.cu, and the CPU in tests).
template <Backend B>
void featurePlanesPasses(const Rgb8* color,      // [h, w]
                         const float* depthIn,   // [h, w] metres
                         float* depthOut,        // [h, w] metres, filled when fill
                         std::uint32_t* planes,  // [(h+1) · (w+1) · kFeaturePlaneCount] in `layout`
                         const float* linear,    // [256] sRGB → linear (CIELab only)
                         int w, int h, bool lab, bool fill, PlaneLayout layout) {
  const std::int64_t rowPixels = w + 1;
  featurePlaneValues<B>(color, depthIn, depthOut, planes, linear, w, h, lab, fill, layout);
  // Row prefix sums: one element per (row, plane).
  parallelFor<B>(std::int64_t(h) * kFeaturePlaneCount, [=] HF_HD(std::int64_t i) {
    const std::int64_t y = i / kFeaturePlaneCount + 1;
    const int p = int(i % kFeaturePlaneCount);
    std::uint32_t sum = 0;
    for (int x = 1; x <= w; ++x) {
      std::uint32_t& e = planes[layout.index(p, y * rowPixels + x)];
      sum += e;
      e = sum;
    }
  });
  // Column prefix sums: one element per (column, plane), columns fastest, so that
  // neighbouring threads walk neighbouring elements in the planar layout.
  parallelFor<B>(std::int64_t(w) * kFeaturePlaneCount, [=] HF_HD(std::int64_t i) {
    const std::int64_t x = i % w + 1;
    const int p = int(i / w);
    std::uint32_t sum = 0;
    for (int y = 1; y <= h; ++y) {
      std::uint32_t& e = planes[layout.index(p, y * rowPixels + x)];
      sum += e;
      e = sum;
    }
  });
}

}  // namespace hf::forest::detail
