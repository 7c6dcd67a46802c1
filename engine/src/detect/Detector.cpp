#include "hf/detect/Detector.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <optional>
#include <sstream>
#include <type_traits>
#include <unordered_map>

#include "detect/DetectBackends.h"
#include "detect/DetectorState.h"
#include "detect/ForestTables.h"
#include "detect/OrientationEstimate.h"
#include "detect/WalkSimd.h"
#include "forest/FeatureImagesBackends.h"
#include "hf/Config.h"
#include "hf/core/DeviceBuffer.h"
#include "hf/core/DeviceGuard.h"
#include "hf/core/Error.h"
#include "hf/eval/ConfusionMatrix.h"
#include "hf/forest/FeatureImages.h"
#include "hf/io/DatasetReader.h"
#include "hf/io/ObjectAnnotationJson.h"

namespace hf::detect {

using detail::colourScaleOf;
using detail::ensureSize;
using detail::ensureZeroedOnce;
#if !HF_HAVE_CUDA
using detail::noCuda;
#endif

namespace {

std::string treeName(const forest::Tree& tree) { return "tree-" + std::to_string(tree.index); }

// Names the first training parameter in which two trees differ.
std::string parameterDifference(const forest::TrainingParameters& a, const forest::TrainingParameters& b) {
  std::ostringstream s;
#define HF_DIFF(field)                                                          \
  if (!(a.field == b.field)) {                                                  \
    s << #field << " " << a.field << " vs " << b.field;                         \
    return s.str();                                                             \
  }
  HF_DIFF(maxDepth)
  HF_DIFF(useCIELab)
  HF_DIFF(useDepthFilling)
  HF_DIFF(trainAllDepths)
  HF_DIFF(featureCount)
  HF_DIFF(numThresholds)
  HF_DIFF(samplesPerImage)
  HF_DIFF(minSampleCount)
  HF_DIFF(boxRadius)
  HF_DIFF(regionSize)
  HF_DIFF(maxTrainingSamples)
  HF_DIFF(percentageUsageOfDispersion)
  HF_DIFF(voteCube.bins)
  HF_DIFF(voteCube.size)
  HF_DIFF(orientation.bins)
#undef HF_DIFF
  return {};
}

kernels::RegionKernel regionKernelOf(const HoughRegion& region, const HoughGeometry& g) {
  kernels::RegionKernel k;
  if (region.kind == HoughRegion::Kind::Sphere) {
    HF_REQUIRE(region.radius > 0.0f && std::isfinite(region.radius) && region.centre.allFinite(),
               "second pass: a sphere region needs a finite centre and a positive radius");
    k.kind = 1;
    k.x = k.boundX = region.centre.x();
    k.y = k.boundY = region.centre.y();
    k.z = k.boundZ = region.centre.z();
    k.radius2 = region.radius * region.radius;
    k.boundRadius = region.radius;
    return k;
  }
  HF_REQUIRE(region.radiusCells >= 0, "second pass: a cube region needs a radius >= 0 cells");
  k.kind = 0;
  k.cx = region.cell[0];
  k.cy = region.cell[1];
  k.cz = region.cell[2];
  k.r = region.radiusCells;
  const Eigen::Vector3f centre = metricPoint(g, k.cx + 0.5, k.cy + 0.5, k.cz + 0.5);
  k.boundX = centre.x();
  k.boundY = centre.y();
  k.boundZ = centre.z();
  float bound = 0.0f;
  for (int corner = 0; corner < 8; ++corner) {
    const double fx = (corner & 1) ? k.cx + k.r + 1 : k.cx - k.r;
    const double fy = (corner & 2) ? k.cy + k.r + 1 : k.cy - k.r;
    const double fz = std::max((corner & 4) ? k.cz + k.r + 1 : k.cz - k.r, 0);
    bound = std::max(bound, (metricPoint(g, fx, fy, fz) - centre).norm());
  }
  k.boundRadius = bound * 1.001f + 1e-4f;
  return k;
}

}  // namespace

namespace {

/// The options' own limits (those that need no trees); throws hf::Error naming the field.
void checkOwnOptions(const DetectorOptions& o) {
  HF_REQUIRE(o.stride >= 1, "detector: the stride must be >= 1, got " + std::to_string(o.stride));
  HF_REQUIRE(o.depth >= 0, "detector: the depth must be >= 1 (or 0 for the leaves), got " + std::to_string(o.depth));
  const HoughGeometry& g = o.grid;
  HF_REQUIRE(g.nx > 0 && g.ny > 0 && g.nz > 0 && g.zNear > 0.0f && g.zStep > 0.0f,
             "detector: the Hough grid needs positive cell counts, near plane and step");
  HF_REQUIRE(g.cellCount() < (std::int64_t(1) << 31),
             "detector: the Hough grid has " + std::to_string(g.cellCount()) +
                 " cells; at most 2^31 - 1 are supported");
  const MeanShiftOptions& ms = o.meanShift;
  HF_REQUIRE(ms.windowRadius >= 0 && ms.startSpacing >= 1 && ms.maxIterations >= 0 && ms.mergeDistance >= 0.0f &&
                 ms.maxDetections >= 0,
             "detector: bad mean-shift options (radius >= 0, spacing >= 1, iterations >= 0, merge distance >= 0)");
  HF_REQUIRE(std::isfinite(ms.threshold) && ms.threshold >= 0.0f && ms.threshold <= 1.0f,
             "detector: the threshold is a normalised vote mass in [0, 1], got " + std::to_string(ms.threshold));
  HF_REQUIRE(o.orientationKernelDegrees > 0.0f && o.orientationKernelDegrees <= 180.0f,
             "detector: the orientation kernel must be in (0, 180] degrees");
  HF_REQUIRE(ms.maxDetections <= kernels::kMaxRegions,
             "detector: at most " + std::to_string(kernels::kMaxRegions) + " detections per frame");
}

/// Allocates the grid and its summed-area table for `g` (zeroing the table's border
/// corners, which the kernels never write).
template <class GridBuffer, class SatBuffer>
void allocateGrid(GridBuffer& grid, SatBuffer& sat, const HoughGeometry& g, const Device& device) {
  const std::size_t satValues = std::size_t(kernels::satCornerCount(g)) * kernels::kSatChannels;
  if constexpr (std::is_same_v<GridBuffer, std::vector<u64>>) {
    (void)device;
    grid.assign(std::size_t(g.cellCount()), 0);
    sat.assign(satValues, 0);
  } else {
    grid = GridBuffer(std::size_t(g.cellCount()), device);
    sat = SatBuffer(satValues, device);
    sat.zero();
  }
}

bool sameCells(const HoughGeometry& a, const HoughGeometry& b) { return a.nx == b.nx && a.ny == b.ny && a.nz == b.nz; }

}  // namespace

Detector::Detector(std::vector<forest::Tree> trees, DetectorOptions options, Device device)
    : options_(std::move(options)), device_(device), state_(std::make_unique<State>()) {
  HF_REQUIRE(!trees.empty(), "detector: no trees given");
  HF_REQUIRE(int(trees.size()) <= kernels::kMaxTrees, "detector: " + std::to_string(trees.size()) +
                                                          " trees given; at most " +
                                                          std::to_string(kernels::kMaxTrees) + " are supported");
  checkOwnOptions(options_);
  const forest::Tree& first = trees.front();
  int deepest = 0;
  for (const forest::Tree& tree : trees) {
    tree.validate(treeName(tree));
    if (!(tree.parameters == first.parameters)) {
      std::string difference = parameterDifference(first.parameters, tree.parameters);
      throw Error("detector: " + treeName(tree) + " was trained with other parameters than " + treeName(first) +
                  (difference.empty() ? std::string() : " (" + difference + ")") +
                  "; use trees of one forest");
    }
    HF_REQUIRE(tree.classCount == first.classCount,
               "detector: " + treeName(tree) + " has " + std::to_string(tree.classCount) + " classes, " +
                   treeName(first) + " " + std::to_string(first.classCount));
    HF_REQUIRE(tree.nodeCount() > 0, "detector: " + treeName(tree) + " has no nodes");
    deepest = std::max(deepest, tree.depth());
  }
  State& s = *state_;
  s.deepest = deepest;
  s.trees = std::move(trees);
  checkOptions(options_);
  const forest::TrainingParameters& p = s.trees.front().parameters;
  s.voteScratch.simd = detail::cpuHasSimdWalk();
  s.depth = resolvedDepth(options_);
  s.classCount = s.trees.front().classCount;
  s.orientationBins = p.orientation.bins * p.orientation.bins * p.orientation.bins;
  s.featureOptions.useCIELab = p.useCIELab;
  s.featureOptions.fillDepth = p.useDepthFilling;
  s.hostForest.treeCount = int(s.trees.size());
  for (const forest::Tree& tree : s.trees) s.totals.push_back(forestTablesOf(tree, s.depth));
  for (std::size_t t = 0; t < s.trees.size(); ++t) {
    s.hostForest.trees[t] = s.trees[t].view();
    s.hostForest.totals[t] = s.totals[t].view();
  }
  const DeviceGuard guard(device_);
  if (device_.isCuda()) {
#if HF_HAVE_CUDA
    s.deviceForest.treeCount = s.hostForest.treeCount;
    for (std::size_t t = 0; t < s.trees.size(); ++t) {
      s.deviceTrees.push_back(forest::DeviceTree::upload(s.trees[t], device_));
      s.deviceTables.push_back(DeviceForestTables::upload(s.totals[t], device_));
      s.deviceForest.trees[t] = s.deviceTrees.back().view();
      s.deviceForest.totals[t] = s.deviceTables.back().view();
    }
    s.deviceLinear = DeviceBuffer<float>(256, device_);
    s.deviceLinear.upload(forest::detail::srgbLinearTable(), 256);
#else
    noCuda(device_);
#endif
  }
  ++s.treeUploads;
  // The grid and its summed-area table depend on the options only: allocate (and zero
  // the table's border corners) now rather than in the first frame.
  if (device_.isCpu()) {
    allocateGrid(s.grid, s.sat, options_.grid, device_);
  } else {
#if HF_HAVE_CUDA
    allocateGrid(s.deviceGrid, s.deviceSat, options_.grid, device_);
    // Each thread has its own default stream: finish this thread's work, so that the
    // next call may come from another thread.
    synchronize(device_);
#endif
  }
}

Detector::~Detector() {
  // Device buffers are freed on their device, and the caller's current device is kept.
  const DeviceGuard guard(device_, std::nothrow);
  state_.reset();
}

Detector::Detector(Detector&& other) noexcept
    : options_(std::move(other.options_)), device_(other.device_), state_(std::move(other.state_)) {}

Detector& Detector::operator=(Detector&& other) noexcept {
  if (this != &other) {
    {
      const DeviceGuard guard(device_, std::nothrow);
      state_.reset();
    }
    options_ = std::move(other.options_);
    device_ = other.device_;
    state_ = std::move(other.state_);
  }
  return *this;
}

int Detector::resolvedDepth(const DetectorOptions& options) const {
  return options.depth > 0 ? options.depth : state_->deepest;
}

void Detector::checkOptions(const DetectorOptions& options) const {
  checkOwnOptions(options);
  const State& s = *state_;
  const forest::TrainingParameters& p = s.trees.front().parameters;
  if (options.depth > 0) {
    HF_REQUIRE(options.depth <= p.maxDepth, "detector: depth " + std::to_string(options.depth) +
                                                " is beyond the trained depth " + std::to_string(p.maxDepth));
    if (options.depth < s.deepest && !p.trainAllDepths)
      throw Error("detector: depth " + std::to_string(options.depth) + " is above the leaves (trees reach depth " +
                  std::to_string(s.deepest) +
                  "); only trees trained with statistics at all depths (trainAllDepths) can stop early");
  }
}

void Detector::setOptions(const DetectorOptions& options) {
  checkOptions(options);
  State& s = *state_;
  const DeviceGuard guard(device_);
  const int depth = resolvedDepth(options);
  if (depth != s.depth) {
    // Only the walk nodes depend on the depth; the trees and their vote, class and
    // orientation tables stay where they are (on the device for CUDA).
    for (ForestTables& tables : s.totals) setWalkDepth(tables, depth);
    for (DeviceForestTables& tables : s.deviceTables) setWalkDepth(tables, depth);
    s.depth = depth;
  }
  if (!sameCells(options.grid, options_.grid)) {
    // New cell counts: new buffers, and the last frame's votes are gone with the old ones.
    if (device_.isCpu()) {
      allocateGrid(s.grid, s.sat, options.grid, device_);
    } else {
#if HF_HAVE_CUDA
      allocateGrid(s.deviceGrid, s.deviceSat, options.grid, device_);
#endif
    }
    s.hasFrame = false;
  }
  synchronize(device_);  // as in the constructor: the next call may come from another thread
  options_ = options;
}

std::int64_t Detector::treeUploads() const { return state_->treeUploads; }

int Detector::classCount() const { return state_->classCount; }
int Detector::depth() const { return state_->depth; }
const std::vector<forest::Tree>& Detector::trees() const { return state_->trees; }

FrameDetections Detector::detect(const Image<Rgb8>& color, const Image<float>& depth, const Intrinsics& camera,
                                 StageTimings* timings) {
  State& s = *state_;
  const DeviceGuard guard(device_);
  HF_REQUIRE(!depth.empty() && depth.sameSize(color),
             "detector: colour (" + std::to_string(color.width()) + "x" + std::to_string(color.height()) +
                 ") and depth (" + std::to_string(depth.width()) + "x" + std::to_string(depth.height()) +
                 ") must be non-empty and of one size");
  HF_REQUIRE(depth.sameSize(camera.width, camera.height),
             "detector: the frame is " + std::to_string(depth.width()) + "x" + std::to_string(depth.height()) +
                 " but the camera " + std::to_string(camera.width) + "x" + std::to_string(camera.height));
  kernels::VoteParams& p = s.params;
  p.grid = options_.grid;
  p.grid.fx = camera.fx;
  p.grid.fy = camera.fy;
  p.grid.cx = camera.cx;
  p.grid.cy = camera.cy;
  p.grid.width = camera.width;
  p.grid.height = camera.height;
  p.cells = cellMapOf(p.grid);
  p.stride = options_.stride;
  p.stridedWidth = (camera.width + p.stride - 1) / p.stride;
  p.stridedHeight = (camera.height + p.stride - 1) / p.stride;
  const std::size_t elements = std::size_t(p.pixelsPerTree()) * s.trees.size();
  const std::size_t cells = std::size_t(p.grid.cellCount());
  const MeanShiftOptions& ms = options_.meanShift;
  const int starts = kernels::startCount(p.grid, ms.startSpacing);
  const std::size_t satValues = std::size_t(kernels::satCornerCount(p.grid)) * kernels::kSatChannels;
  std::vector<kernels::MeanShiftResult> shifted(static_cast<std::size_t>(starts));

  FrameDetections result;
  for (int y = 0; y < depth.height(); y += p.stride)
    for (int x = 0; x < depth.width(); x += p.stride)
      if (depth(x, y) > 0.0f) ++result.validPixels;

  const int w = camera.width, h = camera.height;
  const std::size_t planeValues = std::size_t(w + 1) * std::size_t(h + 1) * forest::kFeaturePlaneCount;
  [[maybe_unused]] const bool sync = timings != nullptr;
  std::optional<ScopedTimer> timer;
  if (device_.isCpu()) {
    {
      ScopedTimer stage(timings, "preprocessing");
      // One word more than the planes: the SIMD walk reads 64 bits at the last corner's plane 4.
      s.hostPlanes.resize(planeValues + 1);
      s.hostDepth.resize(std::size_t(w) * std::size_t(h));
      forest::detail::featurePlanesCpu(color.data(), depth.data(), s.hostDepth.data(), s.hostPlanes.data(),
                                       forest::detail::srgbLinearTable(), w, h, s.featureOptions.useCIELab,
                                       s.featureOptions.fillDepth);
      s.images = {s.hostPlanes.data(), s.hostDepth.data(), w, h, colourScaleOf(s.featureOptions),
                  forest::PlaneLayout::interleaved()};
    }
    {
      ScopedTimer stage(timings, "voting");
      s.reached.resize(elements);
      s.grid.resize(cells);
      detail::voteCpu(s.hostForest, s.images, p, s.reached.data(), s.grid.data(), s.voteScratch);
    }
    timer.emplace(timings, "mean shift");
    ensureZeroedOnce(s.sat, satValues, device_);
    detail::summedAreaCpu(s.grid.data(), p.grid, s.sat.data());
    s.total = kernels::gridTotal(s.sat.data(), p.grid);
    detail::meanShiftCpu(s.sat.data(), p.grid, ms.startSpacing, ms.windowRadius, ms.maxIterations, starts,
                         shifted.data());
  } else {
#if HF_HAVE_CUDA
    // Every stage is queued on the default stream; the host waits only for the mean-shift
    // results (and after each stage when timing it).
    {
      ScopedTimer stage(timings, "upload");
      ensureSize(s.deviceColor, std::size_t(color.pixelCount()), device_);
      ensureSize(s.deviceDepth, std::size_t(depth.pixelCount()), device_);
      s.deviceColor.upload(color.data(), std::size_t(color.pixelCount()));
      s.deviceDepth.upload(depth.data(), std::size_t(depth.pixelCount()));
      if (sync) synchronize(device_);
    }
    {
      ScopedTimer stage(timings, "preprocessing");
      ensureSize(s.devicePlanes, planeValues, device_);
      ensureSize(s.deviceFilledDepth, std::size_t(w) * std::size_t(h), device_);
      forest::detail::featurePlanesCuda(s.deviceColor.data(), s.deviceDepth.data(), s.deviceFilledDepth.data(),
                                        s.devicePlanes.data(), s.deviceLinear.data(), w, h,
                                        s.featureOptions.useCIELab, s.featureOptions.fillDepth);
      s.images = {s.devicePlanes.data(), s.deviceFilledDepth.data(), w, h, colourScaleOf(s.featureOptions),
                  forest::PlaneLayout::planar(w, h)};
      if (sync) synchronize(device_);
    }
    {
      ScopedTimer stage(timings, "voting");
      ensureSize(s.deviceReached, elements, device_);
      ensureSize(s.deviceGrid, cells, device_);
      s.deviceGrid.zero();
      detail::voteCuda(s.deviceForest, s.images, p, s.deviceReached.data(), s.deviceGrid.data());
      if (sync) synchronize(device_);
    }
    timer.emplace(timings, "mean shift");
    ensureSize(s.deviceMeanShift, std::size_t(starts), device_);
    ensureZeroedOnce(s.deviceSat, satValues, device_);
    detail::summedAreaCuda(s.deviceGrid.data(), p.grid, s.deviceSat.data());
    detail::meanShiftCuda(s.deviceSat.data(), p.grid, ms.startSpacing, ms.windowRadius, ms.maxIterations, starts,
                          s.deviceMeanShift.data());
    s.deviceMeanShift.download(shifted.data(), shifted.size());
    hf::detail::cudaCopyToHost(&s.total, s.deviceSat.data() + (satValues - kernels::kSatChannels), sizeof(u64));
#else
    noCuda(device_);
#endif
  }
  s.hasFrame = true;
  result.totalVotes = double(s.total) * kFixedToVotes;

  // Merge: one candidate per distinct converged cell, strongest first, then drop those
  // within mergeDistance of a stronger one.
  struct Candidate {
    int cell[3];
    std::int64_t index;
    double weight;
    Eigen::Vector3f centre;
  };
  std::vector<Candidate> candidates;
  if (s.total > 0) {
    std::unordered_map<std::int64_t, bool> seen;
    const double total = double(s.total);
    for (const kernels::MeanShiftResult& r : shifted) {
      // A mode below the threshold is never kept (the loop below stops at the first), so
      // it needs no hashing or sorting: with a diffuse Hough space most of the thousands
      // of starts end in distinct weak cells.
      if (r.sums.m == 0 || double(r.sums.m) / total < double(ms.threshold)) continue;
      const std::int64_t index = cellIndex(p.grid, r.cell[0], r.cell[1], r.cell[2]);
      if (!seen.emplace(index, true).second) continue;
      const double m = double(r.sums.m);
      candidates.push_back({{r.cell[0], r.cell[1], r.cell[2]},
                            index,
                            double(r.sums.m) / total,
                            metricPoint(p.grid, double(r.sums.mx) / m + 0.5, double(r.sums.my) / m + 0.5,
                                        double(r.sums.mz) / m + 0.5)});
    }
  }
  std::sort(candidates.begin(), candidates.end(), [](const Candidate& a, const Candidate& b) {
    return a.weight != b.weight ? a.weight > b.weight : a.index < b.index;
  });
  std::vector<Candidate> kept;
  for (const Candidate& c : candidates) {
    if (c.weight < double(ms.threshold) || int(kept.size()) >= ms.maxDetections) break;
    bool merged = false;
    for (const Candidate& k : kept)
      if ((k.centre - c.centre).norm() <= ms.mergeDistance) {
        merged = true;
        break;
      }
    if (!merged) kept.push_back(c);
  }
  timer.reset();

  ScopedTimer second(timings, "second pass");
  std::vector<HoughRegion> regions;
  for (const Candidate& c : kept) {
    HoughRegion region;
    region.kind = HoughRegion::Kind::CellCube;
    std::copy(c.cell, c.cell + 3, region.cell);
    region.radiusCells = ms.windowRadius;
    regions.push_back(region);
  }
  const std::vector<RegionVotes> votes = retrieve(regions);
  for (std::size_t i = 0; i < kept.size(); ++i) {
    Detection d;
    d.classId = votes[i].classId;
    d.centre = kept[i].centre;
    d.orientation = votes[i].orientation;
    d.score = float(kept[i].weight);
    d.classScores = votes[i].classScores;
    const auto size = options_.classBoxSizes.find(d.classId);
    d.size = size != options_.classBoxSizes.end() ? size->second : options_.defaultBoxSize;
    result.detections.push_back(std::move(d));
  }
  return result;
}

std::vector<RegionVotes> Detector::retrieve(const std::vector<HoughRegion>& regions) {
  State& s = *state_;
  const DeviceGuard guard(device_);
  HF_REQUIRE(s.hasFrame || regions.empty(), "detector: retrieve() needs a frame; call detect() first");
  std::vector<RegionVotes> out;
  const int C = s.classCount, M = s.orientationBins;
  const forest::OrientationGeometry orientation = s.trees.front().parameters.orientation;
  for (std::size_t begin = 0; begin < regions.size(); begin += kernels::kMaxRegions) {
    const int R = int(std::min<std::size_t>(kernels::kMaxRegions, regions.size() - begin));
    std::vector<kernels::RegionKernel> kernelRegions;
    for (int r = 0; r < R; ++r) kernelRegions.push_back(regionKernelOf(regions[begin + std::size_t(r)], s.params.grid));
    // [mass: R][class: R·C][orientation: R·L·M], L = C histograms per region (one per
    // class) when refining, else 1; so CUDA zeroes and reads back one block.
    const bool perClass = options_.refineOrientation;
    const int L = perClass ? C : 1;
    std::vector<u64> sums(std::size_t(R) * std::size_t(1 + C + L * M), 0);
    u64* const mass = sums.data();
    u64* const classes = mass + R;
    u64* const orientations = classes + std::size_t(R) * C;
    if (device_.isCpu()) {
      detail::retrieveCpu(s.hostForest, s.images, s.params, s.reached.data(), kernelRegions.data(), R, C, M, perClass,
                          mass, classes, orientations);
    } else {
#if HF_HAVE_CUDA
      ensureSize(s.deviceRegions, std::size_t(kernels::kMaxRegions), device_);
      ensureSize(s.deviceRegionSums, std::size_t(kernels::kMaxRegions) * std::size_t(1 + C + C * M), device_);
      // Only the R regions in use travel: zeroed, uploaded and read back.
      hf::detail::cudaCopyToDevice(s.deviceRegions.data(), kernelRegions.data(),
                                   kernelRegions.size() * sizeof(kernels::RegionKernel));
      u64* const deviceMass = s.deviceRegionSums.data();
      hf::detail::cudaZero(deviceMass, sums.size() * sizeof(u64));
      detail::retrieveCuda(s.deviceForest, s.images, s.params, s.deviceReached.data(), s.deviceRegions.data(), R, C,
                           M, perClass, deviceMass, deviceMass + R, deviceMass + R + std::size_t(R) * C);
      hf::detail::cudaCopyToHost(sums.data(), deviceMass, sums.size() * sizeof(u64));
#else
      noCuda(device_);
#endif
    }
    for (int r = 0; r < R; ++r) {
      RegionVotes v;
      v.mass = s.total > 0 ? double(mass[std::size_t(r)]) / double(s.total) : 0.0;
      v.classScores.resize(std::size_t(C));
      for (int c = 0; c < C; ++c) v.classScores[std::size_t(c)] = double(classes[std::size_t(r) * C + c]) * kFixedToVotes;
      v.classId = eval::argmaxObjectClass(v.classScores);
      // The region's histogram: of its class when refining (of all object classes when
      // no class votes reached it), else the thesis's one.
      std::vector<u64> histogram(std::size_t(M), 0);
      const u64* layers = orientations + std::size_t(r) * L * M;
      if (!perClass) {
        std::copy(layers, layers + M, histogram.begin());
      } else if (v.classId > 0) {
        std::copy(layers + std::size_t(v.classId) * M, layers + std::size_t(v.classId + 1) * M, histogram.begin());
      } else {
        for (int c = 1; c < C; ++c)
          for (int b = 0; b < M; ++b) histogram[std::size_t(b)] += layers[std::size_t(c) * M + b];
      }
      v.orientationVotes.resize(std::size_t(M));
      for (int b = 0; b < M; ++b)
        v.orientationVotes[std::size_t(b)] = double(histogram[std::size_t(b)]) * kFixedToVotes;
      v.hasOrientation = perClass ? refinedOrientation(orientation, histogram.data(), options_.orientationKernelDegrees,
                                                       v.orientation)
                                  : modalOrientation(orientation, histogram.data(), v.orientation);
      out.push_back(std::move(v));
    }
  }
  return out;
}

std::map<int, Eigen::Vector3f> classBoxSizesFromDataset(const std::filesystem::path& folder) {
  const io::DatasetReader reader(folder);
  std::map<int, Eigen::Vector3d> sums;
  std::map<int, long> counts;
  for (std::int64_t i = 0; i < reader.frameCount(); ++i)
    for (const io::ObjectAnnotation& object : io::readObjectAnnotations(reader.paths(i).json)) {
      sums.try_emplace(object.classId, Eigen::Vector3d::Zero());
      sums[object.classId] += object.size.cast<double>();
      ++counts[object.classId];
    }
  std::map<int, Eigen::Vector3f> sizes;
  for (const auto& [c, sum] : sums) sizes[c] = (sum / double(counts[c])).cast<float>();
  return sizes;
}

}  // namespace hf::detect
