#pragma once
// Level kernels written once for both backends (LevelCPU.cpp, LevelCUDA.cu).

#include <cstdint>

#include "forest/LevelBackend.h"
#include "forest/SplitKernels.h"
#include "forest/TrainingSample.h"
#include "hf/core/ParallelFor.h"
#include "hf/core/Random.h"
#include "hf/forest/Feature.h"
#include "hf/forest/TreeModel.h"

namespace hf::forest::detail {

/// Threshold t of node a is the response of a random sample of the node (the same
/// samples for every feature), drawn from CounterRng(seed, stream, node·T + t): here the
/// sample of each (node, threshold), once per chunk rather than once per feature.
template <Backend B>
void thresholdSamplesImpl(const NodeSegment* nodes,  // [A]
                          std::int64_t* picks,       // [A, T] sample indices
                          int A, int T, std::uint64_t seed, std::uint32_t stream) {
  parallelFor<B>(std::int64_t(A) * T, [=] HF_HD(std::int64_t i) {
    const int t = int(i % T), a = int(i / T);
    const NodeSegment node = nodes[a];
    CounterRng rng(seed, stream, std::uint64_t(node.node) * std::uint64_t(T) + std::uint64_t(t));
    picks[i] = node.begin + std::int64_t(rng.below(std::uint32_t(node.count)));
  });
}

/// The thresholds [A, F, T] of the picked samples whose images are in the batch.
template <Backend B>
void thresholdResponsesImpl(const FeatureImagesView* views,   // [imageCount]
                            int firstImage, int imageCount,
                            const TrainingSample* samples,    // [samples]
                            const Feature* features,          // [F]
                            const std::int64_t* picks,        // [A, T] from thresholdSamplesImpl
                            float* thresholds,                // [A, F, T]
                            int A, int F, int T) {
  parallelFor<B>(std::int64_t(A) * T * F, [=] HF_HD(std::int64_t i) {
    const int f = int(i % F);
    const std::int64_t at = i / F;
    const int a = int(at / T), t = int(at % T);
    const TrainingSample sample = samples[picks[at]];
    const int local = sample.image - firstImage;
    if (local < 0 || local >= imageCount) return;
    thresholds[(std::int64_t(a) * F + f) * T + t] =
        featureResponse(views[local], features[f], sample.x, sample.y, sample.depth);
  });
}

/// out[i] = in[source[i]]: the trainer's partition of a level, applied to a backend's samples.
template <Backend B>
void permuteSamplesImpl(const TrainingSample* in,     // [n]
                        const std::int32_t* source,   // [n] a permutation of [0, n)
                        TrainingSample* out,          // [n]
                        std::int64_t n) {
  parallelFor<B>(n, [=] HF_HD(std::int64_t i) { out[i] = in[source[i]]; });
}

template <Backend B>
void sortThresholdsImpl(float* thresholds,  // [A, F, T]
                        std::int64_t pairs, int T) {
  parallelFor<B>(pairs, [=] HF_HD(std::int64_t i) { sortThresholds(thresholds + i * T, T); });
}

template <Backend B>
void bestSplitsImpl(const std::int64_t* hist,        // [A, F, T+1, stride]
                    const float* thresholds,         // [A, F, T]
                    const std::uint8_t* objective,   // [A]
                    std::uint8_t which,
                    double* scratch,                 // [A, F, T]
                    SplitCandidate* out,             // [A, F]
                    std::int64_t pairs, int F, ScoreSettings s) {
  parallelFor<B>(pairs, [=] HF_HD(std::int64_t i) {
    const int a = int(i / F);
    if (objective[a] != which) return;
    const int T = s.thresholds;
    double score = 0.0;
    const int t = bestThreshold(hist + i * (T + 1) * s.stride, thresholds + i * T, which == kOffsetObjective, s,
                                scratch + i * T, score);
    SplitCandidate c;
    c.score = score;
    c.threshold = t;
    c.value = t >= 0 ? thresholds[i * T + t] : 0.0f;
    out[i] = c;
  });
}

/// Whether candidate `a` of feature `fa` beats `b` of feature `fb`: a valid candidate
/// (a threshold, a score that is not NaN) beats an invalid one, a higher score a lower,
/// and of equal scores the lower feature index wins. A strict order, so every reduction
/// of a node's candidates (a sequential scan on the CPU, a tree in a GPU block) chooses
/// the same one: the first feature of the highest score, as a scan in feature order.
HF_HD_INLINE bool betterSplit(const SplitCandidate& a, int fa, const SplitCandidate& b, int fb) {
  const bool validA = fa >= 0 && a.threshold >= 0 && a.score == a.score;
  const bool validB = fb >= 0 && b.threshold >= 0 && b.score == b.score;
  if (!validA) return false;
  if (!validB) return true;
  return a.score > b.score || (a.score == b.score && fa < fb);
}

/// The best of a node's F candidates, scanned in feature order.
HF_HD_INLINE NodeSplit bestOfNode(const SplitCandidate* candidates /* [F] */, int F) {
  NodeSplit best;
  for (int f = 0; f < F; ++f)
    if (betterSplit(candidates[f], f, best.split, best.feature)) {
      best.split = candidates[f];
      best.feature = f;
    }
  return best;
}

template <Backend B>
void splitFlagsImpl(const FeatureImagesView* views,  // [imageCount]
                    int firstImage, int imageCount,
                    const TrainingSample* samples,   // [n]
                    const std::int32_t* activeNode,  // [n]
                    const Feature* nodeFeature,      // [A]
                    const float* nodeThreshold,      // [A]
                    std::uint8_t* flags,             // [n]
                    std::int64_t n) {
  parallelFor<B>(n, [=] HF_HD(std::int64_t i) {
    const int a = activeNode[i];
    if (a < 0) return;
    const TrainingSample s = samples[i];
    const int local = s.image - firstImage;
    if (local < 0 || local >= imageCount) return;
    flags[i] = goesLeft(featureResponse(views[local], nodeFeature[a], s.x, s.y, s.depth), nodeThreshold[a]) ? 1 : 0;
  });
}

template <Backend B>
void traverseImpl(const FeatureImagesView* views,  // [imageCount]
                  int firstImage, int imageCount,
                  TreeView tree,
                  const TrainingSample* samples,   // [n]
                  std::int32_t* reached,           // [n]
                  std::int64_t n) {
  parallelFor<B>(n, [=] HF_HD(std::int64_t i) {
    const TrainingSample s = samples[i];
    const int local = s.image - firstImage;
    if (local < 0 || local >= imageCount) return;
    reached[i] = traverse(tree, views[local], s.x, s.y, s.depth, 1 << 30);
  });
}

/// Adds one sample to bin `bin` of a (node, feature) histogram (plain adds: CPU).
HF_HD_INLINE void addToHistogram(const TrainingSample& s, int bin, std::int64_t* hist,  // [T+1, stride]
                                 int classCount, int stride, bool relaxed) {
  std::int64_t* h = hist + std::int64_t(bin) * stride;
  h[s.label] += 1;
  if (s.label > 0) {
    const int g = relaxed ? s.label - 1 : 0;
    std::int64_t* o = h + classCount + 4 * g;
    const std::int64_t x = s.offset[0], y = s.offset[1], z = s.offset[2];
    o[0] += x;
    o[1] += y;
    o[2] += z;
    o[3] += x * x + y * y + z * z;
  }
}

}  // namespace hf::forest::detail
