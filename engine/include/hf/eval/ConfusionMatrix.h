#pragma once
// Confusion matrix of class predictions: rows are the true classes, columns the
// predicted ones, classes 0 .. classCount-1 (0 = background, used as the prediction
// when no votes reached an object). Grows when a larger class id is added.

#include <string>
#include <vector>

namespace hf::eval {

class ConfusionMatrix {
 public:
  explicit ConfusionMatrix(int classCount = 0);

  /// Counts one object of class `truth` predicted as `predicted` (both >= 0).
  void add(int truth, int predicted);
  int classCount() const { return classCount_; }
  long count(int truth, int predicted) const;
  long total() const { return total_; }
  long correct() const;
  /// correct / total; 0 when empty (never NaN).
  double accuracy() const;
  /// Row-major counts [classCount, classCount].
  const std::vector<long>& counts() const { return counts_; }

 private:
  void grow(int classCount);
  int classCount_ = 0;
  long total_ = 0;
  std::vector<long> counts_;
};

/// The class with the largest score among 1 .. scores.size()-1 (the object classes),
/// the lowest such class on ties; 0 when every object-class score is 0 or there is none.
int argmaxObjectClass(const std::vector<double>& scores);

}  // namespace hf::eval
