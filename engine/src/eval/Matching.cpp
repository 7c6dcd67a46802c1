#include "hf/eval/Matching.h"

#include <algorithm>
#include <limits>
#include <numeric>

namespace hf::eval {

FrameMatch matchPredictions(const std::vector<ScoredPrediction>& predictions,
                            const std::vector<GroundTruthObject>& truth, const MatchOptions& options) {
  FrameMatch result;
  result.outcomes.assign(predictions.size(), MatchOutcome::Mistake);
  result.truthIndex.assign(predictions.size(), -1);

  std::vector<std::size_t> order(predictions.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return predictions[a].score > predictions[b].score; });

  const float radiusSquared = options.radius * options.radius;
  std::vector<bool> taken(truth.size(), false);
  for (const std::size_t p : order) {
    const ScoredPrediction& prediction = predictions[p];
    int best = -1;
    float bestDistance = std::numeric_limits<float>::infinity();
    bool insideTaken = false;
    for (std::size_t t = 0; t < truth.size(); ++t) {
      const float d = (truth[t].centre - prediction.centre).squaredNorm();
      if (!(d <= radiusSquared)) continue;
      if (options.classAware && truth[t].classId != prediction.classId) continue;
      if (taken[t]) {
        insideTaken = true;
        continue;
      }
      if (d < bestDistance) {
        bestDistance = d;
        best = int(t);
      }
    }
    if (best >= 0) {
      taken[std::size_t(best)] = true;
      result.outcomes[p] = MatchOutcome::Correct;
      result.truthIndex[p] = best;
      ++result.correct;
    } else if (insideTaken) {
      result.outcomes[p] = MatchOutcome::Ignored;
      ++result.ignored;
    } else {
      ++result.mistakes;
    }
  }
  return result;
}

}  // namespace hf::eval
