#pragma once
// Per-element maths of detection, compiled for both backends (STYLE.md): one pixel and
// tree through traversal and voting, the mean-shift window sums, and the second pass.
// Vote weights are 2^-24 fixed-point integers summed with integer atomics, so every
// backend and thread count gives the same Hough space and the same second-pass sums.

#include <cstdint>

#include "hf/core/HostDevice.h"
#include "hf/detect/HoughGeometry.h"
#include "hf/forest/ExactMath.h"
#include "hf/forest/Feature.h"
#include "hf/forest/TreeModel.h"

namespace hf::detect::kernels {

using u64 = unsigned long long;

/// Trees a Detector takes at most (they travel to kernels by value).
inline constexpr int kMaxTrees = 16;
/// Regions one second pass takes at most (a 64-bit mask holds them).
inline constexpr int kMaxRegions = 64;
/// Fixed-point scale of vote weights.
inline constexpr float kFixedScale = 16777216.0f;  // 2^24

/// Per-statistics totals the detector derives from a tree once.
struct NodeTotalsView {
  const float* voteScale = nullptr;              ///< [statisticsCount] object probability / votes in the cube
  const std::uint32_t* classTotal = nullptr;     ///< [statisticsCount] samples of all classes
  const std::uint32_t* orientationTotal = nullptr;  ///< [statisticsCount] samples in the orientation histogram
};

struct ForestView {
  forest::TreeView trees[kMaxTrees];
  NodeTotalsView totals[kMaxTrees];
  int treeCount = 0;
};

/// Which pixels vote and how deep the trees are descended.
struct VoteParams {
  HoughGeometry grid;
  int stride = 1;
  int stridedWidth = 0, stridedHeight = 0;  ///< ceil(width / stride), ceil(height / stride)
  int maxDepth = 1 << 20;
  HF_HD_INLINE std::int64_t pixelsPerTree() const { return std::int64_t(stridedWidth) * stridedHeight; }
};

HF_HD_INLINE void atomicAddU64(u64* address, u64 value) {
#if defined(__CUDA_ARCH__)
  atomicAdd(address, value);
#else
  __atomic_fetch_add(address, value, __ATOMIC_RELAXED);
#endif
}

/// Pixel of element i (tree-major: i = tree · pixelsPerTree + pixel).
HF_HD_INLINE void elementPixel(const VoteParams& p, std::int64_t i, int& tree, int& x, int& y) {
  const std::int64_t perTree = p.pixelsPerTree();
  tree = int(i / perTree);
  const std::int64_t k = i - std::int64_t(tree) * perTree;
  x = int(k % p.stridedWidth) * p.stride;
  y = int(k / p.stridedWidth) * p.stride;
}

/// The 3D point (camera frame, metres) of pixel (x, y) at depth d.
HF_HD_INLINE void pixelPoint(const HoughGeometry& g, int x, int y, float d, float& px, float& py, float& pz) {
  namespace e = forest::exact;
  px = e::div(e::mul(e::sub(float(x), g.cx), d), g.fx);
  py = e::div(e::mul(e::sub(float(y), g.cy), d), g.fy);
  pz = d;
}

/// Fixed-point weight of one vote: bin count × (object probability / votes in cube) × depth.
HF_HD_INLINE u64 fixedVoteWeight(float scaleTimesDepth, std::uint32_t count) {
  namespace e = forest::exact;
  const float w = e::mul(e::mul(scaleTimesDepth, float(count)), kFixedScale);
  return u64(e::add(w, 0.5f));
}

/// Where a vote of bin `bin` from point (px, py, pz) lands (metres).
HF_HD_INLINE void votePosition(const forest::VoteCubeGeometry& cube, int bin, float px, float py, float pz, float& vx,
                               float& vy, float& vz) {
  namespace e = forest::exact;
  float ox, oy, oz;
  forest::voteBinCentre(cube, bin, ox, oy, oz);
  vx = e::add(px, ox);
  vy = e::add(py, oy);
  vz = e::add(pz, oz);
}

/// First pass for element i: traverses the tree, records the statistics index reached
/// (-1: no depth or no statistics) and adds its votes to the grid.
HF_HD_INLINE void voteElement(const ForestView& forest, const forest::FeatureImagesView& images, const VoteParams& p,
                              std::int64_t i,
                              std::int32_t* reached,  // [trees, stridedHeight, stridedWidth]
                              u64* grid) {            // [nz, ny, nx]
  int t, x, y;
  elementPixel(p, i, t, x, y);
  const float d = images.depthAt(x, y);
  if (!(d > 0.0f)) {
    reached[i] = -1;
    return;
  }
  const forest::TreeView& tree = forest.trees[t];
  const int node = forest::traverse(tree, images, x, y, d, p.maxDepth);
  const int s = tree.nodes[node].statistics;
  reached[i] = s;
  if (s < 0) return;
  const float scale = forest::exact::mul(forest.totals[t].voteScale[s], d);
  if (!(scale > 0.0f)) return;
  float px, py, pz;
  pixelPoint(p.grid, x, y, d, px, py, pz);
  const std::uint32_t begin = tree.voteBegin[s], end = tree.voteBegin[s + 1];
  for (std::uint32_t k = begin; k < end; ++k) {
    float vx, vy, vz;
    votePosition(tree.voteCube, int(tree.voteBin[k]), px, py, pz, vx, vy, vz);
    int ix, iy, iz;
    if (!cellOf(p.grid, vx, vy, vz, ix, iy, iz)) continue;
    atomicAddU64(grid + cellIndex(p.grid, ix, iy, iz), fixedVoteWeight(scale, tree.voteCount[k]));
  }
}

// ---- mean shift ----------------------------------------------------------------------

struct WindowSums {
  u64 m = 0, mx = 0, my = 0, mz = 0;  ///< mass and mass-weighted cell indices
};

struct MeanShiftResult {
  int cell[3] = {0, 0, 0};
  int iterations = 0;
  WindowSums sums;  ///< of the final window
};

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

/// Adds the cells lane, lane + lanes, ... of the window of half-size r around (cx, cy, cz)
/// (clipped to the grid) to `sums`.
HF_HD_INLINE void addWindowCells(const u64* grid,  // [nz, ny, nx]
                                 const HoughGeometry& g, int cx, int cy, int cz, int r, int lane, int lanes,
                                 WindowSums& sums) {
  const int w = 2 * r + 1;
  const int rows = w * w;
  // Lanes walk rows of the window (x runs inside), so a row is read contiguously.
  for (int row = lane; row < rows; row += lanes) {
    const int iz = cz - r + row / w, iy = cy - r + row % w;
    if (iz < 0 || iy < 0 || iz >= g.nz || iy >= g.ny) continue;
    const int x0 = cx - r < 0 ? 0 : cx - r, x1 = cx + r + 1 > g.nx ? g.nx : cx + r + 1;
    const u64* line = grid + cellIndex(g, 0, iy, iz);
    for (int ix = x0; ix < x1; ++ix) {
      const u64 m = line[ix];
      if (m == 0) continue;
      sums.m += m;
      sums.mx += m * u64(ix);
      sums.my += m * u64(iy);
      sums.mz += m * u64(iz);
    }
  }
}

/// The cell nearest the window's centroid; false (and no change) when it is empty.
HF_HD_INLINE bool centroidCell(const WindowSums& s, int& cx, int& cy, int& cz) {
  if (s.m == 0) return false;
  cx = int((2 * s.mx + s.m) / (2 * s.m));
  cy = int((2 * s.my + s.m) / (2 * s.m));
  cz = int((2 * s.mz + s.m) / (2 * s.m));
  return true;
}

/// Occupancy blocks: spacing^3 cells, [by, bx] per z-slab, x fastest.
HF_HD_INLINE int blocksAlong(int cells, int spacing) { return (cells + spacing - 1) / spacing; }
HF_HD_INLINE std::int64_t occupancyBlockOfCell(const HoughGeometry& g, int spacing, std::int64_t cell) {
  const int ix = int(cell % g.nx), iy = int((cell / g.nx) % g.ny), iz = int(cell / (std::int64_t(g.nx) * g.ny));
  return ix / spacing + std::int64_t(blocksAlong(g.nx, spacing)) * (iy / spacing + std::int64_t(blocksAlong(g.ny, spacing)) * (iz / spacing));
}

/// True when a block overlapping the window of half-size r around (cx, cy, cz) holds votes.
HF_HD_INLINE bool windowMayHoldVotes(const std::uint8_t* occupied,  // [bz, by, bx]
                                     const HoughGeometry& g, int spacing, int cx, int cy, int cz, int r) {
  const int bx = blocksAlong(g.nx, spacing), by = blocksAlong(g.ny, spacing);
  const auto lo = [&](int c) { return (c - r < 0 ? 0 : c - r) / spacing; };
  const auto hi = [&](int c, int n) { return (c + r >= n ? n - 1 : c + r) / spacing; };
  for (int z = lo(cz); z <= hi(cz, g.nz); ++z)
    for (int y = lo(cy); y <= hi(cy, g.ny); ++y)
      for (int x = lo(cx); x <= hi(cx, g.nx); ++x)
        if (occupied[x + std::int64_t(bx) * (y + std::int64_t(by) * z)]) return true;
  return false;
}

/// Whole mean shift of one start on one thread (the CPU path). Starts whose window
/// touches no occupied block stop at once with an empty window (exactly what summing
/// it would give).
HF_HD_INLINE void meanShiftStart(const u64* grid, const std::uint8_t* occupied, const HoughGeometry& g, int spacing,
                                 int r, int maxIterations, int k, MeanShiftResult& out) {
  int cx, cy, cz;
  startCell(g, spacing, k, cx, cy, cz);
  WindowSums sums;
  int iterations = 0;
  while (iterations > 0 || windowMayHoldVotes(occupied, g, spacing, cx, cy, cz, r)) {
    sums = WindowSums{};
    addWindowCells(grid, g, cx, cy, cz, r, 0, 1, sums);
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

// ---- second pass -----------------------------------------------------------------------

struct RegionKernel {
  int kind = 0;  ///< 0 = cube of cells, 1 = sphere
  int cx = 0, cy = 0, cz = 0, r = 0;
  float x = 0, y = 0, z = 0, radius2 = 0;
  float boundX = 0, boundY = 0, boundZ = 0, boundRadius = 0;  ///< a sphere holding the region (metres)
};

/// Whether a vote at (vx, vy, vz), in cell (ix, iy, iz) when `inGrid`, lies in a region.
HF_HD_INLINE bool insideRegion(const RegionKernel& region, bool inGrid, int ix, int iy, int iz, float vx, float vy,
                               float vz) {
  if (region.kind == 1) {
    namespace e = forest::exact;
    const float dx = e::sub(vx, region.x), dy = e::sub(vy, region.y), dz = e::sub(vz, region.z);
    return e::add(e::add(e::mul(dx, dx), e::mul(dy, dy)), e::mul(dz, dz)) <= region.radius2;
  }
  if (!inGrid) return false;
  const int ax = ix - region.cx, ay = iy - region.cy, az = iz - region.cz;
  return ax >= -region.r && ax <= region.r && ay >= -region.r && ay <= region.r && az >= -region.r && az <= region.r;
}

/// Second pass for element i: the votes of its node that fall inside each region are
/// summed (each vote's cell is found once, then tested against the regions whose
/// bounding sphere the node's voting cube can reach), then the node's class and
/// orientation histograms are added weighted by that sum. The orientation loop starts at
/// an entry chosen by the pixel (thesis Listing 5.2), so threads of one region do not all
/// hit the same address at once.
HF_HD_INLINE void retrieveElement(const ForestView& forest, const forest::FeatureImagesView& images,
                                  const VoteParams& p, std::int64_t i,
                                  const std::int32_t* reached,  // [trees, stridedHeight, stridedWidth]
                                  const RegionKernel* regions, int regionCount,  // [regionCount <= 64]
                                  int classCount, int orientationBins,
                                  u64* regionMass,          // [regionCount]
                                  u64* regionClass,         // [regionCount, classCount]
                                  u64* regionOrientation) { // [regionCount, orientationBins]
  const int s = reached[i];
  if (s < 0) return;
  int t, x, y;
  elementPixel(p, i, t, x, y);
  const float d = images.depthAt(x, y);
  const forest::TreeView& tree = forest.trees[t];
  const float scale = forest::exact::mul(forest.totals[t].voteScale[s], d);
  if (!(scale > 0.0f)) return;
  float px, py, pz;
  pixelPoint(p.grid, x, y, d, px, py, pz);
  const float reach = 0.8660254f * tree.voteCube.size;  // half the cube's diagonal
  std::uint64_t candidates = 0;
  for (int r = 0; r < regionCount; ++r) {
    const RegionKernel& region = regions[r];
    const float bx = px - region.boundX, by = py - region.boundY, bz = pz - region.boundZ;
    const float limit = region.boundRadius + reach;
    if (bx * bx + by * by + bz * bz <= limit * limit) candidates |= std::uint64_t(1) << r;
  }
  if (candidates == 0) return;
  u64 mass[kMaxRegions];
  for (int r = 0; r < regionCount; ++r) mass[r] = 0;
  const std::uint32_t begin = tree.voteBegin[s], end = tree.voteBegin[s + 1];
  for (std::uint32_t k = begin; k < end; ++k) {
    float vx, vy, vz;
    votePosition(tree.voteCube, int(tree.voteBin[k]), px, py, pz, vx, vy, vz);
    int ix = 0, iy = 0, iz = 0;
    const bool inGrid = cellOf(p.grid, vx, vy, vz, ix, iy, iz);
    const u64 w = fixedVoteWeight(scale, tree.voteCount[k]);
    for (std::uint64_t left = candidates; left != 0; left &= left - 1) {
#if defined(__CUDA_ARCH__)
      const int r = __ffsll((long long)left) - 1;
#else
      const int r = __builtin_ctzll(left);
#endif
      if (insideRegion(regions[r], inGrid, ix, iy, iz, vx, vy, vz)) mass[r] += w;
    }
  }
  for (int r = 0; r < regionCount; ++r) {
    if (mass[r] == 0) continue;
    atomicAddU64(regionMass + r, mass[r]);
    const u64 classTotal = forest.totals[t].classTotal[s];
    if (classTotal > 0)
      for (int c = 0; c < classCount; ++c) {
        const u64 v = mass[r] * u64(tree.classCounts[std::int64_t(s) * classCount + c]) / classTotal;
        if (v) atomicAddU64(regionClass + std::int64_t(r) * classCount + c, v);
      }
    const u64 orientationTotal = forest.totals[t].orientationTotal[s];
    const std::uint32_t ob = tree.orientationBegin[s], oe = tree.orientationBegin[s + 1];
    const std::uint32_t n = oe - ob;
    if (orientationTotal == 0 || n == 0) continue;
    const std::uint32_t first = std::uint32_t(i % std::int64_t(n));
    for (std::uint32_t j = 0; j < n; ++j) {
      std::uint32_t k = first + j;
      k = k >= n ? k - n : k;
      const u64 v = mass[r] * u64(tree.orientationCount[ob + k]) / orientationTotal;
      if (v) atomicAddU64(regionOrientation + std::int64_t(r) * orientationBins + tree.orientationBin[ob + k], v);
    }
  }
}

/// Evaluation-grid pass for element i: each vote adds its class shares to its block.
HF_HD_INLINE void blockClassElement(const ForestView& forest, const forest::FeatureImagesView& images,
                                    const VoteParams& p, std::int64_t i,
                                    const std::int32_t* reached,  // [trees, stridedHeight, stridedWidth]
                                    int blockSize, int bx, int by, int classCount,
                                    u64* blockClass) {  // [bz, by, bx, classCount]
  const int s = reached[i];
  if (s < 0) return;
  int t, x, y;
  elementPixel(p, i, t, x, y);
  const float d = images.depthAt(x, y);
  const forest::TreeView& tree = forest.trees[t];
  const float scale = forest::exact::mul(forest.totals[t].voteScale[s], d);
  const u64 classTotal = forest.totals[t].classTotal[s];
  if (!(scale > 0.0f) || classTotal == 0) return;
  float px, py, pz;
  pixelPoint(p.grid, x, y, d, px, py, pz);
  for (std::uint32_t k = tree.voteBegin[s]; k < tree.voteBegin[s + 1]; ++k) {
    float vx, vy, vz;
    votePosition(tree.voteCube, int(tree.voteBin[k]), px, py, pz, vx, vy, vz);
    int ix, iy, iz;
    if (!cellOf(p.grid, vx, vy, vz, ix, iy, iz)) continue;
    const u64 w = fixedVoteWeight(scale, tree.voteCount[k]);
    const std::int64_t block = (ix / blockSize) + std::int64_t(bx) * ((iy / blockSize) + std::int64_t(by) * (iz / blockSize));
    for (int c = 1; c < classCount; ++c) {
      const u64 v = w * u64(tree.classCounts[std::int64_t(s) * classCount + c]) / classTotal;
      if (v) atomicAddU64(blockClass + block * classCount + c, v);
    }
  }
}

}  // namespace hf::detect::kernels
