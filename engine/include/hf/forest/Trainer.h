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
// Training data is a dataset folder (or a folder of them, DESIGN.md): per pixel with
// depth, label = class of the mask's object id (0 = background), offset = centre of the
// object's box (T_camera_object · (0, 0, sz/2)) − the pixel's 3D point (camera frame,
// metres), rotation = T_camera_object's quaternion with qw >= 0. Images stream from
// disk through a bounded cache of feature planes (cacheSizeLimitMiB), so sets larger
// than memory train.

#include <filesystem>
#include <vector>

#include "hf/core/Device.h"
#include "hf/core/Progress.h"
#include "hf/core/Timing.h"
#include "hf/forest/TreeModel.h"

namespace hf::forest {

/// Trains parameters.trees trees from the dataset at `folder`. Progress reports per
/// tree and level ("tree 2/3 / level 7"); cancel() stops it (hf::Cancelled). Stage
/// times go to `timings` when given ("image loading", "integral images", "sampling",
/// "feature responses", "histograms", "offset uncertainty", "split selection",
/// "leaf statistics"). Throws hf::Error for bad data or parameters.
std::vector<Tree> trainForest(const std::filesystem::path& folder, const TrainingParameters& parameters,
                              const Device& device, const Progress& progress = Progress(),
                              StageTimings* timings = nullptr);

/// Trains tree number `treeIndex` only (the same tree trainForest makes at that index).
Tree trainTree(const std::filesystem::path& folder, const TrainingParameters& parameters, int treeIndex,
               const Device& device, const Progress& progress = Progress(), StageTimings* timings = nullptr);

}  // namespace hf::forest
