#include "hf/eval/PrecisionRecall.h"

#include <algorithm>
#include <cmath>

#include "hf/core/Error.h"

namespace hf::eval {

double areaUnderCurve(const std::vector<PrecisionRecallPoint>& points) {
  if (points.empty()) return 0.0;
  std::vector<PrecisionRecallPoint> sorted = points;
  // Descending recall; for equal recall the higher threshold (the later point) last.
  std::stable_sort(sorted.begin(), sorted.end(), [](const PrecisionRecallPoint& a, const PrecisionRecallPoint& b) {
    if (a.recall != b.recall) return a.recall > b.recall;
    return a.threshold < b.threshold;
  });
  double area = 0.0;
  for (std::size_t i = 0; i + 1 < sorted.size(); ++i)
    area += (sorted[i].recall - sorted[i + 1].recall) * 0.5 * (sorted[i].precision + sorted[i + 1].precision);
  area += sorted.back().recall * sorted.back().precision;
  return std::clamp(area, 0.0, 1.0);
}

PrecisionRecallCurve precisionRecall(const std::vector<FrameCandidates>& frames, const PrecisionRecallOptions& options) {
  HF_REQUIRE(options.thresholdStep > 0.0 && std::isfinite(options.thresholdStep),
             "precision-recall: the threshold step must be positive");
  PrecisionRecallCurve curve;
  for (const FrameCandidates& frame : frames) curve.objects += long(frame.truth.size());
  if (curve.objects == 0) return curve;

  // Each frame's predictions strongest first, so a threshold keeps a prefix.
  std::vector<std::vector<ScoredPrediction>> sorted(frames.size());
  float strongest = 0.0f;
  for (std::size_t f = 0; f < frames.size(); ++f) {
    sorted[f] = frames[f].predictions;
    std::stable_sort(sorted[f].begin(), sorted[f].end(),
                     [](const ScoredPrediction& a, const ScoredPrediction& b) { return a.score > b.score; });
    if (!sorted[f].empty()) strongest = std::max(strongest, sorted[f].front().score);
  }

  std::vector<ScoredPrediction> accepted;
  for (long k = 0;; ++k) {
    const double threshold = double(k) * options.thresholdStep;
    if (threshold > options.maxThreshold || threshold >= double(strongest)) break;
    PrecisionRecallPoint point;
    point.threshold = threshold;
    for (std::size_t f = 0; f < frames.size(); ++f) {
      accepted.clear();
      for (const ScoredPrediction& p : sorted[f]) {
        if (!(double(p.score) > threshold)) break;
        accepted.push_back(p);
      }
      if (accepted.empty()) continue;
      const FrameMatch match = matchPredictions(accepted, frames[f].truth, options.match);
      point.correct += match.correct;
      point.mistakes += match.mistakes;
    }
    if (point.correct == 0) break;  // recall has reached 0
    point.recall = double(point.correct) / double(curve.objects);
    point.precision = double(point.correct) / double(point.correct + point.mistakes);
    curve.points.push_back(point);
  }
  curve.averagePrecision = areaUnderCurve(curve.points);
  return curve;
}

}  // namespace hf::eval
