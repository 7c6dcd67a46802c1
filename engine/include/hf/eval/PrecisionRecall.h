#pragma once
// Precision-recall curve and average precision as the thesis computes them (§7.1): the
// acceptance threshold on the normalised vote mass starts at 0 and is raised in steps of
// 0.2% until recall reaches 0; at each step the predictions above it are matched to the
// ground truth of their frame (Matching.h) and counted over the whole test set. Average
// precision is the area under the curve: trapezoids between successive points in
// recall, and from the last point (lowest recall) down to recall 0 at its precision.

#include <vector>

#include "hf/eval/Matching.h"

namespace hf::eval {

/// What one test frame contributes: its objects and every scored prediction for it.
struct FrameCandidates {
  std::vector<GroundTruthObject> truth;
  std::vector<ScoredPrediction> predictions;
};

struct PrecisionRecallPoint {
  double threshold = 0.0;  ///< predictions with score > threshold were accepted
  double recall = 0.0;     ///< correct / objects
  double precision = 0.0;  ///< correct / (correct + mistakes)
  long correct = 0;
  long mistakes = 0;
};

struct PrecisionRecallCurve {
  /// Points by rising threshold (so falling recall); only points with recall > 0.
  std::vector<PrecisionRecallPoint> points;
  double averagePrecision = 0.0;  ///< in [0, 1]; 0 when there are no objects or no points
  long objects = 0;               ///< ground-truth objects over all frames
};

struct PrecisionRecallOptions {
  MatchOptions match;
  double thresholdStep = 0.002;  ///< 0.2%
  /// The last threshold tried (recall is usually 0 long before).
  double maxThreshold = 1.0;
};

/// The curve over all frames. Never NaN: no objects gives an empty curve and AP 0.
PrecisionRecallCurve precisionRecall(const std::vector<FrameCandidates>& frames,
                                     const PrecisionRecallOptions& options = {});

/// Area under a curve's points as described above (points in any order of threshold).
double areaUnderCurve(const std::vector<PrecisionRecallPoint>& points);

}  // namespace hf::eval
