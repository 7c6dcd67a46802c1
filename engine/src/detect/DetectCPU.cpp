#include <omp.h>

#include <algorithm>
#include <cstring>
#include <vector>

#include "detect/DetectBackends.h"
#include "detect/DetectImpl.h"
#include "detect/HoughReduceImpl.h"
#include "detect/WalkSimd.h"

namespace hf::detect::detail {

namespace {

/// Up to this many threads vote into grids of their own, with plain adds instead of a
/// locked add per vote; beyond it the memory of one grid per thread (32 MB each at the
/// default size) outweighs that, and they share one grid with atomics.
constexpr int kMaxPrivateGrids = 4;

/// Elements per scheduling chunk of the second pass: two image rows.
constexpr std::int64_t kVoteChunk = 1280;
/// The voting pass's work items: tiles of this many (strided) pixels.
constexpr int kTileWidth = 32, kTileHeight = 16;

/// Votes whose cells one pass computes before adding them.
constexpr int kCellBatch = 64;

/// kernels::castVotes in two loops: the cells of a batch of votes first (branch-free,
/// so the compiler vectorises its divisions), then the additions.
void castVotesCpu(const kernels::ForestView& forest, const kernels::VoteParams& p, int t, int s, int x, int y, float d,
                  const kernels::PlainGridAdd& add) {
  const forest::TreeView& tree = forest.trees[t];
  const float scale = forest::exact::mul(forest.totals[t].voteScale[s], d);
  if (!(scale > 0.0f)) return;
  float px, py, pz;
  kernels::pixelPoint(p.grid, x, y, d, px, py, pz);
  const kernels::VoteEntry* votes = forest.totals[t].votes + tree.voteBegin[s];
  const int n = int(tree.voteBegin[s + 1] - tree.voteBegin[s]);
  const CellMap cells = p.cells;
  std::int32_t cell[kCellBatch];
  for (int base = 0; base < n; base += kCellBatch) {
    const int m = std::min(kCellBatch, n - base);
    for (int k = 0; k < m; ++k) cell[k] = kernels::voteCell(cells, votes[base + k], px, py, pz);
    for (int k = 0; k < m; ++k)
      if (cell[k] >= 0) add(cell[k], kernels::fixedVoteWeight(scale, votes[base + k].count));
  }
}

/// Pixels one thread walks down a tree together (the SIMD walk's width).
constexpr int kLanes = kSimdLanes;

/// kernels::voteElement for the `count` (<= kLanes) pixels (xs .. xs+count-1, ys) of the
/// strided image in tree t: their walks down the tree run side by side (one walk is a
/// chain of dependent loads and divisions, so a core runs several at once far faster
/// than one after the other), in AVX2 or in lock step in scalar code (a finished walk
/// stays on its node until the longest one ends). Same per-element maths, so the same
/// nodes and votes.
void voteLanes(const kernels::ForestView& forest, const forest::FeatureImagesView& images, const kernels::VoteParams& p,
               int t, int xs, int ys, int count, bool simd, std::int32_t* reached, const kernels::PlainGridAdd& add) {
  const kernels::WalkNode* nodes = forest.totals[t].walk;
  const int y = ys * p.stride;
  int x[kLanes], node[kLanes];
  float d[kLanes];
  for (int l = 0; l < kLanes; ++l) {
    // Lanes past `count` repeat the last pixel (walked, never recorded).
    x[l] = (xs + std::min(l, count - 1)) * p.stride;
    d[l] = images.depthAt(x[l], y);
    node[l] = 0;
  }
  if (simd) {
    walkLanesSimd(nodes, images, x, y, d, node);
  } else {
    float inv[kLanes];
    for (int l = 0; l < kLanes; ++l) inv[l] = forest::exact::div(1.0f, d[l] > 0.0f ? d[l] : 1.0f);
    bool walking = true;
    while (walking) {
      walking = false;
      for (int l = 0; l < kLanes; ++l) {
        if (!(d[l] > 0.0f)) continue;
        node[l] = kernels::walkStep(nodes, images, x[l], y, inv[l], node[l]);
        walking |= nodes[node[l]].left >= 0;
      }
    }
  }
  const std::int64_t first = std::int64_t(t) * p.pixelsPerTree() + std::int64_t(ys) * p.stridedWidth + xs;
  for (int l = 0; l < count; ++l) {
    if (!(d[l] > 0.0f)) {
      reached[first + l] = -1;
      continue;
    }
    const int s = nodes[node[l]].statistics;
    reached[first + l] = s;
    if (s >= 0) castVotesCpu(forest, p, t, s, x[l], y, d[l], add);
  }
}

}  // namespace

void voteCpu(const kernels::ForestView& forest, const forest::FeatureImagesView& images, const kernels::VoteParams& p,
             std::int32_t* reached, u64* grid, CpuVoteScratch& scratch) {
  const std::int64_t cells = p.grid.cellCount();
  const int threads = omp_get_max_threads();
  if (threads > kMaxPrivateGrids) {
    std::memset(grid, 0, std::size_t(cells) * sizeof(u64));
    voteImpl<Backend::Cpu>(forest, images, p, reached, grid);
    return;
  }
  if (int(scratch.grids.size()) < threads - 1) scratch.grids.resize(std::size_t(threads - 1));
  for (std::vector<u64>& own : scratch.grids)
    if (std::int64_t(own.size()) != cells) own.assign(std::size_t(cells), 0);
#pragma omp parallel num_threads(threads)
  {
    const int t = omp_get_thread_num(), team = omp_get_num_threads();
    // Thread 0 votes into the result grid, the others into their own (all zero on entry).
#pragma omp for schedule(static)
    for (std::int64_t c = 0; c < cells; ++c) grid[c] = 0;
    const kernels::PlainGridAdd add{t == 0 ? grid : scratch.grids[std::size_t(t - 1)].data()};
    // Work items are image tiles, each through every tree: the feature regions of a
    // tile's pixels and the cells of their votes stay within a few megabytes at most
    // (whole image rows would sweep the planes and the grid), so they are mostly read
    // from the core's caches. Dynamic: on a loaded machine a descheduled thread would
    // hold up a static half.
    const int tilesX = (p.stridedWidth + kTileWidth - 1) / kTileWidth;
    const int tilesY = (p.stridedHeight + kTileHeight - 1) / kTileHeight;
#pragma omp for schedule(dynamic, 1)
    for (int tile = 0; tile < tilesX * tilesY; ++tile) {
      const int x0 = (tile % tilesX) * kTileWidth, y0 = (tile / tilesX) * kTileHeight;
      const int x1 = std::min(p.stridedWidth, x0 + kTileWidth), y1 = std::min(p.stridedHeight, y0 + kTileHeight);
      for (int tree = 0; tree < forest.treeCount; ++tree)
        for (int y = y0; y < y1; ++y)
          for (int x = x0; x < x1; x += kLanes)
            voteLanes(forest, images, p, tree, x, y, std::min(kLanes, x1 - x), scratch.simd, reached, add);
    }
    // Sum the own grids into the result and leave them zero for the next frame.
#pragma omp for schedule(static)
    for (std::int64_t c = 0; c < cells; ++c) {
      u64 sum = grid[c];
      for (int k = 0; k + 1 < team; ++k) {
        u64& own = scratch.grids[std::size_t(k)][std::size_t(c)];
        sum += own;
        own = 0;
      }
      grid[c] = sum;
    }
  }
}

void retrieveCpu(const kernels::ForestView& forest, const forest::FeatureImagesView& images,
                 const kernels::VoteParams& p, const std::int32_t* reached, const kernels::RegionKernel* regions,
                 int regionCount, int classCount, int orientationBins, bool classOrientations, u64* regionMass,
                 u64* regionClass, u64* regionOrientation) {
  // Each thread sums into its own copy (a locked add per histogram entry cost more than
  // the rest of the pass), then the copies are added up: integers, so in any order.
  const std::int64_t n = p.pixelsPerTree() * forest.treeCount;
  const std::size_t R = std::size_t(regionCount), classValues = R * std::size_t(classCount),
                    orientationValues =
                        R * std::size_t(classOrientations ? classCount : 1) * std::size_t(orientationBins);
#pragma omp parallel
  {
    std::vector<u64> own(R + classValues + orientationValues, 0);
    u64* const mass = own.data();
    u64* const classes = mass + R;
    u64* const orientations = classes + classValues;
#pragma omp for schedule(dynamic, 1) nowait
    for (std::int64_t begin = 0; begin < n; begin += kVoteChunk) {
      const std::int64_t end = std::min(n, begin + kVoteChunk);
      for (std::int64_t i = begin; i < end; ++i)
        kernels::retrieveElement(forest, images, p, i, reached, regions, regionCount, classCount, orientationBins,
                                 classOrientations, mass,
                                 classes, orientations, kernels::PlainAdd{});
    }
#pragma omp critical(hf_detect_retrieve)
    {
      for (std::size_t k = 0; k < R; ++k) regionMass[k] += mass[k];
      for (std::size_t k = 0; k < classValues; ++k) regionClass[k] += classes[k];
      for (std::size_t k = 0; k < orientationValues; ++k) regionOrientation[k] += orientations[k];
    }
  }
}

void blockClassesCpu(const kernels::ForestView& forest, const forest::FeatureImagesView& images,
                     const kernels::VoteParams& p, const std::int32_t* reached, int blockSize, int bx, int by,
                     int classCount, u64* blockClass) {
  blockClassesImpl<Backend::Cpu>(forest, images, p, reached, blockSize, bx, by, classCount, blockClass);
}

void summedAreaCpu(const u64* grid, const HoughGeometry& g, u64* sat) {
  // The corners' dependencies run along y and z within one column X, and along x only
  // through the row prefix: so threads take column ranges (X in (xa, xb]) and walk all
  // rows in order, each first summing the part of the row before its range.
  const int chunks = std::max(1, std::min(omp_get_max_threads(), g.nx / 16));
#pragma omp parallel for schedule(static, 1) num_threads(chunks)
  for (int chunk = 0; chunk < chunks; ++chunk) {
    const int xa = int(std::int64_t(g.nx) * chunk / chunks), xb = int(std::int64_t(g.nx) * (chunk + 1) / chunks);
    for (int iz = 0; iz < g.nz; ++iz)
      for (int iy = 0; iy < g.ny; ++iy) {
        const u64* line = grid + cellIndex(g, 0, iy, iz);
        u64 row[kernels::kSatChannels] = {0, 0, 0, 0};
        for (int ix = 0; ix < xa; ++ix) {
          if (line[ix] == 0) continue;
          u64 v[kernels::kSatChannels];
          kernels::cellChannels(line[ix], ix, iy, iz, v);
          for (int c = 0; c < kernels::kSatChannels; ++c) row[c] += v[c];
        }
        for (int ix = xa; ix < xb; ++ix) {
          u64 v[kernels::kSatChannels];
          kernels::cellChannels(line[ix], ix, iy, iz, v);
          for (int c = 0; c < kernels::kSatChannels; ++c) row[c] += v[c];
          kernels::satCorner(sat, g, ix + 1, iy + 1, iz + 1, row);
        }
      }
  }
}

void meanShiftCpu(const u64* sat, const HoughGeometry& g, int spacing, int radius, int maxIterations, int starts,
                  kernels::MeanShiftResult* out) {
  // Dynamic schedule: most starts stop at once, a few climb for many iterations.
#pragma omp parallel for schedule(dynamic, 64)
  for (int k = 0; k < starts; ++k) kernels::meanShiftStart(sat, g, spacing, radius, maxIterations, k, out[k]);
}

void walkAtDepthCpu(const kernels::WalkNode* full, const std::int32_t* nodeDepth, std::int64_t nodeCount, int maxDepth,
                    kernels::WalkNode* walk) {
  walkAtDepthImpl<Backend::Cpu>(full, nodeDepth, nodeCount, maxDepth, walk);
}

void projectionCpu(const u64* grid, const HoughGeometry& g, bool alongZ, double scale, float* out) {
  projectionImpl<Backend::Cpu>(grid, g, alongZ, scale, out);
}

void rowCountsCpu(const u64* grid, const HoughGeometry& g, double scale, float threshold, std::int32_t* counts) {
  rowCountsImpl<Backend::Cpu>(grid, g, scale, threshold, counts);
}

void compactCpu(const u64* grid, const HoughGeometry& g, double scale, float threshold, const std::int64_t* rowStart,
                std::int64_t capacity, kernels::CellValue* out) {
  compactImpl<Backend::Cpu>(grid, g, scale, threshold, rowStart, capacity, out);
}

}  // namespace hf::detect::detail
