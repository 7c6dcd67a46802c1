#pragma once
// Per-element maths of detection, compiled for both backends (STYLE.md): one pixel and
// tree through traversal and voting, and the second pass (mean shift is in
// MeanShiftKernels.h). Vote weights are 2^-24 fixed-point integers summed as integers
// (atomics, or per-thread grids added up), so every backend and thread count gives the
// same Hough space and the same second-pass sums.

#include <cstdint>

#include "hf/core/HostDevice.h"
#include "hf/detect/HoughGeometry.h"
#include "hf/forest/ExactMath.h"
#include "hf/forest/Feature.h"
#include "hf/forest/TreeModel.h"
#include "detect/WalkKernels.h"

namespace hf::detect::kernels {

using u64 = unsigned long long;

/// Trees a Detector takes at most (they travel to kernels by value).
inline constexpr int kMaxTrees = 16;
/// Regions one second pass takes at most (a 64-bit mask holds them).
inline constexpr int kMaxRegions = 64;
/// Fixed-point scale of vote weights.
inline constexpr float kFixedScale = 16777216.0f;  // 2^24

/// One voting-cube entry of a node with its bin resolved once per tree (on the host, so
/// both backends vote with the same offsets): the bin centre relative to the pixel's
/// point (metres) and the bin's sample count. 16 bytes, read in order per node.
struct VoteEntry {
  float ox = 0.0f, oy = 0.0f, oz = 0.0f;
  std::uint32_t count = 0;
};

/// Per-statistics totals the detector derives from a tree once.
struct NodeTotalsView {
  const float* voteScale = nullptr;              ///< [statisticsCount] object probability / votes in the cube
  const std::uint32_t* classTotal = nullptr;     ///< [statisticsCount] samples of all classes
  const std::uint32_t* orientationTotal = nullptr;  ///< [statisticsCount] samples in the orientation histogram
  const VoteEntry* votes = nullptr;  ///< [voteEntries] the tree's voteBin/voteCount, indexed like them
  const WalkNode* walk = nullptr;    ///< [nodeCount] the tree's nodes as walkNodesOf gives them
  const float* voteBox = nullptr;    ///< [statisticsCount, 6] min x, y, z then max x, y, z of the votes' offsets
  /// [statisticsCount] how much the node's orientation histogram counts, 2^-16 fixed point:
  /// its purity Σ p² over the bins (1 = every sample in one bin).
  const std::uint32_t* orientationWeight = nullptr;
};

/// Fixed-point scale of NodeTotalsView::orientationWeight.
inline constexpr int kOrientationWeightBits = 16;

/// The entry of bin `bin` (forest::voteBinCentre) with count `count`.
HF_HD_INLINE VoteEntry voteEntryOf(const forest::VoteCubeGeometry& cube, int bin, std::uint32_t count) {
  VoteEntry e;
  forest::voteBinCentre(cube, bin, e.ox, e.oy, e.oz);
  e.count = count;
  return e;
}

struct ForestView {
  forest::TreeView trees[kMaxTrees];
  NodeTotalsView totals[kMaxTrees];
  int treeCount = 0;
};

/// Which pixels vote and how deep the trees are descended.
struct VoteParams {
  HoughGeometry grid;
  CellMap cells;  ///< cellMapOf(grid)
  int stride = 1;
  int stridedWidth = 0, stridedHeight = 0;  ///< ceil(width / stride), ceil(height / stride)
  HF_HD_INLINE std::int64_t pixelsPerTree() const { return std::int64_t(stridedWidth) * stridedHeight; }
};

HF_HD_INLINE void atomicAddU64(u64* address, u64 value) {
#if defined(__CUDA_ARCH__)
  atomicAdd(address, value);
#else
  __atomic_fetch_add(address, value, __ATOMIC_RELAXED);
#endif
}

/// How voteElement adds a vote to the grid: atomically (CUDA, or CPU threads sharing
/// one grid) or plainly (a CPU thread's own grid). Integer sums, so the grid is the same.
struct AtomicGridAdd {
  u64* grid;  // [nz, ny, nx]
  HF_HD_INLINE void operator()(std::int64_t cell, u64 weight) const { atomicAddU64(grid + cell, weight); }
};
struct PlainGridAdd {
  u64* grid;  // [nz, ny, nx], written by one thread only
  HF_HD_INLINE void operator()(std::int64_t cell, u64 weight) const { grid[cell] += weight; }
};
/// The same for the second pass's sums (any address).
struct AtomicAdd {
  HF_HD_INLINE void operator()(u64* address, u64 value) const { atomicAddU64(address, value); }
};
struct PlainAdd {
  HF_HD_INLINE void operator()(u64* address, u64 value) const { *address += value; }
};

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

/// Where the vote of entry `e` from point (px, py, pz) lands (metres).
HF_HD_INLINE void votePosition(const VoteEntry& entry, float px, float py, float pz, float& vx, float& vy,
                               float& vz) {
  namespace e = forest::exact;
  vx = e::add(px, entry.ox);
  vy = e::add(py, entry.oy);
  vz = e::add(pz, entry.oz);
}

/// The grid cell (cellIndexOf) of the vote of entry e from point (px, py, pz), or -1.
HF_HD_INLINE std::int32_t voteCell(const CellMap& m, const VoteEntry& e, float px, float py, float pz) {
  float vx, vy, vz;
  votePosition(e, px, py, pz, vx, vy, vz);
  return cellIndexOf(m, vx, vy, vz);
}

/// Adds the votes of statistics s (>= 0) of tree t, reached by pixel (x, y) of depth d,
/// to the grid through `add`.
template <class Add>
HF_HD_INLINE void castVotes(const ForestView& forest, const VoteParams& p, int t, int s, int x, int y, float d,
                            const Add& add) {  // add(cell, weight) into [nz, ny, nx]
  const forest::TreeView& tree = forest.trees[t];
  const float scale = forest::exact::mul(forest.totals[t].voteScale[s], d);
  if (!(scale > 0.0f)) return;
  float px, py, pz;
  pixelPoint(p.grid, x, y, d, px, py, pz);
  const VoteEntry* votes = forest.totals[t].votes;
  const std::uint32_t begin = tree.voteBegin[s], end = tree.voteBegin[s + 1];
  for (std::uint32_t k = begin; k < end; ++k) {
    const VoteEntry e = votes[k];
    const std::int32_t cell = voteCell(p.cells, e, px, py, pz);
    if (cell >= 0) add(cell, fixedVoteWeight(scale, e.count));
  }
}

/// First pass for element i: traverses the tree, records the statistics index reached
/// (-1: no depth or no statistics) and adds its votes to the grid through `add`.
template <class Add>
HF_HD_INLINE void voteElement(const ForestView& forest, const forest::FeatureImagesView& images, const VoteParams& p,
                              std::int64_t i,
                              std::int32_t* reached,  // [trees, stridedHeight, stridedWidth]
                              const Add& add) {       // add(cell, weight) into [nz, ny, nx]
  int t, x, y;
  elementPixel(p, i, t, x, y);
  const float d = images.depthAt(x, y);
  if (!(d > 0.0f)) {
    reached[i] = -1;
    return;
  }
  const WalkNode* nodes = forest.totals[t].walk;
  const int s = nodes[walkTree(nodes, images, x, y, d)].statistics;
  reached[i] = s;
  if (s >= 0) castVotes(forest, p, t, s, x, y, d, add);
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
/// hit the same address at once. `add` adds to the sums: atomically where threads share
/// them (CUDA), plainly into a thread's own (the CPU).
template <class Add>
HF_HD_INLINE void retrieveElement(const ForestView& forest, const forest::FeatureImagesView& images,
                                  const VoteParams& p, std::int64_t i,
                                  const std::int32_t* reached,  // [trees, stridedHeight, stridedWidth]
                                  const RegionKernel* regions, int regionCount,  // [regionCount <= 64]
                                  int classCount, int orientationBins, bool classOrientations,
                                  u64* regionMass,         // [regionCount]
                                  u64* regionClass,        // [regionCount, classCount]
                                  u64* regionOrientation,  // [regionCount, classCount or 1, orientationBins]
                                  const Add& add) {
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
  // Candidates: regions whose bounding sphere meets the box of this node's votes (every
  // vote lies in it: rounding p + offset is monotonic), with a millimetre to spare.
  const float* box = forest.totals[t].voteBox + std::int64_t(s) * 6;
  const float lo[3] = {px + box[0], py + box[1], pz + box[2]}, hi[3] = {px + box[3], py + box[4], pz + box[5]};
  std::uint64_t candidates = 0;
  for (int r = 0; r < regionCount; ++r) {
    const RegionKernel& region = regions[r];
    const float centre[3] = {region.boundX, region.boundY, region.boundZ};
    float distance2 = 0.0f;
    for (int a = 0; a < 3; ++a) {
      const float below = lo[a] - centre[a], above = centre[a] - hi[a];
      const float gap = below > 0.0f ? below : (above > 0.0f ? above : 0.0f);
      distance2 += gap * gap;
    }
    const float limit = region.boundRadius + 1e-3f;
    if (distance2 <= limit * limit) candidates |= std::uint64_t(1) << r;
  }
  if (candidates == 0) return;
  u64 mass[kMaxRegions];
  for (int r = 0; r < regionCount; ++r) mass[r] = 0;
  const std::uint32_t begin = tree.voteBegin[s], end = tree.voteBegin[s + 1];
  const VoteEntry* votes = forest.totals[t].votes;
  for (std::uint32_t k = begin; k < end; ++k) {
    const VoteEntry entry = votes[k];
    float vx, vy, vz;
    votePosition(entry, px, py, pz, vx, vy, vz);
    int ix = 0, iy = 0, iz = 0;
    const bool inGrid = cellOf(p.cells, vx, vy, vz, ix, iy, iz);
    const u64 w = fixedVoteWeight(scale, entry.count);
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
    add(regionMass + r, mass[r]);
    const u64 classTotal = forest.totals[t].classTotal[s];
    if (classTotal > 0)
      for (int c = 0; c < classCount; ++c) {
        const u64 v = mass[r] * u64(tree.classCounts[std::int64_t(s) * classCount + c]) / classTotal;
        if (v) add(regionClass + std::int64_t(r) * classCount + c, v);
      }
    const u64 orientationTotal = forest.totals[t].orientationTotal[s];
    const std::uint32_t ob = tree.orientationBegin[s], oe = tree.orientationBegin[s + 1];
    const std::uint32_t n = oe - ob;
    if (orientationTotal == 0 || n == 0) continue;
    const std::uint32_t first = std::uint32_t(i % std::int64_t(n));
    if (!classOrientations) {
      // The thesis: one histogram per region, each node's weighted by its votes' mass.
      for (std::uint32_t j = 0; j < n; ++j) {
        std::uint32_t k = first + j;
        k = k >= n ? k - n : k;
        const u64 v = mass[r] * u64(tree.orientationCount[ob + k]) / orientationTotal;
        if (v) add(regionOrientation + std::int64_t(r) * orientationBins + tree.orientationBin[ob + k], v);
      }
      continue;
    }
    // One histogram per region and object class: each node's weighted by its votes'
    // mass × its share of that class × its purity, so the nodes of other objects, of the
    // background and of no particular orientation count less.
    if (classTotal == 0) continue;
    const u64 weight = forest.totals[t].orientationWeight[s];
    for (int c = 1; c < classCount; ++c) {
      const u64 classMass = mass[r] * u64(tree.classCounts[std::int64_t(s) * classCount + c]) / classTotal;
      const u64 w = (classMass * weight) >> kOrientationWeightBits;
      if (w == 0) continue;
      u64* histogram = regionOrientation + (std::int64_t(r) * classCount + c) * orientationBins;
      for (std::uint32_t j = 0; j < n; ++j) {
        std::uint32_t k = first + j;
        k = k >= n ? k - n : k;
        const u64 v = w * u64(tree.orientationCount[ob + k]) / orientationTotal;
        if (v) add(histogram + tree.orientationBin[ob + k], v);
      }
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
  const VoteEntry* votes = forest.totals[t].votes;
  for (std::uint32_t k = tree.voteBegin[s]; k < tree.voteBegin[s + 1]; ++k) {
    const VoteEntry entry = votes[k];
    float vx, vy, vz;
    votePosition(entry, px, py, pz, vx, vy, vz);
    int ix, iy, iz;
    if (!cellOf(p.cells, vx, vy, vz, ix, iy, iz)) continue;
    const u64 w = fixedVoteWeight(scale, entry.count);
    const std::int64_t block = (ix / blockSize) + std::int64_t(bx) * ((iy / blockSize) + std::int64_t(by) * (iz / blockSize));
    for (int c = 1; c < classCount; ++c) {
      const u64 v = w * u64(tree.classCounts[std::int64_t(s) * classCount + c]) / classTotal;
      if (v) atomicAddU64(blockClass + block * classCount + c, v);
    }
  }
}

}  // namespace hf::detect::kernels
