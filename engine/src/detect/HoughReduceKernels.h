#pragma once
// The Hough grid reduced to what a view shows, one element at a time, for both backends
// (HoughReduceImpl.h): a projection (sums along z or y) and the cells above a threshold.
// Sums stay 2^-24 fixed-point integers until the end, so CPU and CUDA give the same bits;
// a cell's (or a projection pixel's) normalised mass is float(double(sum) · scale) with
// scale = 1 / (the frame's vote mass), the same expression Detector::houghSpace() uses.

#include <cstdint>

#include "detect/DetectKernels.h"
#include "hf/detect/HoughGeometry.h"

namespace hf::detect::kernels {

/// The normalised mass of `sum` fixed-point votes.
HF_HD_INLINE float normalisedMass(u64 sum, double scale) { return float(double(sum) * scale); }

/// Projection pixel i of the grid summed along z (alongZ: pixel (ix, iy), i = ix + nx·iy)
/// or along y (pixel (ix, iz), i = ix + nx·iz): its normalised mass.
HF_HD_INLINE float projectionElement(const u64* grid,  // [nz, ny, nx]
                                     const HoughGeometry& g, bool alongZ, double scale, std::int64_t i) {
  const int ix = int(i % g.nx), row = int(i / g.nx);
  u64 sum = 0;
  if (alongZ) {
    for (int iz = 0; iz < g.nz; ++iz) sum += grid[cellIndex(g, ix, row, iz)];
  } else {
    for (int iy = 0; iy < g.ny; ++iy) sum += grid[cellIndex(g, ix, iy, row)];
  }
  return normalisedMass(sum, scale);
}

/// Whether a cell's normalised mass reaches the threshold (cells without votes never do).
HF_HD_INLINE bool cellAbove(u64 value, double scale, float threshold) {
  return value > 0 && normalisedMass(value, scale) >= threshold;
}

/// Cells above the threshold in grid row r (the nx cells of one (iy, iz), r = iy + ny·iz).
HF_HD_INLINE std::int32_t rowCountAbove(const u64* grid, const HoughGeometry& g, double scale, float threshold,
                                        std::int64_t r) {
  const u64* line = grid + r * g.nx;
  std::int32_t count = 0;
  for (int ix = 0; ix < g.nx; ++ix) count += cellAbove(line[ix], scale, threshold) ? 1 : 0;
  return count;
}

/// A cell as the compaction writes it: its linear index and fixed-point mass.
struct CellValue {
  std::int64_t index = 0;
  u64 value = 0;
};

/// Writes the cells above the threshold of row r at out[rowStart[r]], ...; those at or
/// beyond `capacity` are dropped (rowStart: exclusive prefix sums of rowCountAbove).
HF_HD_INLINE void rowCompact(const u64* grid, const HoughGeometry& g, double scale, float threshold,
                             const std::int64_t* rowStart,  // [ny·nz]
                             std::int64_t capacity, std::int64_t r,
                             CellValue* out) {  // [capacity]
  const u64* line = grid + r * g.nx;
  std::int64_t k = rowStart[r];
  for (int ix = 0; ix < g.nx && k < capacity; ++ix) {
    if (!cellAbove(line[ix], scale, threshold)) continue;
    out[k].index = r * g.nx + ix;
    out[k].value = line[ix];
    ++k;
  }
}

}  // namespace hf::detect::kernels
