#pragma once
// The results of `hf predict` for each tested tree depth and the files they go to
// (thesis Appendix B, Listing B.2): performance.data, precision_recall.data and
// confusion_matrix.data in the thesis's formats, report.json with everything, and
// precision_recall.png for people. Every number written is finite.
//
//   performance.data       # Avg_Precision Avg_Accuracy Avg_Orientation_Error(Degrees)
//                          15 0.5982 0.7543 63.34
//   precision_recall.data  # Recall Precision
//                          15 1.000 0.001
//   confusion_matrix.data  # Depth True_Class Predicted_0 Predicted_1 ... (object counts;
//                          15 1 0 12 3            predicted class 0 = no votes reached it)

#include <filesystem>
#include <string>
#include <vector>

#include "hf/eval/ConfusionMatrix.h"
#include "hf/eval/OrientationError.h"
#include "hf/eval/PrecisionRecall.h"
#include "hf/io/Json.h"

namespace hf::eval {

struct DepthEvaluation {
  int depth = 0;
  /// The curve behind Avg_Precision: class-aware when the test set has several classes.
  PrecisionRecallCurve curve;
  bool classAware = false;
  double averagePrecisionClassAgnostic = 0.0;  ///< any class may take any object
  double averagePrecisionClassAware = 0.0;     ///< the class must match
  ConfusionMatrix confusion;                   ///< class votes inside each object's sphere
  OrientationErrors orientation;               ///< over objects with votes
  long frames = 0;
  long objects = 0;
  /// Mean-shift detections at the detector's threshold, matched class-agnostically.
  long detections = 0;
  long detectionsCorrect = 0;
  double secondsPerFrame = 0.0;  ///< detection time per frame
};

/// Sets the precision-recall results of `result` from its frames' scored candidates
/// (matching within match.radius): the class-agnostic and class-aware AP, and as its
/// curve the class-aware one when `classAware` (the test set has several classes).
void setPrecisionRecall(DepthEvaluation& result, const std::vector<FrameCandidates>& candidates,
                        const MatchOptions& match, bool classAware);

/// Writes the summary fields of one evaluation into the open JSON object `w` (frames,
/// objects, class_aware, the three APs, classification_accuracy, orientation_error_deg,
/// orientation_objects, detections, detections_correct), every number finite.
void writeEvaluationSummary(io::JsonWriter& w, const DepthEvaluation& result);

/// Extra facts for report.json.
struct ReportContext {
  std::string testFolder;
  std::vector<std::string> trees;
  std::string device;
  int stride = 1;
};

std::string formatPerformanceData(const std::vector<DepthEvaluation>& results);
std::string formatPrecisionRecallData(const std::vector<DepthEvaluation>& results);
std::string formatConfusionMatrixData(const std::vector<DepthEvaluation>& results);
std::string formatReportJson(const std::vector<DepthEvaluation>& results, const ReportContext& context);

/// Writes the three .data files, report.json and precision_recall.png into `folder`
/// (created if needed), each atomically.
void writeEvaluationFiles(const std::filesystem::path& folder, const std::vector<DepthEvaluation>& results,
                          const ReportContext& context);

}  // namespace hf::eval
