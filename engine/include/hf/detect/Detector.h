#pragma once
// Dense Hough-forest detection (thesis chapter 5) on the CPU or a CUDA device:
//
//   1. every valid pixel (every `stride`-th in x and y) traverses each tree to depth d;
//      each non-empty voting-cube bin of the reached node votes at pixel point + bin
//      centre with weight bin share × object probability of the node × pixel depth, into
//      the frustum Hough space (HoughGeometry.h). Votes are summed as 2^-24 fixed-point
//      integers, so the space is identical on every backend and thread count.
//   2. mean shift with flat cubic windows started on an even grid, to convergence
//      (≤ maxIterations), merged within mergeDistance; score = normalised vote mass in
//      the window; centres above the threshold, strongest first.
//   3. second pass: the nodes whose votes fall inside a centre's window add their class
//      and orientation histograms, weighted by those votes; class = maximum, orientation
//      = modal bin as a quaternion (qw = sqrt(1 − qx² − qy² − qz²)).
//
//   detect::Detector detector(forest::readForest({"trees/"}), {}, Device::cpu());
//   detect::FrameDetections found = detector.detect(frame.color, frame.depth, intrinsics);
//
// A Detector keeps its working buffers (on the device) and the last frame's votes, so
// that houghSpace(), houghProjection(), houghCellsAbove(), retrieve() and
// evaluationBlocks() can look at them. Options change between frames with setOptions()
// without copying the trees again. Not thread-safe: one thread at a time; any thread may
// be that one, since every call makes the detector's CUDA device current for its length
// and restores the caller's (core/DeviceGuard.h).

#include <Eigen/Core>
#include <filesystem>
#include <map>
#include <memory>
#include <vector>

#include "hf/core/Device.h"
#include "hf/core/Image.h"
#include "hf/core/Intrinsics.h"
#include "hf/core/PixelTypes.h"
#include "hf/core/Timing.h"
#include "hf/detect/Detection.h"
#include "hf/forest/TreeModel.h"

namespace hf::detect {

struct MeanShiftOptions {
  int windowRadius = 4;      ///< window half-size in cells: (2r+1)^3 cells
  int startSpacing = 8;      ///< starts every this many cells in x, y and z
  int maxIterations = 100;
  float mergeDistance = 0.05f;  ///< metres
  float threshold = 0.02f;      ///< minimum normalised vote mass of a detection, in [0, 1]
  int maxDetections = 32;
};

struct DetectorOptions {
  int depth = 0;   ///< tree depth to descend to (root = 1); 0 = the leaves
  int stride = 1;  ///< vote with every stride-th pixel in x and y
  HoughGeometry grid;  ///< cell counts and z range; the camera comes from each frame
  MeanShiftOptions meanShift;
  /// Box edge lengths (metres) per class for the detections; classes not listed get defaultBoxSize.
  std::map<int, Eigen::Vector3f> classBoxSizes;
  Eigen::Vector3f defaultBoxSize = Eigen::Vector3f::Constant(0.5f);
  /// Orientation of a region: true = its votes in one histogram per object class, each
  /// node weighted by its votes' mass × its share of the class × the purity of its
  /// orientation histogram; of the region's class, the mode of a flat kernel density over
  /// rotations (q and −q alike) refined by mean shift with signs aligned
  /// (src/detect/OrientationEstimate.h); false = the modal bin of all votes (the thesis).
  bool refineOrientation = true;
  /// Kernel of the refined estimate: rotations within this angle of each other (degrees).
  float orientationKernelDegrees = 45.0f;
};

/// A region of the Hough space for the second pass: a cube of cells around a cell, or a
/// sphere around a camera-frame point.
struct HoughRegion {
  enum class Kind { CellCube, Sphere } kind = Kind::Sphere;
  int cell[3] = {0, 0, 0};  ///< CellCube: centre cell
  int radiusCells = 4;      ///< CellCube: half-size in cells
  Eigen::Vector3f centre = Eigen::Vector3f::Zero();  ///< Sphere: metres
  float radius = 0.3f;                                ///< Sphere: metres
};

/// One cell of the evaluation grid (§7.1): blocks of blockSize^3 Hough cells.
struct EvaluationBlock {
  Eigen::Vector3f centre = Eigen::Vector3f::Zero();  ///< vote-weighted centroid, metres
  float mass = 0.0f;                                 ///< normalised vote mass
  int classId = 0;                                   ///< class with most votes in it
};

class Detector {
 public:
  /// Checks the trees (same parameters, depth within the trained depth, statistics at
  /// the chosen depth) and copies them to the device; throws hf::Error naming the
  /// problem.
  Detector(std::vector<forest::Tree> trees, DetectorOptions options, Device device);
  ~Detector();
  Detector(Detector&&) noexcept;
  Detector& operator=(Detector&&) noexcept;

  /// Applies new options from the next detect() on, checked as the constructor checks
  /// them (throws hf::Error naming the field; nothing changes then). The trees stay in
  /// the backend's memory: a depth change re-derives the walk nodes there (on the device
  /// for CUDA) from tables made at construction; threshold, stride, mean shift,
  /// orientation and box sizes need nothing. New grid cell counts reallocate the grid and
  /// drop the last frame (houghSpace() etc. then need a new detect()).
  void setOptions(const DetectorOptions& options);
  /// Throws hf::Error when setOptions(options) would.
  void checkOptions(const DetectorOptions& options) const;
  /// How many times the trees were copied into the backend's memory (host tables on the
  /// CPU, device memory on CUDA): 1 after construction, and setOptions() adds none.
  std::int64_t treeUploads() const;

  /// Detects objects in one frame: colour and depth (metres, 0 = none) of the same size
  /// as `camera`. A frame without depth gives no detections. Stage times go to `timings`
  /// ("upload", "preprocessing", "voting", "mean shift", "second pass").
  FrameDetections detect(const Image<Rgb8>& color, const Image<float>& depth, const Intrinsics& camera,
                         StageTimings* timings = nullptr);

  /// The normalised Hough space of the last frame (downloads the whole grid: 32 MB at
  /// the default size).
  HoughSpace houghSpace() const;
  /// The last frame's normalised Hough space summed along z or y, reduced on the device;
  /// only the 2D image (nx × ny or nx × nz floats) is downloaded.
  HoughProjection houghProjection(HoughView view = HoughView::AlongZ) const;
  /// The last frame's cells whose normalised mass is >= `threshold` (cells without votes
  /// never count), in index order (x fastest, z slowest), compacted on the device; at
  /// most `maxCells` (the first in that order). `cellsAbove`, when given, gets how many
  /// cells passed before the cap.
  std::vector<HoughCell> houghCellsAbove(float threshold, std::size_t maxCells,
                                         std::int64_t* cellsAbove = nullptr) const;
  /// Second pass of the last frame over any regions (e.g. ground-truth spheres).
  std::vector<RegionVotes> retrieve(const std::vector<HoughRegion>& regions);
  /// The evaluation grid of the last frame: every block with votes.
  std::vector<EvaluationBlock> evaluationBlocks(int blockSize = 8);

  const DetectorOptions& options() const { return options_; }
  const Device& device() const { return device_; }
  int classCount() const;
  /// The depth the trees are descended to (resolved from options().depth).
  int depth() const;
  const std::vector<forest::Tree>& trees() const;

 private:
  int resolvedDepth(const DetectorOptions& options) const;
  struct State;
  DetectorOptions options_;
  Device device_;
  std::unique_ptr<State> state_;
};

/// Mean box edge lengths per class over the object annotations of a dataset folder (or
/// folder of folders); reads only the frame JSON files.
std::map<int, Eigen::Vector3f> classBoxSizesFromDataset(const std::filesystem::path& folder);

}  // namespace hf::detect
