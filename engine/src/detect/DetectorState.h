#pragma once
// What a Detector keeps between calls (its trees' tables, the last frame, the backend's
// buffers) and the helpers its translation units share: Detector.cpp (construction,
// options, detection, second pass) and DetectorViews.cpp (the views of the last frame).

#include <string>
#include <type_traits>
#include <vector>

#include "detect/DetectBackends.h"
#include "detect/ForestTables.h"
#include "hf/Config.h"
#include "hf/core/DeviceBuffer.h"
#include "hf/core/Error.h"
#include "hf/detect/Detector.h"
#include "hf/forest/FeatureImages.h"

namespace hf::detect {

using kernels::u64;

/// Fixed-point vote units (2^-24) to votes.
inline constexpr double kFixedToVotes = 1.0 / double(kernels::kFixedScale);

/// The camera-frame point (metres) at continuous cell coordinates.
inline Eigen::Vector3f metricPoint(const HoughGeometry& g, double fx, double fy, double fz) {
  float x, y, z;
  pointAt(g, float(fx), float(fy), float(fz), x, y, z);
  return {x, y, z};
}

struct Detector::State {
  std::vector<forest::Tree> trees;
  std::vector<ForestTables> totals;
  int depth = 0;
  int deepest = 0;                // the deepest node of any tree
  std::int64_t treeUploads = 0;   // times the trees went to the backend's memory
  int classCount = 0;
  int orientationBins = 0;
  forest::FeatureImageOptions featureOptions;
  kernels::ForestView hostForest;

  // The last frame.
  bool hasFrame = false;
  kernels::VoteParams params;
  u64 total = 0;

  // The feature planes of the last frame (forest/FeatureImages.h), in buffers kept
  // across frames: views of hostPlanes/hostDepth or devicePlanes/deviceFilledDepth.
  forest::FeatureImagesView images;

  // CPU buffers, allocated on the first frame and reused.
  std::vector<std::uint32_t> hostPlanes;
  std::vector<float> hostDepth;
  std::vector<std::int32_t> reached;
  std::vector<u64> grid;
  std::vector<u64> sat;  // the grid's summed-area table (MeanShiftKernels.h)
  detail::CpuVoteScratch voteScratch;

  // CUDA buffers (empty on the CPU), likewise kept across frames.
  kernels::ForestView deviceForest;
  std::vector<forest::DeviceTree> deviceTrees;
  std::vector<DeviceForestTables> deviceTables;
  DeviceBuffer<float> deviceLinear;  // the sRGB → linear table of the CIELab planes
  DeviceBuffer<Rgb8> deviceColor;
  DeviceBuffer<float> deviceDepth, deviceFilledDepth;
  DeviceBuffer<std::uint32_t> devicePlanes;
  DeviceBuffer<std::int32_t> deviceReached;
  DeviceBuffer<u64> deviceGrid, deviceSat;
  DeviceBuffer<kernels::MeanShiftResult> deviceMeanShift;
  DeviceBuffer<kernels::RegionKernel> deviceRegions;
  // Second-pass sums of up to kMaxRegions regions in one buffer (one zeroing, one copy):
  // [mass: R][class: R·C][orientation: R·M].
  DeviceBuffer<u64> deviceRegionSums, deviceBlockClass;
  // Scratch of the Hough views (houghProjection, houghCellsAbove), kept so that a view
  // per frame allocates nothing.
  DeviceBuffer<float> deviceProjection;
  DeviceBuffer<std::int32_t> deviceRowCounts;
  DeviceBuffer<std::int64_t> deviceRowStarts;
  DeviceBuffer<kernels::CellValue> deviceCells;

  const std::int32_t* reachedData(const Device& device) const {
    return device.isCuda() ? deviceReached.data() : reached.data();
  }
  const kernels::ForestView& forestView(const Device& device) const {
    return device.isCuda() ? deviceForest : hostForest;
  }
  std::vector<u64> gridToHost(const Device& device) const {
    return device.isCuda() ? deviceGrid.toHost() : grid;
  }
};

namespace detail {

template <class T>
inline void ensureSize(DeviceBuffer<T>& buffer, std::size_t count, const Device& device) {
  if (buffer.size() != count) buffer = DeviceBuffer<T>(count, device);
}

template <class T>
inline void ensureAtLeast(DeviceBuffer<T>& buffer, std::size_t count, const Device& device) {
  if (buffer.size() < count) buffer = DeviceBuffer<T>(count, device);
}

/// A summed-area table's buffer: its X, Y or Z = 0 corners must be zero, and the kernels
/// never write them, so it is zeroed when (re)allocated only.
template <class Buffer>
inline void ensureZeroedOnce(Buffer& buffer, std::size_t count, const Device& device) {
  if constexpr (std::is_same_v<Buffer, std::vector<u64>>) {
    (void)device;
    if (buffer.size() != count) buffer.assign(count, 0);
  } else {
    if (buffer.size() != count) {
      buffer = Buffer(count, device);
      buffer.zero();
    }
  }
}

inline float colourScaleOf(const forest::FeatureImageOptions& options) {
  return options.useCIELab ? 1.0f / float(forest::kLabFixedPointScale) : 1.0f;
}

#if !HF_HAVE_CUDA
[[noreturn]] inline void noCuda(const Device& device) {
  throw Error("detection on " + device.toString() + " needs CUDA, but this build of HoughFusion was built without CUDA");
}
#endif

}  // namespace detail

}  // namespace hf::detect
