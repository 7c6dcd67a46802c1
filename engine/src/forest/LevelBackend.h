#pragma once
// The per-level work of the trainer behind one interface, implemented for the CPU
// (LevelCPU.cpp) and CUDA (LevelCUDA.cu) over the shared kernels of
// LevelKernelsImpl.h / SplitKernels.h. The host side (Trainer.cpp) owns the samples,
// the tree and every decision; a backend evaluates responses, histograms and scores
// in its own memory.

#include <cstdint>
#include <memory>
#include <vector>

#include "forest/TrainingSample.h"
#include "hf/core/Device.h"
#include "hf/forest/Feature.h"
#include "hf/forest/TreeModel.h"

namespace hf::forest::detail {

/// A node being split: its samples are [begin, begin + count) of the sample array.
struct NodeSegment {
  std::int64_t begin = 0;
  std::int64_t count = 0;
  std::int32_t node = 0;  ///< index in the tree (keys the random thresholds)
};

/// Samples [begin, end) of chunk node `chunkNode` whose images are in the current batch.
struct HistogramPiece {
  std::int32_t chunkNode = 0;
  std::int32_t begin = 0, end = 0;
};

struct SplitCandidate {
  double score = 0.0;
  std::int32_t threshold = -1;  ///< index into the sorted thresholds; -1 = none
  float value = 0.0f;           ///< the threshold
};

/// A node's chosen split: its best candidate over the level's features.
struct NodeSplit {
  SplitCandidate split;
  std::int32_t feature = -1;  ///< index into the level's features; -1 = no feature splits the node
};

struct LevelSettings {
  int featureCount = 0;
  int thresholds = 0;
  int classCount = 0;
  int stride = 0;
  int offsetGroups = 1;
  bool relaxed = false;
  double backgroundWeight = 0.0;
  std::uint64_t seed = 0;
  std::uint32_t thresholdStream = 0;
};

inline constexpr std::uint8_t kClassObjective = 0;
inline constexpr std::uint8_t kOffsetObjective = 1;

/// int64 entries per histogram bin.
inline int histogramStride(int classCount, int offsetGroups) { return classCount + 4 * offsetGroups; }

class LevelBackend {
 public:
  virtual ~LevelBackend() = default;
  /// Bytes the histograms of one chunk may take.
  virtual std::size_t histogramBudgetBytes() const = 0;
  /// Largest piece of samples one histogram work item takes (CUDA blocks; CPU: no limit).
  virtual std::int64_t maxPieceSamples() const = 0;
  /// The n·ln n table for the scores.
  virtual void setXlnxTable(const std::vector<double>& table) = 0;

  /// The tree's samples (once per tree; the backend keeps its own copy, resident on a GPU).
  virtual void setSamples(const std::vector<TrainingSample>& samples) = 0;
  /// After a level's partition: sample i becomes the former sample source[i] (the
  /// trainer applies the same permutation to its own array).
  virtual void permuteSamples(const std::vector<std::int32_t>& source) = 0;
  virtual void setFeatures(const std::vector<Feature>& features) = 0;
  /// The images of the current batch (views in this backend's memory): sample.image − firstImage indexes them.
  virtual void setImages(const std::vector<FeatureImagesView>& views, int firstImage) = 0;

  /// Starts a chunk of nodes: thresholds and histograms sized and zeroed.
  virtual void beginChunk(const std::vector<NodeSegment>& nodes, const LevelSettings& settings) = 0;
  /// Responses of the chunk's threshold samples that lie in the current batch.
  virtual void thresholdResponses() = 0;
  /// Sorts every (node, feature)'s thresholds.
  virtual void sortThresholds() = 0;
  /// Adds the pieces' samples (all in the current batch) to the histograms.
  virtual void accumulate(const std::vector<HistogramPiece>& pieces) = 0;
  /// Best threshold per (chunk node, feature) into `out` [nodes, featureCount], for the
  /// nodes whose objective equals `which` (kClassObjective or kOffsetObjective).
  virtual void bestSplits(const std::vector<std::uint8_t>& objective, std::uint8_t which,
                          std::vector<SplitCandidate>& out) = 0;
  /// The best split of each chunk node whose objective equals `which` into `out` [nodes]
  /// (other nodes' entries are kept): bestSplits' candidates reduced over the features
  /// by betterSplit, in the backend's memory (a GPU sends one candidate per node back).
  virtual void bestNodeSplits(const std::vector<std::uint8_t>& objective, std::uint8_t which,
                              std::vector<NodeSplit>& out) = 0;

  /// Split flags (1 = left) of the samples with an active node whose image is in the batch.
  virtual void splitFlags(const std::vector<std::int32_t>& activeNodeOfSample,  // [samples], -1 = none
                          const std::vector<Feature>& nodeFeature, const std::vector<float>& nodeThreshold,
                          int imageCount, std::vector<std::uint8_t>& flags) = 0;
  /// Node reached (to the leaves) by each sample whose image is in the batch.
  virtual void traverse(const Tree& tree, const std::vector<TrainingSample>& samples, int imageCount,
                        std::vector<std::int32_t>& reached) = 0;
};

/// Bytes of response rows the CPU histogram pass holds at a time (a pass over more
/// samples runs in segments of this size; any size gives the same histograms). When a
/// level's rows fit (Fast: 600,000 samples × 256 features, 614 MB), they are kept until
/// its split flags, which read the chosen feature's response back instead of computing it.
inline constexpr std::size_t kCpuResponseBudgetBytes = std::size_t(1) << 30;

/// `simd`: phase 1 in AVX2 where the CPU has it (bit-identical; false forces the scalar kernel, for tests).
std::unique_ptr<LevelBackend> makeCpuLevelBackend(std::size_t responseBudgetBytes = kCpuResponseBudgetBytes,
                                                  bool simd = true);
std::unique_ptr<LevelBackend> makeCudaLevelBackend(const Device& device);

}  // namespace hf::forest::detail

namespace hf::forest::detail {
/// Bytes of GPU memory the image cache may use on `device` (CUDA builds only).
std::size_t cudaCacheBudget(const Device& device);
}  // namespace hf::forest::detail
