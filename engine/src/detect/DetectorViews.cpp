// The views of a Detector's last frame: the Hough space, its projections and strongest
// cells (reduced where the grid lies), and the evaluation grid of §7.1.

#include <algorithm>
#include <cmath>
#include <vector>

#include "detect/DetectorState.h"
#include "hf/core/DeviceGuard.h"
#include "hf/eval/ConfusionMatrix.h"

namespace hf::detect {

using detail::ensureAtLeast;
using detail::ensureSize;
#if !HF_HAVE_CUDA
using detail::noCuda;
#endif

HoughSpace Detector::houghSpace() const {
  const State& s = *state_;
  HF_REQUIRE(s.hasFrame, "detector: houghSpace() needs a frame; call detect() first");
  const DeviceGuard guard(device_);
  HoughSpace space;
  space.geometry = s.params.grid;
  space.totalVotes = double(s.total) * kFixedToVotes;
  const std::vector<u64> grid = s.gridToHost(device_);
  space.mass.resize(grid.size());
  const double scale = s.total > 0 ? 1.0 / double(s.total) : 0.0;
  for (std::size_t i = 0; i < grid.size(); ++i) space.mass[i] = float(double(grid[i]) * scale);
  return space;
}

HoughProjection Detector::houghProjection(HoughView view) const {
  State& s = *state_;  // its scratch buffers only
  HF_REQUIRE(s.hasFrame, "detector: houghProjection() needs a frame; call detect() first");
  const DeviceGuard guard(device_);
  const HoughGeometry& g = s.params.grid;
  const bool alongZ = view == HoughView::AlongZ;
  HoughProjection projection;
  projection.view = view;
  projection.geometry = g;
  projection.width = g.nx;
  projection.height = alongZ ? g.ny : g.nz;
  projection.totalVotes = double(s.total) * kFixedToVotes;
  projection.mass.assign(std::size_t(projection.width) * std::size_t(projection.height), 0.0f);
  const double scale = s.total > 0 ? 1.0 / double(s.total) : 0.0;
  if (device_.isCpu()) {
    detail::projectionCpu(s.grid.data(), g, alongZ, scale, projection.mass.data());
  } else {
#if HF_HAVE_CUDA
    ensureAtLeast(s.deviceProjection, projection.mass.size(), device_);
    detail::projectionCuda(s.deviceGrid.data(), g, alongZ, scale, s.deviceProjection.data());
    hf::detail::cudaCopyToHost(projection.mass.data(), s.deviceProjection.data(), projection.mass.size() * sizeof(float));
#else
    noCuda(device_);
#endif
  }
  return projection;
}

std::vector<HoughCell> Detector::houghCellsAbove(float threshold, std::size_t maxCells, std::int64_t* cellsAbove) const {
  State& s = *state_;  // its scratch buffers only
  HF_REQUIRE(s.hasFrame, "detector: houghCellsAbove() needs a frame; call detect() first");
  HF_REQUIRE(std::isfinite(threshold) && threshold >= 0.0f,
             "detector: the cell threshold is a normalised mass >= 0, got " + std::to_string(threshold));
  const DeviceGuard guard(device_);
  const HoughGeometry& g = s.params.grid;
  const std::size_t rows = std::size_t(g.ny) * std::size_t(g.nz);
  const double scale = s.total > 0 ? 1.0 / double(s.total) : 0.0;
  // Count per grid row, place each row's cells by the prefix sums of the counts, then
  // write them: in index order on both backends, whatever the thread count.
  std::vector<std::int32_t> counts(rows, 0);
  std::vector<std::int64_t> starts(rows, 0);
  std::vector<kernels::CellValue> values;
  const auto prefix = [&] {
    std::int64_t sum = 0;
    for (std::size_t r = 0; r < rows; ++r) {
      starts[r] = sum;
      sum += counts[r];
    }
    if (cellsAbove) *cellsAbove = sum;
    values.resize(std::min<std::size_t>(std::size_t(sum), maxCells));
  };
  if (device_.isCpu()) {
    detail::rowCountsCpu(s.grid.data(), g, scale, threshold, counts.data());
    prefix();
    if (!values.empty())
      detail::compactCpu(s.grid.data(), g, scale, threshold, starts.data(), std::int64_t(values.size()), values.data());
  } else {
#if HF_HAVE_CUDA
    ensureSize(s.deviceRowCounts, rows, device_);
    detail::rowCountsCuda(s.deviceGrid.data(), g, scale, threshold, s.deviceRowCounts.data());
    s.deviceRowCounts.download(counts.data(), rows);
    prefix();
    if (!values.empty()) {
      ensureSize(s.deviceRowStarts, rows, device_);
      s.deviceRowStarts.upload(starts);
      ensureAtLeast(s.deviceCells, values.size(), device_);
      detail::compactCuda(s.deviceGrid.data(), g, scale, threshold, s.deviceRowStarts.data(),
                          std::int64_t(values.size()), s.deviceCells.data());
      hf::detail::cudaCopyToHost(values.data(), s.deviceCells.data(), values.size() * sizeof(kernels::CellValue));
    }
#else
    noCuda(device_);
#endif
  }
  std::vector<HoughCell> cells;
  cells.reserve(values.size());
  for (const kernels::CellValue& v : values) {
    HoughCell cell;
    cell.ix = int(v.index % g.nx);
    cell.iy = int((v.index / g.nx) % g.ny);
    cell.iz = int(v.index / (std::int64_t(g.nx) * g.ny));
    cell.mass = kernels::normalisedMass(v.value, scale);
    cell.centre = metricPoint(g, cell.ix + 0.5, cell.iy + 0.5, cell.iz + 0.5);
    cells.push_back(cell);
  }
  return cells;
}

std::vector<EvaluationBlock> Detector::evaluationBlocks(int blockSize) {
  State& s = *state_;
  HF_REQUIRE(s.hasFrame, "detector: evaluationBlocks() needs a frame; call detect() first");
  HF_REQUIRE(blockSize >= 1, "detector: the evaluation block size must be >= 1");
  const DeviceGuard guard(device_);
  const HoughGeometry& g = s.params.grid;
  const int bx = (g.nx + blockSize - 1) / blockSize, by = (g.ny + blockSize - 1) / blockSize,
            bz = (g.nz + blockSize - 1) / blockSize;
  const std::size_t blocks = std::size_t(bx) * by * bz;
  const int C = s.classCount;
  std::vector<u64> blockClass(blocks * C, 0);
  if (device_.isCpu()) {
    detail::blockClassesCpu(s.hostForest, s.images, s.params, s.reached.data(), blockSize, bx, by, C,
                            blockClass.data());
  } else {
#if HF_HAVE_CUDA
    ensureSize(s.deviceBlockClass, blocks * C, device_);
    s.deviceBlockClass.zero();
    detail::blockClassesCuda(s.deviceForest, s.images, s.params, s.deviceReached.data(), blockSize, bx, by,
                             C, s.deviceBlockClass.data());
    blockClass = s.deviceBlockClass.toHost();
#else
    noCuda(device_);
#endif
  }
  const std::vector<u64> grid = s.gridToHost(device_);
  std::vector<double> m(blocks, 0.0), mx(blocks, 0.0), my(blocks, 0.0), mz(blocks, 0.0);
  for (int iz = 0; iz < g.nz; ++iz)
    for (int iy = 0; iy < g.ny; ++iy) {
      const u64* line = grid.data() + cellIndex(g, 0, iy, iz);
      const std::size_t rowBlock = std::size_t(bx) * (std::size_t(iy / blockSize) + std::size_t(by) * (iz / blockSize));
      for (int ix = 0; ix < g.nx; ++ix) {
        if (line[ix] == 0) continue;
        const double w = double(line[ix]);
        const std::size_t b = rowBlock + std::size_t(ix / blockSize);
        m[b] += w;
        mx[b] += w * (ix + 0.5);
        my[b] += w * (iy + 0.5);
        mz[b] += w * (iz + 0.5);
      }
    }
  std::vector<EvaluationBlock> out;
  for (std::size_t b = 0; b < blocks; ++b) {
    if (m[b] <= 0.0) continue;
    EvaluationBlock block;
    block.centre = metricPoint(g, mx[b] / m[b], my[b] / m[b], mz[b] / m[b]);
    block.mass = float(m[b] / double(s.total));
    std::vector<double> scores(static_cast<std::size_t>(C));
    for (int c = 0; c < C; ++c) scores[std::size_t(c)] = double(blockClass[b * C + c]);
    block.classId = eval::argmaxObjectClass(scores);
    out.push_back(block);
  }
  return out;
}

}  // namespace hf::detect
