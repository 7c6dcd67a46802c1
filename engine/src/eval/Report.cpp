#include "hf/eval/Report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <system_error>

#include "hf/core/Error.h"
#include "hf/eval/PrecisionRecallPlot.h"
#include "hf/io/AtomicFile.h"
#include "hf/io/Json.h"
#include "hf/io/Png.h"

namespace hf::eval {
namespace {

double finite(double v) { return std::isfinite(v) ? v : 0.0; }

std::string formatted(const char* format, double a, double b, double c, int depth) {
  char line[160];
  std::snprintf(line, sizeof(line), format, depth, finite(a), finite(b), finite(c));
  return line;
}

int classCountOf(const std::vector<DepthEvaluation>& results) {
  int count = 0;
  for (const DepthEvaluation& r : results) count = std::max(count, r.confusion.classCount());
  return count;
}

}  // namespace

void setPrecisionRecall(DepthEvaluation& result, const std::vector<FrameCandidates>& candidates,
                        const MatchOptions& match, bool classAware) {
  PrecisionRecallOptions agnostic;
  agnostic.match = match;
  agnostic.match.classAware = false;
  PrecisionRecallOptions aware = agnostic;
  aware.match.classAware = true;
  const PrecisionRecallCurve agnosticCurve = precisionRecall(candidates, agnostic);
  const PrecisionRecallCurve awareCurve = precisionRecall(candidates, aware);
  result.averagePrecisionClassAgnostic = agnosticCurve.averagePrecision;
  result.averagePrecisionClassAware = awareCurve.averagePrecision;
  result.classAware = classAware;
  result.curve = classAware ? awareCurve : agnosticCurve;
}

void writeEvaluationSummary(io::JsonWriter& w, const DepthEvaluation& r) {
  w.field("frames", std::int64_t(r.frames));
  w.field("objects", std::int64_t(r.objects));
  w.field("class_aware", r.classAware);
  w.field("average_precision", finite(r.curve.averagePrecision));
  w.field("average_precision_class_agnostic", finite(r.averagePrecisionClassAgnostic));
  w.field("average_precision_class_aware", finite(r.averagePrecisionClassAware));
  w.field("classification_accuracy", finite(r.confusion.accuracy()));
  w.field("orientation_error_deg", finite(r.orientation.meanDegrees()));
  w.field("orientation_error_median_deg", finite(r.orientation.percentileDegrees(50.0)));
  w.field("orientation_error_p90_deg", finite(r.orientation.percentileDegrees(90.0)));
  w.field("orientation_within_30deg", finite(r.orientation.shareWithinDegrees(30.0)));
  w.field("orientation_objects", std::int64_t(r.orientation.count()));
  w.field("detections", std::int64_t(r.detections));
  w.field("detections_correct", std::int64_t(r.detectionsCorrect));
}

std::string formatPerformanceData(const std::vector<DepthEvaluation>& results) {
  std::string text = "# Avg_Precision Avg_Accuracy Avg_Orientation_Error(Degrees)\n";
  for (const DepthEvaluation& r : results)
    text += formatted("%d %.4f %.4f %.2f\n", r.curve.averagePrecision, r.confusion.accuracy(),
                      r.orientation.meanDegrees(), r.depth);
  return text;
}

std::string formatPrecisionRecallData(const std::vector<DepthEvaluation>& results) {
  std::string text = "# Recall Precision\n";
  for (const DepthEvaluation& r : results)
    for (const PrecisionRecallPoint& p : r.curve.points) {
      char line[96];
      std::snprintf(line, sizeof(line), "%d %.3f %.3f\n", r.depth, finite(p.recall), finite(p.precision));
      text += line;
    }
  return text;
}

std::string formatConfusionMatrixData(const std::vector<DepthEvaluation>& results) {
  const int classes = std::max(classCountOf(results), 2);
  std::string text = "# Depth True_Class";
  for (int p = 0; p < classes; ++p) {
    text += " Predicted_";
    text += std::to_string(p);
  }
  text += "\n";
  for (const DepthEvaluation& r : results)
    for (int t = 1; t < classes; ++t) {
      text += std::to_string(r.depth);
      text += ' ';
      text += std::to_string(t);
      for (int p = 0; p < classes; ++p) {
        text += ' ';
        text += std::to_string(r.confusion.count(t, p));
      }
      text += "\n";
    }
  return text;
}

std::string formatReportJson(const std::vector<DepthEvaluation>& results, const ReportContext& context) {
  io::JsonWriter w;
  w.beginObject();
  w.field("test_folder", context.testFolder);
  w.key("trees");
  w.beginArray();
  for (const std::string& tree : context.trees) w.value(tree);
  w.endArray();
  w.field("device", context.device);
  w.field("stride", context.stride);
  w.field("detection_radius_m", 0.30);
  w.field("threshold_step", 0.002);
  w.key("depths");
  w.beginArray();
  for (const DepthEvaluation& r : results) {
    w.beginObject();
    w.field("depth", r.depth);
    writeEvaluationSummary(w, r);
    w.field("seconds_per_frame", finite(r.secondsPerFrame));
    w.key("precision_recall");
    w.beginArray();
    for (const PrecisionRecallPoint& p : r.curve.points) {
      w.beginObject();
      w.field("threshold", finite(p.threshold));
      w.field("recall", finite(p.recall));
      w.field("precision", finite(p.precision));
      w.endObject();
    }
    w.endArray();
    w.key("confusion_matrix");
    w.beginArray();
    for (int t = 0; t < r.confusion.classCount(); ++t) {
      w.beginArray();
      for (int p = 0; p < r.confusion.classCount(); ++p) w.value(std::int64_t(r.confusion.count(t, p)));
      w.endArray();
    }
    w.endArray();
    w.endObject();
  }
  w.endArray();
  w.endObject();
  return w.text() + "\n";
}

void writeEvaluationFiles(const std::filesystem::path& folder, const std::vector<DepthEvaluation>& results,
                          const ReportContext& context) {
  std::error_code error;
  std::filesystem::create_directories(folder, error);
  HF_REQUIRE(!error && std::filesystem::is_directory(folder),
             "cannot create the statistics folder " + folder.string() + ": " + error.message());
  io::writeFileAtomic(folder / "performance.data", formatPerformanceData(results));
  io::writeFileAtomic(folder / "precision_recall.data", formatPrecisionRecallData(results));
  io::writeFileAtomic(folder / "confusion_matrix.data", formatConfusionMatrixData(results));
  io::writeFileAtomic(folder / "report.json", formatReportJson(results, context));
  io::writePng(folder / "precision_recall.png", renderPrecisionRecallPlot(results));
}

}  // namespace hf::eval
