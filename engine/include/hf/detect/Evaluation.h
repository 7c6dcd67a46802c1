#pragma once
// The thesis's evaluation of a forest on an annotated test set (§7.1, `hf predict`):
// for each tree depth, every test frame is detected; the evaluation grid's blocks are
// the scored predictions of the precision-recall curve; the class votes and orientation
// votes inside each object's 30 cm sphere give the confusion matrix and the orientation
// error; the mean-shift detections are matched too, for report.json.
//
// Ground truth: object centre = T_camera_object · (0, 0, sz/2) (the box centre; the
// object frame has its origin at the centre of the box's base, hf/synth/BoxesFile.h),
// the same point the trainer's offsets aim at.

#include <filesystem>
#include <vector>

#include "hf/core/Device.h"
#include "hf/core/Progress.h"
#include "hf/detect/Detector.h"
#include "hf/eval/Matching.h"
#include "hf/eval/Report.h"
#include "hf/io/DatasetFrame.h"

namespace hf::detect {

struct EvaluationOptions {
  int startDepth = 15;
  int maxDepth = 15;
  DetectorOptions detector;  ///< its depth is set per tested depth
  int blockSize = 8;         ///< evaluation-grid blocks, in Hough cells per side
  float radius = 0.30f;      ///< detection sphere, metres
  std::int64_t maxFrames = 0;  ///< 0: every frame of the test set
};

/// The ground truth of one annotated object.
eval::GroundTruthObject groundTruthOf(const io::ObjectAnnotation& object);

/// Evaluates `trees` on the dataset at `testFolder` (a dataset folder or a folder of
/// them) for each depth from startDepth to maxDepth. Throws hf::Error for an empty or
/// unreadable test set and for depths the trees do not have.
std::vector<eval::DepthEvaluation> evaluateForest(const std::vector<forest::Tree>& trees,
                                                  const std::filesystem::path& testFolder,
                                                  const EvaluationOptions& options, const Device& device,
                                                  const Progress& progress = Progress());

}  // namespace hf::detect
