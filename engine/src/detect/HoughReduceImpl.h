#pragma once
// The Hough-grid reductions (HoughReduceKernels.h) written once against parallelFor<B>;
// DetectCPU.cpp and DetectCUDA.cu instantiate them.

#include "detect/HoughReduceKernels.h"
#include "hf/core/ParallelFor.h"

namespace hf::detect::detail {

template <Backend B>
void projectionImpl(const kernels::u64* grid,  // [nz, ny, nx]
                    const HoughGeometry& g, bool alongZ, double scale,
                    float* out) {  // [ny or nz, nx]
  const std::int64_t n = std::int64_t(g.nx) * (alongZ ? g.ny : g.nz);
  const HoughGeometry geometry = g;
  parallelFor<B>(n, [=] HF_HD(std::int64_t i) { out[i] = kernels::projectionElement(grid, geometry, alongZ, scale, i); });
}

template <Backend B>
void rowCountsImpl(const kernels::u64* grid, const HoughGeometry& g, double scale, float threshold,
                   std::int32_t* counts) {  // [ny·nz]
  const std::int64_t rows = std::int64_t(g.ny) * g.nz;
  const HoughGeometry geometry = g;
  parallelFor<B>(rows, [=] HF_HD(std::int64_t r) {
    counts[r] = kernels::rowCountAbove(grid, geometry, scale, threshold, r);
  });
}

template <Backend B>
void compactImpl(const kernels::u64* grid, const HoughGeometry& g, double scale, float threshold,
                 const std::int64_t* rowStart,  // [ny·nz]
                 std::int64_t capacity,
                 kernels::CellValue* out) {  // [capacity]
  const std::int64_t rows = std::int64_t(g.ny) * g.nz;
  const HoughGeometry geometry = g;
  parallelFor<B>(rows, [=] HF_HD(std::int64_t r) {
    kernels::rowCompact(grid, geometry, scale, threshold, rowStart, capacity, r, out);
  });
}

}  // namespace hf::detect::detail
