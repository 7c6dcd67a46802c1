// The CPU level backend: the shared kernels over host memory, and a cache-friendly
// histogram loop (all samples of a chunk ordered by image and row, blocks of features
// inner, so one image's planes stay in cache while every feature of the block reads them).

#include <algorithm>

#include "forest/LevelBackend.h"
#include "forest/LevelKernelsImpl.h"

namespace hf::forest::detail {

namespace {

constexpr int kFeatureBlock = 64;

struct Query {
  TrainingSample sample;
  float inverseDepth;  ///< exact::div(1, depth), as featureResponse computes it
  std::int32_t node;   ///< chunk node
};

class CpuLevelBackend final : public LevelBackend {
 public:
  std::size_t histogramBudgetBytes() const override { return std::size_t(256) << 20; }
  std::int64_t maxPieceSamples() const override { return std::int64_t(1) << 40; }
  void setXlnxTable(const std::vector<double>& table) override { xlnx_ = table; }
  void setSamples(const std::vector<TrainingSample>& samples) override { samples_ = &samples; }
  void setFeatures(const std::vector<Feature>& features) override { features_ = features; }
  void setImages(const std::vector<FeatureImagesView>& views, int firstImage) override {
    views_ = views;
    firstImage_ = firstImage;
  }

  void beginChunk(const std::vector<NodeSegment>& nodes, const LevelSettings& settings) override {
    nodes_ = nodes;
    settings_ = settings;
    const std::size_t pairs = nodes.size() * std::size_t(settings.featureCount);
    thresholds_.assign(pairs * std::size_t(settings.thresholds), 0.0f);
    hist_.assign(pairs * std::size_t(settings.thresholds + 1) * std::size_t(settings.stride), 0);
  }

  void thresholdResponses() override {
    thresholdResponsesImpl<Backend::Cpu>(views_.data(), firstImage_, int(views_.size()), samples_->data(),
                                         features_.data(), nodes_.data(), thresholds_.data(), int(nodes_.size()),
                                         settings_.featureCount, settings_.thresholds, settings_.seed,
                                         settings_.thresholdStream);
  }
  void sortThresholds() override {
    sortThresholdsImpl<Backend::Cpu>(thresholds_.data(), std::int64_t(nodes_.size()) * settings_.featureCount,
                                     settings_.thresholds);
  }

  void accumulate(const std::vector<HistogramPiece>& pieces) override {
    const int F = settings_.featureCount, T = settings_.thresholds, stride = settings_.stride;
    const int C = settings_.classCount;
    const bool relaxed = settings_.relaxed;
    const TrainingSample* samples = samples_->data();
    const Feature* features = features_.data();
    const FeatureImagesView* views = views_.data();
    const float* thresholds = thresholds_.data();
    std::int64_t* hist = hist_.data();
    const int first = firstImage_;

    // Every sample of every piece, image-major and by row within an image, so that one
    // image's integral planes (and the rows around the current sample) stay in cache
    // while a task walks its samples. The histograms are integer sums, so the order
    // changes no bit of the result.
    std::int64_t n = 0;
    for (const HistogramPiece& p : pieces) n += p.end - p.begin;
    order_.resize(std::size_t(n));
    {
      std::size_t k = 0;
      for (const HistogramPiece& p : pieces)
        for (std::int32_t i = p.begin; i < p.end; ++i) {
          const TrainingSample& s = samples[i];
          const std::uint64_t key = (std::uint64_t(std::uint32_t(s.image - first)) << 32) |
                                    (std::uint64_t(std::uint16_t(s.y)) << 16) | std::uint64_t(std::uint16_t(s.x));
          order_[k++] = OrderEntry{key, i, p.chunkNode};
        }
      std::sort(order_.begin(), order_.end(), [](const OrderEntry& a, const OrderEntry& b) {
        return a.key != b.key ? a.key < b.key : a.sample < b.sample;
      });
    }
    queries_.resize(std::size_t(n));
    for (std::int64_t k = 0; k < n; ++k) {
      const OrderEntry& e = order_[std::size_t(k)];
      const TrainingSample& s = samples[e.sample];
      Query q;
      q.sample = s;
      q.inverseDepth = exact::div(1.0f, s.depth);
      q.node = e.node;
      queries_[std::size_t(k)] = q;
    }
    const Query* queries = queries_.data();

    // One task per block of features: it owns those features' histograms of every node,
    // so no two threads write the same entry (no atomics, no merge).
    const int blocks = (F + kFeatureBlock - 1) / kFeatureBlock;
#pragma omp parallel for schedule(dynamic, 1)
    for (int block = 0; block < blocks; ++block) {
      const int f0 = block * kFeatureBlock, f1 = std::min(F, f0 + kFeatureBlock);
      for (std::int64_t k = 0; k < n; ++k) {
        const Query& q = queries[k];
        const TrainingSample& s = q.sample;
        const FeatureImagesView& view = views[s.image - first];
        const std::int64_t pairBase = std::int64_t(q.node) * F;
        for (int f = f0; f < f1; ++f) {
          const std::int64_t pair = pairBase + f;
          const float theta = featureResponseInverseDepth(view, features[f], s.x, s.y, q.inverseDepth);
          const int bin = responseBin(theta, thresholds + pair * T, T);
          addToHistogram(s, bin, hist + pair * (T + 1) * stride, C, stride, relaxed);
        }
      }
    }
  }

  void bestSplits(const std::vector<std::uint8_t>& objective, std::uint8_t which,
                  std::vector<SplitCandidate>& out) override {
    const std::int64_t pairs = std::int64_t(nodes_.size()) * settings_.featureCount;
    out.resize(std::size_t(pairs));
    scratch_.resize(std::size_t(pairs) * std::size_t(settings_.thresholds));
    bestSplitsImpl<Backend::Cpu>(hist_.data(), thresholds_.data(), objective.data(), which, scratch_.data(),
                                 out.data(), pairs, settings_.featureCount, scoreSettings());
  }

  void splitFlags(const std::vector<std::int32_t>& activeNodeOfSample, const std::vector<Feature>& nodeFeature,
                  const std::vector<float>& nodeThreshold, int imageCount, std::vector<std::uint8_t>& flags) override {
    splitFlagsImpl<Backend::Cpu>(views_.data(), firstImage_, imageCount, samples_->data(), activeNodeOfSample.data(),
                                 nodeFeature.data(), nodeThreshold.data(), flags.data(),
                                 std::int64_t(samples_->size()));
  }

  void traverse(const Tree& tree, const std::vector<TrainingSample>& samples, int imageCount,
                std::vector<std::int32_t>& reached) override {
    traverseImpl<Backend::Cpu>(views_.data(), firstImage_, imageCount, tree.view(), samples.data(), reached.data(),
                               std::int64_t(samples.size()));
  }

 private:
  ScoreSettings scoreSettings() const {
    ScoreSettings s;
    s.classCount = settings_.classCount;
    s.thresholds = settings_.thresholds;
    s.stride = settings_.stride;
    s.offsetGroups = settings_.offsetGroups;
    s.relaxed = settings_.relaxed;
    s.backgroundWeight = settings_.backgroundWeight;
    s.xlnxTable = xlnx_.data();
    s.xlnxTableSize = std::int64_t(xlnx_.size());
    return s;
  }

  std::vector<double> xlnx_;
  const std::vector<TrainingSample>* samples_ = nullptr;
  std::vector<Feature> features_;
  std::vector<FeatureImagesView> views_;
  int firstImage_ = 0;
  std::vector<NodeSegment> nodes_;
  LevelSettings settings_;
  std::vector<float> thresholds_;
  std::vector<std::int64_t> hist_;
  std::vector<double> scratch_;

  struct OrderEntry {
    std::uint64_t key;    ///< (image, y, x)
    std::int32_t sample;  ///< index into the samples
    std::int32_t node;    ///< chunk node
  };
  std::vector<OrderEntry> order_;
  std::vector<Query> queries_;
};

}  // namespace

std::unique_ptr<LevelBackend> makeCpuLevelBackend() { return std::make_unique<CpuLevelBackend>(); }

}  // namespace hf::forest::detail
