// The CPU level backend: the shared kernels over host memory, and a cache-friendly
// histogram loop in two phases: responses of every feature per sample, the samples
// ordered by image and 64×64 tile (one image's planes stay in cache), then binning per node and
// block of features (that node's thresholds and histograms stay in cache). Both phases
// and the threshold responses run 8 features at a time in AVX2 where the CPU has it
// (ResponsesSimd.h, BinsSimd.h: the scalar kernels' bits), the scalar kernels otherwise.

#include <omp.h>

#include <algorithm>
#include <cstdlib>
#include <memory>

#include "forest/BinsSimd.h"
#include "forest/LevelBackend.h"
#include "forest/LevelKernelsImpl.h"
#include "forest/ResponsesSimd.h"
#include "hf/forest/FeatureImages.h"

namespace hf::forest::detail {

namespace {

/// Features per histogram task of phase 2 (their histograms of one node stay in L2).
constexpr int kFeatureBlock = 64;

/// What a sample adds to a histogram bin, computed once per sample rather than per feature.
struct HistogramSample {
  std::int32_t label;
  std::int32_t group;  ///< offset group (relaxed: label − 1), −1 for background
  std::int64_t x, y, z, squares;
};

HistogramSample histogramSample(const TrainingSample& s, bool relaxed) {
  HistogramSample h;
  h.label = s.label;
  h.group = s.label > 0 ? (relaxed ? s.label - 1 : 0) : -1;
  h.x = s.offset[0];
  h.y = s.offset[1];
  h.z = s.offset[2];
  h.squares = h.x * h.x + h.y * h.y + h.z * h.z;
  return h;
}

/// Adds one sample to a histogram bin (the sums of LevelKernelsImpl.h's addToHistogram).
inline void addSample(const HistogramSample& s, std::int64_t* bin,  // [stride]
                      int classCount) {
  bin[s.label] += 1;
  if (s.group >= 0) {
    std::int64_t* o = bin + classCount + 4 * s.group;
    o[0] += s.x;
    o[1] += s.y;
    o[2] += s.z;
    o[3] += s.squares;
  }
}

/// addSample's sums as one bin's entries [stride] (zero elsewhere), for addBinsWide.
inline void sampleDelta(const HistogramSample& s, int classCount, std::int64_t* delta) {
  delta[s.label] = 1;
  if (s.group >= 0) {
    std::int64_t* o = delta + classCount + 4 * s.group;
    o[0] = s.x;
    o[1] = s.y;
    o[2] = s.z;
    o[3] = s.squares;
  }
}

/// Host memory whose contents are rewritten before they are read: neither zeroed nor
/// copied when it grows, and in blocks advised for huge pages (allocatePlaneMemory). The
/// histograms (up to 256 MiB) and response rows (128 MiB) in 4 KB pages, zeroed by the
/// vector first, were ~30 % of a 1-tree run's page faults.
template <class T>
class ScratchBlock {
 public:
  /// At least n elements (former contents lost when it grows).
  T* reserve(std::size_t n) {
    if (n > capacity_) {
      memory_.reset();
      memory_.reset(static_cast<T*>(allocatePlaneMemory(n * sizeof(T))));
      capacity_ = n;
    }
    return memory_.get();
  }
  T* data() const { return memory_.get(); }

 private:
  struct Free {
    void operator()(T* p) const { freePlaneMemory(p); }
  };
  std::unique_ptr<T, Free> memory_;
  std::size_t capacity_ = 0;
};

/// A pixel's (64×64 tile, row, column) order within an image.
inline std::uint32_t tileKey(std::int16_t sx, std::int16_t sy) {
  const std::uint32_t x = std::uint16_t(sx), y = std::uint16_t(sy);
  return ((y >> 6) << 21) | ((x >> 6) << 12) | ((y & 63) << 6) | (x & 63);
}

/// Sorts `entries` by (image, key, sample): a counting sort by image (`imageOf(entry)` in
/// [0, images)), then each image's run by (key, sample) in parallel — the order of one
/// global sort without its serial time. `scratch` is the counting sort's buffer (kept by
/// the caller so its memory is not fresh at every level). Returns where each image's run
/// starts, [images + 1].
template <class Entry, class ImageOf>
std::vector<std::int64_t> sortByImage(std::vector<Entry>& entries, std::vector<Entry>& scratch, std::size_t images,
                                      ImageOf imageOf) {
  std::vector<std::int64_t> start(images + 1, 0);
  for (const Entry& e : entries) ++start[std::size_t(imageOf(e)) + 1];
  for (std::size_t b = 0; b < images; ++b) start[b + 1] += start[b];
  scratch.resize(entries.size());
  {
    std::vector<std::int64_t> next(start.begin(), start.end() - 1);
    for (const Entry& e : entries) scratch[std::size_t(next[std::size_t(imageOf(e))]++)] = e;
  }
  entries.swap(scratch);
  const long count = long(images);
#pragma omp parallel for schedule(dynamic, 1)
  for (long b = 0; b < count; ++b)
    std::sort(entries.begin() + start[std::size_t(b)], entries.begin() + start[std::size_t(b) + 1],
              [](const Entry& x, const Entry& y) { return x.key != y.key ? x.key < y.key : x.sample < y.sample; });
  return start;
}

class CpuLevelBackend final : public LevelBackend {
 public:
  CpuLevelBackend(std::size_t responseBudgetBytes, bool simd)
      : responseBudgetBytes_(responseBudgetBytes), simd_(simd && cpuHasSimdResponses() && cpuHasSimdBins()) {}
  std::size_t histogramBudgetBytes() const override { return std::size_t(256) << 20; }
  std::int64_t maxPieceSamples() const override { return std::int64_t(1) << 40; }
  void setXlnxTable(const std::vector<double>& table) override { xlnx_ = table; }
  void setSamples(const std::vector<TrainingSample>& samples) override {
    samples_ = samples;
    rowPass_.assign(samples_.size(), -1);
    rowAt_.resize(samples_.size());
    forgetRows();
  }
  void permuteSamples(const std::vector<std::int32_t>& source) override {
    // The same kernel as the CUDA backend's, so the trainer's permutation is checked here too.
    permuted_.resize(samples_.size());
    permuteSamplesImpl<Backend::Cpu>(samples_.data(), source.data(), permuted_.data(), std::int64_t(samples_.size()));
    samples_.swap(permuted_);
    forgetRows();  // rowAt_ is indexed by the former sample order
  }
  void setFeatures(const std::vector<Feature>& features) override {
    forgetRows();  // a new level: the kept rows hold the former features' responses
    features_ = features;
    if (simd_) lanes_ = makeFeatureLanes(features);
    maxPixelMetres_ = 0;
    for (const Feature& f : features)
      for (const int v :
           {f.offset1x, f.offset1y, f.region1x, f.region1y, f.offset2x, f.offset2y, f.region2x, f.region2y})
        maxPixelMetres_ = std::max(maxPixelMetres_, std::abs(v));
  }
  void setImages(const std::vector<FeatureImagesView>& views, int firstImage) override {
    views_ = views;
    firstImage_ = firstImage;
  }

  void beginChunk(const std::vector<NodeSegment>& nodes, const LevelSettings& settings) override {
    nodes_ = nodes;
    settings_ = settings;
    const std::size_t pairs = nodes.size() * std::size_t(settings.featureCount);
    thresholds_.assign(pairs * std::size_t(settings.thresholds), 0.0f);
    // Not zeroed here: each phase-2 task zeroes the entries it owns in the chunk's first
    // pass (in parallel, and just before it adds to them; a serial memset of up to 256 MiB
    // per chunk, page faults included, was ~10 % of a profile with the other thread idle).
    histSize_ = pairs * std::size_t(settings.thresholds + 1) * std::size_t(settings.stride);
    hist_.reserve(histSize_);
    histZeroed_ = false;
    picks_.resize(nodes.size() * std::size_t(settings.thresholds));
    thresholdSamplesImpl<Backend::Cpu>(nodes_.data(), picks_.data(), int(nodes_.size()), settings.thresholds,
                                       settings.seed, settings.thresholdStream);
  }

  void thresholdResponses() override {
    if (simd_) {  // thresholdResponsesImpl's responses (the same bits), a picked sample's F features at once
      const int F = settings_.featureCount, T = settings_.thresholds;
      const std::int64_t picks = std::int64_t(nodes_.size()) * T;
#pragma omp parallel
      {
        std::vector<float> row(static_cast<std::size_t>(F));
#pragma omp for schedule(dynamic, 16)
        for (std::int64_t at = 0; at < picks; ++at) {
          const TrainingSample& s = samples_[std::size_t(picks_[std::size_t(at)])];
          const int local = s.image - firstImage_;
          if (local < 0 || local >= int(views_.size())) continue;
          sampleResponsesSimd(lanes_, views_[std::size_t(local)], s.x, s.y, exact::div(1.0f, s.depth), row.data(),
                              lanes_.padded, lanes_.padded);
          const std::int64_t a = at / T, t = at % T;
          for (int f = 0; f < F; ++f) thresholds_[std::size_t((a * F + f) * T + t)] = row[std::size_t(f)];
        }
      }
      return;
    }
    thresholdResponsesImpl<Backend::Cpu>(views_.data(), firstImage_, int(views_.size()), samples_.data(),
                                         features_.data(), picks_.data(), thresholds_.data(), int(nodes_.size()),
                                         settings_.featureCount, settings_.thresholds);
  }
  void sortThresholds() override {
    sortThresholdsImpl<Backend::Cpu>(thresholds_.data(), std::int64_t(nodes_.size()) * settings_.featureCount,
                                     settings_.thresholds);
  }

  void accumulate(const std::vector<HistogramPiece>& pieces) override {
    const int F = settings_.featureCount, T = settings_.thresholds, stride = settings_.stride;
    const int C = settings_.classCount;
    const bool relaxed = settings_.relaxed;
    const TrainingSample* samples = samples_.data();
    const Feature* features = features_.data();
    const FeatureImagesView* views = views_.data();
    const float* thresholds = thresholds_.data();
    std::int64_t* hist = hist_.data();
    const int first = firstImage_;
    const int A = int(nodes_.size());

    // Every sample of every piece, image-major and by tile within an image, so that one
    // image's integral planes (and the pixels around the current samples) stay in cache
    // while phase 1 walks the samples. The histograms are integer sums, so the order
    // changes no bit of the result.
    // Where each piece's samples start in the pass (the pieces' order), for the parallel loops below.
    const long pieceCount = long(pieces.size());
    pieceAt_.resize(pieces.size() + 1);
    pieceAt_[0] = 0;
    for (std::size_t p = 0; p < pieces.size(); ++p) pieceAt_[p + 1] = pieceAt_[p] + (pieces[p].end - pieces[p].begin);
    const std::int64_t n = pieceAt_.back();
    const std::int64_t* pieceAt = pieceAt_.data();
    order_.resize(std::size_t(n));
    {
      OrderEntry* order = order_.data();
#pragma omp parallel for schedule(dynamic, 1)
      for (long p = 0; p < pieceCount; ++p) {
        const HistogramPiece& piece = pieces[std::size_t(p)];
        std::int64_t k = pieceAt[p];
        for (std::int32_t i = piece.begin; i < piece.end; ++i) {
          const TrainingSample& s = samples[i];
          // (image, 64×64 tile, row, column): a tile's plane neighbourhood (±60 pixels at 1 m)
          // mostly stays in L2 while its samples are evaluated (a harness: ~10 % off phase 1).
          const std::uint64_t key = (std::uint64_t(std::uint32_t(s.image - first)) << 32) | tileKey(s.x, s.y);
          order[k++] = OrderEntry{key, i, piece.chunkNode};
        }
      }
      sortByImage(order_, sorted_, views_.size(), [](const OrderEntry& e) { return e.key >> 32; });
    }

    // Two phases per segment of the ordered samples, so the response rows fit a budget.
    // Phase 1 (image-major): every feature's response of each sample, into a row per
    // sample; the rows are placed grouped by chunk node. Phase 2 (node-major): each task
    // owns one node's histograms of a block of features and bins that node's rows, so the
    // thresholds and histograms it touches stay in cache (image-major binning touched a
    // different node's histograms with nearly every sample at deep levels), and no two
    // threads write the same entry (no atomics, no merge: the same trees for any thread count).
    //
    // Blocks of kFeatureBlock features (phase 2's tasks), smaller when there are too few
    // (node, block) tasks to keep every thread busy (the root level has one node). The
    // responses are stored block-major — [block, row, featureBlock] — so a phase-2 task
    // streams one contiguous array instead of 256 bytes of every 1 KB row.
    const std::int64_t minTasks = 2 * std::int64_t(omp_get_max_threads());
    int featureBlock = kFeatureBlock;
    while (featureBlock > 8 && std::int64_t(A) * ((F + featureBlock - 1) / featureBlock) < minTasks)
      featureBlock /= 2;
    const int blocks = (F + featureBlock - 1) / featureBlock;
    const std::int64_t rowWidth = std::int64_t(blocks) * featureBlock;  // floats per row, padded
    const std::int64_t capacity = reserveRows();
    const std::int64_t segment = std::max<std::int64_t>(1, capacity / rowWidth);
    for (std::int64_t s0 = 0; s0 < n; s0 += segment) {
      const std::int64_t s1 = std::min(n, s0 + segment), rows = s1 - s0;
      // The segment's rows follow the level's earlier passes (kept for the split flags);
      // when they do not fit, they overwrite them from the start.
      if (rowsUsed_ + rows * rowWidth > capacity) forgetRows();
      const std::int64_t base = rowsUsed_;
      rowsUsed_ += rows * rowWidth;
      const std::int64_t blockStride = rows * featureBlock;  // floats between blocks
      const std::int64_t pass = firstPass_ + std::int64_t(passes_.size());
      passes_.push_back(RowPass{featureBlock, blockStride});
      // Rows grouped by node: rowBegin_[a] .. rowBegin_[a + 1]; sample i's row (block 0)
      // starts at rowAt_[i].
      rowBegin_.assign(std::size_t(A) + 1, 0);
      if (rows == n)
        for (const HistogramPiece& p : pieces) rowBegin_[std::size_t(p.chunkNode) + 1] += p.end - p.begin;
      else
        for (std::int64_t k = s0; k < s1; ++k) ++rowBegin_[std::size_t(order_[std::size_t(k)].node) + 1];
      for (int a = 0; a < A; ++a) rowBegin_[std::size_t(a) + 1] += rowBegin_[std::size_t(a)];
      rowSample_.resize(std::size_t(rows));
      {
        std::vector<std::int64_t> next(rowBegin_.begin(), rowBegin_.end() - 1);
        auto place = [&](std::int32_t i, std::int32_t node) {
          const std::int64_t row = next[std::size_t(node)]++;
          rowAt_[std::size_t(i)] = base + row * featureBlock;
          rowPass_[std::size_t(i)] = pass;
          rowSample_[std::size_t(row)] = histogramSample(samples[i], relaxed);
        };
        if (rows == n) {  // the whole pass: a node's rows in sample order, as the split flags read them
          // Piece p's rows start where the node's earlier pieces end; then a piece per task.
          pieceRow_.resize(pieces.size());
          for (std::size_t p = 0; p < pieces.size(); ++p) {
            pieceRow_[p] = next[std::size_t(pieces[p].chunkNode)];
            next[std::size_t(pieces[p].chunkNode)] += pieces[p].end - pieces[p].begin;
          }
          const std::int64_t* pieceRow = pieceRow_.data();
          std::int64_t* rowAtOut = rowAt_.data();
          std::int64_t* rowPassOut = rowPass_.data();
          HistogramSample* rowSampleOut = rowSample_.data();
#pragma omp parallel for schedule(dynamic, 1)
          for (long p = 0; p < pieceCount; ++p) {
            const HistogramPiece& piece = pieces[std::size_t(p)];
            for (std::int32_t i = piece.begin; i < piece.end; ++i) {
              const std::int64_t row = pieceRow[p] + (i - piece.begin);
              rowAtOut[i] = base + row * featureBlock;
              rowPassOut[i] = pass;
              rowSampleOut[row] = histogramSample(samples[i], relaxed);
            }
          }
        } else {
          for (std::int64_t k = s0; k < s1; ++k) place(order_[std::size_t(k)].sample, order_[std::size_t(k)].node);
        }
      }
      float* responses = responses_.data() + base;
      const OrderEntry* order = order_.data() + s0;
      const std::int64_t* rowAt = rowAt_.data();
      float* allRows = responses_.data();
      // Every feature field is an integer in [-M, M] (M = boxRadius, 60 for the thesis), so
      // a table of scaleByDepth over [-M, M] per sample replaces 8 conversions per feature.
      const int M = maxPixelMetres_;
      const bool useTable = std::int64_t(2 * M + 1) <= std::int64_t(4) * F;
      const bool simd = simd_;
      const FeatureLanes& lanes = lanes_;
#pragma omp parallel
      {
        std::vector<int> table(useTable ? std::size_t(2 * M + 1) : 0);
        int* scaled = table.data() + M;  // scaled[v] = scaleByDepth(v, 1/d), v in [-M, M]
#pragma omp for schedule(dynamic, 64)
        for (std::int64_t k = 0; k < rows; ++k) {
          const TrainingSample& s = samples[order[k].sample];
          const FeatureImagesView& view = views[s.image - first];
          const float inverseDepth = exact::div(1.0f, s.depth);  // as featureResponse computes it
          float* out = allRows + rowAt[order[k].sample];  // feature f at out[(f / fb) · blockStride + f % fb]
          if (simd) {  // the same bits, 8 features at a time (ResponsesSimd.h)
            sampleResponsesSimd(lanes, view, s.x, s.y, inverseDepth, out, featureBlock, blockStride);
            continue;
          }
          if (useTable)
            for (int v = -M; v <= M; ++v) scaled[v] = scaleByDepth(v, inverseDepth);
          for (int f = 0; f < F; ++f) {
            const Feature& ft = features[f];
            out[std::int64_t(f / featureBlock) * blockStride + f % featureBlock] =
                useTable ? featureResponsePixels(view, ft, s.x, s.y, scaled[ft.offset1x], scaled[ft.offset1y],
                                                 scaled[ft.region1x], scaled[ft.region1y], scaled[ft.offset2x],
                                                 scaled[ft.offset2y], scaled[ft.region2x], scaled[ft.region2y])
                         : featureResponseInverseDepth(view, ft, s.x, s.y, inverseDepth);
          }
        }
      }

      const std::int64_t* rowBegin = rowBegin_.data();
      const HistogramSample* rowSample = rowSample_.data();
      const bool wideAdds = simd && stride <= kWideBinStride && cpuHasWideBins();
      const bool zero = !histZeroed_;  // the tasks cover every (node, feature): all entries
      histZeroed_ = true;
#pragma omp parallel
      {
        TransposedThresholds transposed;
        std::vector<int> bins(simd ? std::size_t(featureBlock + 16) : 0);  // padded to 16 lanes
#pragma omp for schedule(dynamic, 1)
        for (std::int64_t task = 0; task < std::int64_t(A) * blocks; ++task) {
          const int a = int(task / blocks), block = int(task % blocks);
          const int f0 = block * featureBlock, f1 = std::min(F, f0 + featureBlock);
          const std::int64_t pairBase = std::int64_t(a) * F;
          const float* blockResponses = responses + std::int64_t(block) * blockStride;
          if (zero)  // this task's entries, (pairBase + f0 .. f1) × (T + 1) bins × stride
            std::fill(hist + (pairBase + f0) * (T + 1) * stride, hist + (pairBase + f1) * (T + 1) * stride,
                      std::int64_t(0));
          if (simd) {  // the same bins, 8 features at a time (BinsSimd.h)
            transposed.assign(thresholds + (pairBase + f0) * T, f1 - f0, T);
            std::int64_t* blockHist = hist + (pairBase + f0) * (T + 1) * stride;
            for (std::int64_t row = rowBegin[a]; row < rowBegin[a + 1]; ++row) {
              responseBinsSimd(transposed, blockResponses + row * featureBlock, bins.data());
              const HistogramSample& hs = rowSample[row];
              if (wideAdds) {  // the same sums, one 8-lane add per feature
                std::int64_t delta[kWideBinStride] = {};
                sampleDelta(hs, C, delta);
                addBinsWide(delta, stride, blockHist, std::int64_t(T + 1) * stride, bins.data(), f1 - f0);
                continue;
              }
              for (int f = f0; f < f1; ++f)
                addSample(hs, hist + ((pairBase + f) * (T + 1) + bins[std::size_t(f - f0)]) * stride, C);
            }
            continue;
          }
          for (std::int64_t row = rowBegin[a]; row < rowBegin[a + 1]; ++row) {
            const float* r = blockResponses + row * featureBlock - f0;  // r[f], f in [f0, f1)
            const HistogramSample& hs = rowSample[row];
            for (int f = f0; f < f1; ++f) {
              const std::int64_t pair = pairBase + f;
              const int bin = responseBin(r[f], thresholds + pair * T, T);
              addSample(hs, hist + (pair * (T + 1) + bin) * stride, C);
            }
          }
        }
      }
    }
  }

  void bestSplits(const std::vector<std::uint8_t>& objective, std::uint8_t which,
                  std::vector<SplitCandidate>& out) override {
    zeroHistograms();  // when no pass had samples
    const std::int64_t pairs = std::int64_t(nodes_.size()) * settings_.featureCount;
    out.resize(std::size_t(pairs));
    scratch_.resize(std::size_t(pairs) * std::size_t(settings_.thresholds));
    bestSplitsImpl<Backend::Cpu>(hist_.data(), thresholds_.data(), objective.data(), which, scratch_.data(),
                                 out.data(), pairs, settings_.featureCount, scoreSettings());
  }

  void bestNodeSplits(const std::vector<std::uint8_t>& objective, std::uint8_t which,
                      std::vector<NodeSplit>& out) override {
    bestSplits(objective, which, candidates_);
    const int F = settings_.featureCount;
    out.resize(objective.size());
    const long A = long(objective.size());
#pragma omp parallel for schedule(static)
    for (long a = 0; a < A; ++a)
      if (objective[std::size_t(a)] == which) out[std::size_t(a)] = bestOfNode(candidates_.data() + a * F, F);
  }

  void splitFlags(const std::vector<std::int32_t>& activeNodeOfSample, const std::vector<Feature>& nodeFeature,
                  const std::vector<float>& nodeThreshold, int imageCount, std::vector<std::uint8_t>& flags) override {
    // The shared kernel over the samples to split, image by image and in (tile, row,
    // column) order within an image, as phase 1 walks them (a counting sort by image, then
    // a parallel sort per image). In sample order every node's samples ran through every
    // image, and by image alone each node's few samples per image still jumped across its
    // planes (~180 ns a response in a profile, against ~8 in phase 1). Then the flags go
    // back in sample order.
    //
    // Most samples need none of that: their responses to every feature of the level are
    // still in the histogram pass's rows (when the level's rows fit the response budget),
    // so the chosen feature's response is read back — the same bits as the kernel's, as
    // phase 1 computes the kernel's responses. Only samples without a kept row, or nodes
    // whose feature is not one of the level's, go through the kernel.
    const std::int64_t n = std::int64_t(samples_.size());
    const int A = int(nodeFeature.size());
    std::vector<int> featureOf(static_cast<std::size_t>(A), -1);  // index in features_, −1: none
    for (int a = 0; a < A; ++a)
      for (int f = 0; f < int(features_.size()); ++f)
        if (features_[std::size_t(f)] == nodeFeature[std::size_t(a)]) {
          featureOf[std::size_t(a)] = f;
          break;
        }
    const float* kept = responses_.data();
    // The kept response of sample i's feature, or null (i active, its image in the batch).
    auto keptResponse = [&](std::int64_t i) -> const float* {
      const int f = featureOf[std::size_t(activeNodeOfSample[std::size_t(i)])];
      const std::int64_t pass = rowPass_[std::size_t(i)];
      if (f < 0 || pass < firstPass_) return nullptr;
      const RowPass& r = passes_[std::size_t(pass - firstPass_)];
      return kept + rowAt_[std::size_t(i)] + std::int64_t(f / r.featureBlock) * r.blockStride + f % r.featureBlock;
    };
    auto inBatch = [&](std::int64_t i) {
      const int local = samples_[std::size_t(i)].image - firstImage_;
      return activeNodeOfSample[std::size_t(i)] >= 0 && local >= 0 && local < imageCount;
    };
    std::int64_t recompute = 0;
#pragma omp parallel for schedule(static) reduction(+ : recompute)
    for (std::int64_t i = 0; i < n; ++i) {
      if (!inBatch(i)) continue;
      if (const float* theta = keptResponse(i))
        flags[std::size_t(i)] = goesLeft(*theta, nodeThreshold[std::size_t(activeNodeOfSample[std::size_t(i)])]) ? 1 : 0;
      else
        ++recompute;
    }
    if (recompute == 0) return;
    // Members, so that their memory is not fresh (page faults) at every level.
    std::vector<SplitEntry>& entries = splitEntries_;
    entries.clear();
    for (std::int64_t i = 0; i < n; ++i) {
      const TrainingSample& s = samples_[std::size_t(i)];
      if (inBatch(i) && !keptResponse(i)) entries.push_back(SplitEntry{tileKey(s.x, s.y), std::int32_t(i)});
    }
    const std::int64_t m = std::int64_t(entries.size());
    const std::vector<std::int64_t> start =
        sortByImage(entries, splitScratch_, std::size_t(imageCount),
                    [&](const SplitEntry& e) { return samples_[std::size_t(e.sample)].image - firstImage_; });
    std::vector<TrainingSample>& sorted = splitSamples_;
    std::vector<std::int32_t>& node = splitNodes_;
    sorted.resize(std::size_t(m));
    node.resize(std::size_t(m));
    const long images = long(imageCount);
#pragma omp parallel for schedule(dynamic, 1)
    for (long b = 0; b < images; ++b)
      for (std::int64_t k = start[std::size_t(b)]; k < start[std::size_t(b) + 1]; ++k) {
        const std::int32_t sample = entries[std::size_t(k)].sample;
        sorted[std::size_t(k)] = samples_[std::size_t(sample)];
        node[std::size_t(k)] = activeNodeOfSample[std::size_t(sample)];
      }
    std::vector<std::uint8_t>& sortedFlags = splitFlags_;
    sortedFlags.resize(std::size_t(m));
    splitFlagsImpl<Backend::Cpu>(views_.data(), firstImage_, imageCount, sorted.data(), node.data(), nodeFeature.data(),
                                 nodeThreshold.data(), sortedFlags.data(), m);
    for (std::int64_t k = 0; k < m; ++k) flags[std::size_t(entries[std::size_t(k)].sample)] = sortedFlags[std::size_t(k)];
  }

  void traverse(const Tree& tree, const std::vector<TrainingSample>& samples, int imageCount,
                std::vector<std::int32_t>& reached) override {
    traverseImpl<Backend::Cpu>(views_.data(), firstImage_, imageCount, tree.view(), samples.data(), reached.data(),
                               std::int64_t(samples.size()));
  }

 private:
  /// Floats of response rows the current level may keep, reserved at its first pass:
  /// every sample's row when they fit the budget (each sample is in at most one pass
  /// of a level), else the budget (at least one row).
  std::int64_t reserveRows() {
    if (rowCapacity_ > 0) return rowCapacity_;
    const std::int64_t widest = (std::int64_t(settings_.featureCount) + kFeatureBlock - 1) / kFeatureBlock * kFeatureBlock;
    rowCapacity_ = std::max(widest, std::min(std::int64_t(responseBudgetBytes_ / sizeof(float)),
                                             std::int64_t(samples_.size()) * widest));
    // Grown in steps of 32 MiB, so that a tree with a few more samples than the last one
    // does not allocate (and fault in) the whole block again.
    constexpr std::int64_t kStep = (std::int64_t(32) << 20) / std::int64_t(sizeof(float));
    responses_.reserve(std::size_t((rowCapacity_ + kStep - 1) / kStep * kStep));
    return rowCapacity_;
  }
  /// No kept row is valid any more (a new level, new samples, or rows overwritten); the
  /// next pass reserves again (a no-op unless more rows are needed).
  void forgetRows() {
    firstPass_ += std::int64_t(passes_.size());
    passes_.clear();
    rowsUsed_ = 0;
    rowCapacity_ = 0;
  }
  /// Zeroes the chunk's histograms unless a pass's tasks did.
  void zeroHistograms() {
    if (histZeroed_) return;
    std::int64_t* hist = hist_.data();
    const long pieces = long((histSize_ + kZeroPiece - 1) / kZeroPiece);
    const std::size_t size = histSize_;
#pragma omp parallel for schedule(static)
    for (long p = 0; p < pieces; ++p)
      std::fill(hist + std::size_t(p) * kZeroPiece, hist + std::min(size, std::size_t(p + 1) * kZeroPiece),
                std::int64_t(0));
    histZeroed_ = true;
  }
  static constexpr std::size_t kZeroPiece = std::size_t(1) << 16;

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

  std::size_t responseBudgetBytes_;
  bool simd_;           ///< phases 1 and 2 in AVX2 (present and not turned off)
  FeatureLanes lanes_;  ///< the features for it
  std::vector<double> xlnx_;
  std::vector<TrainingSample> samples_, permuted_;
  std::vector<Feature> features_;
  int maxPixelMetres_ = 0;  ///< largest |offset| or half-extent of any feature field
  std::vector<FeatureImagesView> views_;
  int firstImage_ = 0;
  std::vector<NodeSegment> nodes_;
  LevelSettings settings_;
  std::vector<std::int64_t> picks_;  ///< [nodes, thresholds] the samples of the thresholds
  std::vector<float> thresholds_;
  ScratchBlock<std::int64_t> hist_;  ///< [histSize_]
  std::vector<SplitCandidate> candidates_;  ///< bestNodeSplits' per-feature candidates
  std::size_t histSize_ = 0;
  bool histZeroed_ = true;  ///< the chunk's histograms are zero or hold its sums
  std::vector<double> scratch_;

  struct OrderEntry {
    std::uint64_t key;    ///< (image, tile, y, x)
    std::int32_t sample;  ///< index into the samples
    std::int32_t node;    ///< chunk node
  };
  std::vector<OrderEntry> order_, sorted_;
  struct SplitEntry {
    std::uint32_t key;    ///< tileKey within its image
    std::int32_t sample;  ///< index into the samples
  };
  std::vector<SplitEntry> splitEntries_, splitScratch_;  ///< splitFlags: the samples by (image, tile)
  std::vector<TrainingSample> splitSamples_;
  std::vector<std::int32_t> splitNodes_;
  std::vector<std::uint8_t> splitFlags_;
  std::vector<std::int64_t> rowBegin_;
  std::vector<std::int64_t> pieceAt_, pieceRow_;  ///< accumulate: each piece's first order entry / row
  std::vector<HistogramSample> rowSample_;
  /// The level's response rows, pass after pass: [block, row, featureBlock] per pass.
  ScratchBlock<float> responses_;
  std::int64_t rowCapacity_ = 0;  ///< floats of responses_ this level uses (0: not reserved yet)
  std::int64_t rowsUsed_ = 0;     ///< floats written by the level's kept passes
  struct RowPass {
    int featureBlock;
    std::int64_t blockStride;  ///< floats between the pass's blocks
  };
  std::vector<RowPass> passes_;  ///< the kept passes, numbered from firstPass_
  std::int64_t firstPass_ = 0;   ///< numbers below it are forgotten
  std::vector<std::int64_t> rowPass_;  ///< [samples] number of the pass that holds the sample's row
  std::vector<std::int64_t> rowAt_;    ///< [samples] where that row's block 0 starts in responses_
};

}  // namespace

std::unique_ptr<LevelBackend> makeCpuLevelBackend(std::size_t responseBudgetBytes, bool simd) {
  return std::make_unique<CpuLevelBackend>(responseBudgetBytes, simd);
}

}  // namespace hf::forest::detail
