#pragma once
// Hough-forest training (thesis Algorithm 1, chapter 4): breadth first, one level at a
// time, on the CPU (all cores) or a CUDA device, with the same trees on both for the
// same parameters and seed.
//
//   forest::TrainingParameters p = forest::TrainingParameters::fast();
//   StageTimings timings;
//   std::vector<forest::Tree> trees = forest::trainForest("data/train", p, Device::cpu(), progress, &timings);
//   forest::writeForest("out", trees);
//
// Training data is a dataset folder (or a folder of them, docs/architecture.md): per pixel with
// depth, label = class of the mask's object id (0 = background), offset = centre of the
// object's box (T_camera_object · (0, 0, sz/2)) − the pixel's 3D point (camera frame,
// metres), rotation = T_camera_object's quaternion with qw >= 0. Images stream from
// disk through a bounded cache of feature planes (cacheSizeLimitMiB), so sets larger
// than memory train.

#include <cstdint>
#include <filesystem>
#include <functional>
#include <vector>

#include "hf/core/Device.h"
#include "hf/core/Progress.h"
#include "hf/core/Timing.h"
#include "hf/forest/TreeModel.h"

namespace hf::forest {

/// Where training is, in numbers: reported when a tree starts and as it draws its
/// samples, at every level before its work, before the leaf statistics and when the
/// tree is done.
struct TrainingReport {
  enum class Stage { Sampling, Level, LeafStatistics, TreeDone };
  Stage stage = Stage::Sampling;
  int tree = 0;                  ///< the tree's index (Tree::index, from 0)
  int trees = 0;                 ///< trees of the forest (parameters.trees)
  int level = 0;                 ///< Level: the level being split, root = 1; else 0
  int maxDepth = 0;              ///< parameters.maxDepth
  std::int64_t nodesOpen = 0;    ///< Level: nodes of the level being split
  std::int64_t samples = 0;      ///< Level: training samples in those nodes (the level's work)
  std::int64_t treeSamples = 0;  ///< training samples of the tree drawn so far
  std::int64_t nodes = 0;        ///< nodes of the tree so far
  /// The tree's work done, in [0, 1], never going back: sampling is the first 6 %, the
  /// leaf statistics the last 1 %, and the levels in between are weighted by the samples
  /// they split (the remaining levels estimated from the current one).
  double treeFraction = 0.0;
};
/// Called on the training thread; must not throw.
using TrainingObserver = std::function<void(const TrainingReport&)>;

/// Trains parameters.trees trees from the dataset at `folder`. Progress reports per
/// tree and level ("tree 2/3 / level 7"), its fraction weighted by work as
/// TrainingReport::treeFraction; cancel() stops it (hf::Cancelled). Stage times go to
/// `timings` when given ("image loading", "integral images", "sampling", "feature
/// responses", "histograms", "offset uncertainty", "split selection", "leaf
/// statistics"); `observer`, when given, gets the TrainingReports. Throws hf::Error for
/// bad data or parameters.
std::vector<Tree> trainForest(const std::filesystem::path& folder, const TrainingParameters& parameters,
                              const Device& device, const Progress& progress = Progress(),
                              StageTimings* timings = nullptr, const TrainingObserver& observer = {});

/// Trains tree number `treeIndex` only (the same tree trainForest makes at that index).
Tree trainTree(const std::filesystem::path& folder, const TrainingParameters& parameters, int treeIndex,
               const Device& device, const Progress& progress = Progress(), StageTimings* timings = nullptr,
               const TrainingObserver& observer = {});

}  // namespace hf::forest
