#pragma once
// Mean shift over the Hough grid (thesis §5.2), compiled for both backends: flat cubic
// windows of (2r+1)^3 cells started on an even grid, each moved to the cell nearest its
// vote centroid until it stops. Every window sum comes from a summed-area table of the
// grid's mass and mass-weighted cell indices (4 channels), so one iteration reads 8
// corners instead of (2r+1)^3 cells. The table is built modulo 2^64 and so are the
// window sums, which makes them exactly the direct sums (those were u64 too): the
// mean shift is the same as summing every cell, on either backend.

#include <cstdint>

#include "hf/core/HostDevice.h"
#include "hf/detect/HoughGeometry.h"

namespace hf::detect::kernels {

using u64 = unsigned long long;

/// Channels of the summed-area table: mass, mass·ix, mass·iy, mass·iz.
inline constexpr int kSatChannels = 4;

struct WindowSums {
  u64 m = 0, mx = 0, my = 0, mz = 0;  ///< mass and mass-weighted cell indices
};

struct MeanShiftResult {
  int cell[3] = {0, 0, 0};
  int iterations = 0;
  WindowSums sums;  ///< of the final window
};

/// The table P has (nx+1) × (ny+1) × (nz+1) corners, 4 channels each (interleaved, x
/// fastest): P(X, Y, Z) = sum over cells x < X, y < Y, z < Z. Corners with X, Y or Z = 0
/// are 0 (set once when the table is allocated, never written after).
HF_HD_INLINE std::int64_t satCornerCount(const HoughGeometry& g) {
  return std::int64_t(g.nx + 1) * (g.ny + 1) * (g.nz + 1);
}
HF_HD_INLINE std::int64_t satIndex(const HoughGeometry& g, int X, int Y, int Z) {
  return (std::int64_t(X) + std::int64_t(g.nx + 1) * (std::int64_t(Y) + std::int64_t(g.ny + 1) * Z)) * kSatChannels;
}

/// The 4 channel values of cell (ix, iy, iz) holding mass m.
HF_HD_INLINE void cellChannels(u64 m, int ix, int iy, int iz, u64 v[kSatChannels]) {
  v[0] = m;
  v[1] = m * u64(ix);
  v[2] = m * u64(iy);
  v[3] = m * u64(iz);
}

/// The 4 channels of the table at corner (X, Y, Z) for X >= 1, given row = sum of the
/// channels of cells x < X of row (Y-1, Z-1) and the three corners before it (mod 2^64):
/// P(X,Y,Z) = row + P(X,Y-1,Z) + P(X,Y,Z-1) − P(X,Y-1,Z-1).
HF_HD_INLINE void satCorner(u64* sat,  // [(nz+1), (ny+1), (nx+1), 4]
                            const HoughGeometry& g, int X, int Y, int Z, const u64 row[kSatChannels]) {
  u64* out = sat + satIndex(g, X, Y, Z);
  const u64* below = sat + satIndex(g, X, Y - 1, Z);
  const u64* before = sat + satIndex(g, X, Y, Z - 1);
  const u64* both = sat + satIndex(g, X, Y - 1, Z - 1);
  for (int c = 0; c < kSatChannels; ++c) out[c] = row[c] + below[c] + before[c] - both[c];
}

/// Sums of the window of half-size r around cell (cx, cy, cz), clipped to the grid.
HF_HD_INLINE WindowSums windowSums(const u64* sat,  // [(nz+1), (ny+1), (nx+1), 4]
                                   const HoughGeometry& g, int cx, int cy, int cz, int r) {
  const int x0 = cx - r < 0 ? 0 : cx - r, x1 = cx + r + 1 > g.nx ? g.nx : cx + r + 1;
  const int y0 = cy - r < 0 ? 0 : cy - r, y1 = cy + r + 1 > g.ny ? g.ny : cy + r + 1;
  const int z0 = cz - r < 0 ? 0 : cz - r, z1 = cz + r + 1 > g.nz ? g.nz : cz + r + 1;
  u64 s[kSatChannels] = {0, 0, 0, 0};
  // Inclusion–exclusion over the 8 corners: + for an even number of lower bounds.
  const int xs[2] = {x1, x0}, ys[2] = {y1, y0}, zs[2] = {z1, z0};
  for (int corner = 0; corner < 8; ++corner) {
    const int a = corner & 1, b = (corner >> 1) & 1, c = (corner >> 2) & 1;
    const u64* p = sat + satIndex(g, xs[a], ys[b], zs[c]);
    if (((a + b + c) & 1) == 0)
      for (int k = 0; k < kSatChannels; ++k) s[k] += p[k];
    else
      for (int k = 0; k < kSatChannels; ++k) s[k] -= p[k];
  }
  WindowSums sums;
  sums.m = s[0];
  sums.mx = s[1];
  sums.my = s[2];
  sums.mz = s[3];
  return sums;
}

/// The sum of the whole grid (the table's far corner, mass channel).
HF_HD_INLINE u64 gridTotal(const u64* sat, const HoughGeometry& g) { return sat[satIndex(g, g.nx, g.ny, g.nz)]; }

/// Start k of the even grid: cells spacing/2 + j·spacing on each axis.
HF_HD_INLINE void startCell(const HoughGeometry& g, int spacing, int k, int& cx, int& cy, int& cz) {
  const int sx = (g.nx + spacing - 1) / spacing, sy = (g.ny + spacing - 1) / spacing;
  const int kx = k % sx, ky = (k / sx) % sy, kz = k / (sx * sy);
  cx = kx * spacing + spacing / 2;
  cy = ky * spacing + spacing / 2;
  cz = kz * spacing + spacing / 2;
  cx = cx < g.nx ? cx : g.nx - 1;
  cy = cy < g.ny ? cy : g.ny - 1;
  cz = cz < g.nz ? cz : g.nz - 1;
}

HF_HD_INLINE int startCount(const HoughGeometry& g, int spacing) {
  return ((g.nx + spacing - 1) / spacing) * ((g.ny + spacing - 1) / spacing) * ((g.nz + spacing - 1) / spacing);
}

/// The cell nearest the window's centroid; false (and no change) when it is empty.
HF_HD_INLINE bool centroidCell(const WindowSums& s, int& cx, int& cy, int& cz) {
  if (s.m == 0) return false;
  cx = int((2 * s.mx + s.m) / (2 * s.m));
  cy = int((2 * s.my + s.m) / (2 * s.m));
  cz = int((2 * s.mz + s.m) / (2 * s.m));
  return true;
}

/// Whole mean shift of start k on one thread (both backends). A start whose window holds
/// no votes stops at once with an empty window (iterations 0).
HF_HD_INLINE void meanShiftStart(const u64* sat,  // [(nz+1), (ny+1), (nx+1), 4]
                                 const HoughGeometry& g, int spacing, int r, int maxIterations, int k,
                                 MeanShiftResult& out) {
  int cx, cy, cz;
  startCell(g, spacing, k, cx, cy, cz);
  WindowSums sums;
  int iterations = 0;
  while (true) {
    sums = windowSums(sat, g, cx, cy, cz, r);
    int nx = cx, ny = cy, nz = cz;
    if (!centroidCell(sums, nx, ny, nz) || iterations >= maxIterations || (nx == cx && ny == cy && nz == cz)) break;
    cx = nx;
    cy = ny;
    cz = nz;
    ++iterations;
  }
  out.cell[0] = cx;
  out.cell[1] = cy;
  out.cell[2] = cz;
  out.iterations = iterations;
  out.sums = sums;
}

}  // namespace hf::detect::kernels
