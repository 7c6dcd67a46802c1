#include "hf/eval/ConfusionMatrix.h"

#include <algorithm>

#include "hf/core/Error.h"

namespace hf::eval {

ConfusionMatrix::ConfusionMatrix(int classCount) {
  HF_REQUIRE(classCount >= 0, "ConfusionMatrix: negative class count");
  grow(classCount);
}

void ConfusionMatrix::grow(int classCount) {
  if (classCount <= classCount_) return;
  std::vector<long> counts(std::size_t(classCount) * std::size_t(classCount), 0);
  for (int t = 0; t < classCount_; ++t)
    for (int p = 0; p < classCount_; ++p)
      counts[std::size_t(t) * std::size_t(classCount) + std::size_t(p)] = count(t, p);
  counts_ = std::move(counts);
  classCount_ = classCount;
}

void ConfusionMatrix::add(int truth, int predicted) {
  HF_REQUIRE(truth >= 0 && predicted >= 0, "ConfusionMatrix: negative class id");
  grow(std::max(truth, predicted) + 1);
  ++counts_[std::size_t(truth) * std::size_t(classCount_) + std::size_t(predicted)];
  ++total_;
}

long ConfusionMatrix::count(int truth, int predicted) const {
  if (truth < 0 || predicted < 0 || truth >= classCount_ || predicted >= classCount_) return 0;
  return counts_[std::size_t(truth) * std::size_t(classCount_) + std::size_t(predicted)];
}

long ConfusionMatrix::correct() const {
  long sum = 0;
  for (int c = 0; c < classCount_; ++c) sum += count(c, c);
  return sum;
}

double ConfusionMatrix::accuracy() const { return total_ > 0 ? double(correct()) / double(total_) : 0.0; }

int argmaxObjectClass(const std::vector<double>& scores) {
  int best = 0;
  double bestScore = 0.0;
  for (std::size_t c = 1; c < scores.size(); ++c)
    if (scores[c] > bestScore) {
      bestScore = scores[c];
      best = int(c);
    }
  return best;
}

}  // namespace hf::eval
