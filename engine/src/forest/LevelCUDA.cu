// The CUDA level backend: the shared kernels (LevelKernelsImpl.h) over device memory,
// and a histogram kernel that evaluates a whole level (every node piece × feature) in
// one launch, responses computed on the fly and accumulated with shared-memory integer
// atomics (exact, so the result does not depend on the order of the threads).

#include <cuda_runtime.h>

#include <algorithm>
#include <cstdlib>

#include "forest/LevelBackend.h"
#include "forest/LevelKernelsImpl.h"
#include "hf/core/CudaCheck.h"
#include "hf/core/DeviceBuffer.h"

namespace hf::forest::detail {

namespace {

constexpr int kHistogramBlock = 256;
constexpr std::int64_t kPieceSamples = 2048;
constexpr std::size_t kMaxSharedBytes = 48 * 1024;

/// responseBin over thresholds padded with NaN to a multiple of four (a NaN threshold
/// never counts, as in responseBin), read four at a time: a quarter of the shared-memory
/// loads, each a broadcast (every thread of the block reads the same thresholds).
__device__ __forceinline__ int responseBin4(float theta, const float4* sorted, int quads, int T) {
  if (theta != theta) return T;
  int below = 0;
  for (int q = 0; q < quads; ++q) {
    const float4 t = sorted[q];
    below += (t.x < theta ? 1 : 0) + (t.y < theta ? 1 : 0) + (t.z < theta ? 1 : 0) + (t.w < theta ? 1 : 0);
  }
  return below;
}

/// A block's counters per bin and offset group: the samples per class, then per group
/// Σx, Σy, Σz and Σ|o|² in two 32-bit words (its low 20 bits and the rest). A block adds
/// at most kPieceSamples samples, so 32 bits hold every sum: |offset| <= 8 m = 2^19
/// units, so |Σx| <= 2^30; |o|² < 3·2^38, so each part of it is < 2^20 and its sum
/// < 2^31. Every shared-memory update is then one native 32-bit atomic whose result is
/// not waited for. (A 64-bit shared atomicAdd compiles to a compare-and-swap loop on
/// sm_90, ATOMS.CAST.SPIN.64, which saturated the shared-memory pipe; two 32-bit atomics
/// with a carry from the low word's old value would wait for that value.)
constexpr int kSquareLowBits = 20;
static_assert(kPieceSamples <= 2048, "32-bit block counters hold the sums of at most 2^11 samples");
__host__ __device__ constexpr int narrowStride(int classCount, int offsetGroups) { return classCount + 5 * offsetGroups; }

/// Shared memory of a histogram block of K features: K padded threshold lists, then K
/// histograms of (T+1) bins of narrowStride 32-bit counters.
std::size_t histogramSharedBytes(int K, int T, int narrow) {
  return std::size_t(K) * std::size_t((T + 3) / 4) * sizeof(float4) +
         std::size_t(K) * std::size_t(T + 1) * std::size_t(narrow) * sizeof(unsigned);
}

/// Entry e (of `stride`, the histogram's layout) of a bin from the block's counters.
__device__ __forceinline__ unsigned long long wideEntry(const unsigned* bin, int e, int C) {
  if (e < C) return bin[e];
  const int g = (e - C) / 4, j = (e - C) % 4;
  const unsigned* o = bin + C + 5 * g;
  if (j < 3) return static_cast<unsigned long long>(static_cast<long long>(static_cast<int>(o[j])));
  return static_cast<unsigned long long>(o[3]) + (static_cast<unsigned long long>(o[4]) << kSquareLowBits);
}

/// One block per (piece, group of K features): each thread loads a sample once and
/// evaluates the K features at it (K independent gathers in flight, and the sample and
/// its 1/depth read once per K responses), with a register cap for MinBlocks resident
/// blocks (more warps to hide the gathers' latency). With the 32-bit counters the kernel
/// is bound by L2 throughput (ncu, H200: L2 79.5 %, L1/TEX 74.7 %, 37 % occupancy).
template <int K, int MinBlocks>
__global__ void __launch_bounds__(kHistogramBlock, MinBlocks)
    histogramKernel(const FeatureImagesView* views,   // [images in batch]
                    int firstImage,
                    const TrainingSample* samples,    // [samples]
                    const Feature* features,          // [F]
                    const float* thresholds,          // [A, F, T] sorted
                    const HistogramPiece* pieces,     // [pieces], each at most kPieceSamples
                    unsigned long long* hist,         // [A, F, T+1, stride]
                    int F, int T, int C, int stride, bool relaxed) {
  extern __shared__ float4 sharedQuads[];
  const int quads = (T + 3) / 4;
  float4* thr = sharedQuads;  // [K, quads]
  unsigned* counters = reinterpret_cast<unsigned*>(sharedQuads + K * quads);  // [K, T+1, narrow]
  const int groups = (stride - C) / 4;
  const int narrow = narrowStride(C, groups);
  const int narrowEntries = (T + 1) * narrow, entries = (T + 1) * stride;
  // Feature groups vary fastest over the grid, so the blocks resident at one time work on
  // the same few pieces (the same images and pixels) and share the L2 cache.
  const HistogramPiece piece = pieces[blockIdx.y];
  const int f0 = int(blockIdx.x) * K;
  const int count = min(K, F - f0);
  const std::int64_t pair0 = std::int64_t(piece.chunkNode) * F + f0;
  for (int i = int(threadIdx.x); i < K * narrowEntries; i += blockDim.x) counters[i] = 0u;
  float* thrFloats = reinterpret_cast<float*>(thr);
  for (int i = int(threadIdx.x); i < K * quads * 4; i += blockDim.x) {
    const int k = i / (quads * 4), t = i % (quads * 4);
    thrFloats[i] = k < count && t < T ? thresholds[(pair0 + k) * T + t] : invalidResponse();
  }
  __syncthreads();
  Feature feature[K];
#pragma unroll
  for (int k = 0; k < K; ++k) feature[k] = features[f0 + min(k, count - 1)];
  for (int i = piece.begin + int(threadIdx.x); i < piece.end; i += blockDim.x) {
    const TrainingSample s = samples[i];
    const FeatureImagesView view = views[s.image - firstImage];
    const float inv = exact::div(1.0f, s.depth);  // featureResponse's own 1/depth: the same bits
    const int g = relaxed ? s.label - 1 : 0;
    const int x = s.offset[0], y = s.offset[1], z = s.offset[2];
    const unsigned long long squares = static_cast<unsigned long long>(static_cast<long long>(x) * x) +
                                       static_cast<unsigned long long>(static_cast<long long>(y) * y) +
                                       static_cast<unsigned long long>(static_cast<long long>(z) * z);
    const unsigned squaresLow = unsigned(squares) & ((1u << kSquareLowBits) - 1u);
    const unsigned squaresHigh = unsigned(squares >> kSquareLowBits);
#pragma unroll
    for (int k = 0; k < K; ++k) {
      if (k >= count) break;
      const float theta = featureResponseInverseDepth(view, feature[k], s.x, s.y, inv);
      unsigned* h = counters + k * narrowEntries + responseBin4(theta, thr + k * quads, quads, T) * narrow;
      atomicAdd(h + s.label, 1u);
      if (s.label > 0) {
        unsigned* o = h + C + 5 * g;
        atomicAdd(reinterpret_cast<int*>(o + 0), x);
        atomicAdd(reinterpret_cast<int*>(o + 1), y);
        atomicAdd(reinterpret_cast<int*>(o + 2), z);
        atomicAdd(o + 3, squaresLow);
        atomicAdd(o + 4, squaresHigh);
      }
    }
  }
  __syncthreads();
  for (int i = int(threadIdx.x); i < count * entries; i += blockDim.x) {
    const int k = i / entries, b = (i % entries) / stride, e = i % stride;
    const unsigned long long v = wideEntry(counters + k * narrowEntries + b * narrow, e, C);
    if (v) atomicAdd(hist + pair0 * entries + i, v);
  }
}

constexpr int kNodeSplitBlock = 256;

/// One block per chunk node: the best of its candidates by betterSplit (a strict order,
/// so this tree reduction picks what the CPU's scan in feature order picks).
__global__ void __launch_bounds__(kNodeSplitBlock)
    nodeSplitsKernel(const SplitCandidate* candidates,  // [A, F]
                     const std::uint8_t* objective,     // [A]
                     std::uint8_t which, int F,
                     NodeSplit* out) {                  // [A]
  const int a = int(blockIdx.x);
  if (objective[a] != which) return;  // the whole block
  NodeSplit best;
  for (int f = int(threadIdx.x); f < F; f += blockDim.x) {
    const SplitCandidate c = candidates[std::int64_t(a) * F + f];
    if (betterSplit(c, f, best.split, best.feature)) {
      best.split = c;
      best.feature = f;
    }
  }
  __shared__ NodeSplit shared[kNodeSplitBlock];
  shared[threadIdx.x] = best;
  __syncthreads();
  for (int half = kNodeSplitBlock / 2; half > 0; half /= 2) {
    if (int(threadIdx.x) < half) {
      const NodeSplit other = shared[threadIdx.x + half];
      if (betterSplit(other.split, other.feature, shared[threadIdx.x].split, shared[threadIdx.x].feature))
        shared[threadIdx.x] = other;
    }
    __syncthreads();
  }
  if (threadIdx.x == 0) out[a] = shared[0];
}

using HistogramLaunch = void (*)(dim3, std::size_t, const FeatureImagesView*, int, const TrainingSample*,
                                 const Feature*, const float*, const HistogramPiece*, unsigned long long*, int, int,
                                 int, int, bool);

template <int K, int MinBlocks>
void launchHistogram(dim3 grid, std::size_t sharedBytes, const FeatureImagesView* views, int firstImage,
                     const TrainingSample* samples, const Feature* features, const float* thresholds,
                     const HistogramPiece* pieces, unsigned long long* hist, int F, int T, int C, int stride,
                     bool relaxed) {
  histogramKernel<K, MinBlocks><<<grid, kHistogramBlock, sharedBytes>>>(views, firstImage, samples, features,
                                                                        thresholds, pieces, hist, F, T, C, stride,
                                                                        relaxed);
}

/// The kernel for K features per block and at least `minBlocks` resident blocks per
/// multiprocessor (registers capped to fit them).
HistogramLaunch histogramLaunch(int K, int minBlocks) {
  if (K == 4)
    return minBlocks >= 4 ? launchHistogram<4, 4> : minBlocks == 3 ? launchHistogram<4, 3> : launchHistogram<4, 2>;
  if (K == 2)
    return minBlocks >= 4 ? launchHistogram<2, 4> : minBlocks == 3 ? launchHistogram<2, 3> : launchHistogram<2, 2>;
  return launchHistogram<1, 4>;
}

/// A device array that grows on demand (contents not kept).
template <class T>
class Scratch {
 public:
  explicit Scratch(const Device& device) : device_(device) {}
  T* reserve(std::size_t n) {
    if (n > buffer_.size() || buffer_.empty()) buffer_ = DeviceBuffer<T>(std::max<std::size_t>(n, 1), device_);
    return buffer_.data();
  }
  T* upload(const T* host, std::size_t n) {
    T* d = reserve(n);
    if (n) HF_CUDA_CHECK(cudaMemcpy(d, host, n * sizeof(T), cudaMemcpyHostToDevice));
    return d;
  }
  T* upload(const std::vector<T>& host) { return upload(host.data(), host.size()); }
  void download(T* host, std::size_t n) const {
    if (n) HF_CUDA_CHECK(cudaMemcpy(host, buffer_.data(), n * sizeof(T), cudaMemcpyDeviceToHost));
  }
  T* data() { return buffer_.data(); }

 private:
  Device device_;
  DeviceBuffer<T> buffer_;
};

class CudaLevelBackend final : public LevelBackend {
 public:
  explicit CudaLevelBackend(const Device& device)
      : device_(device), xlnx_(device), samples_(device), permuted_(device), source_(device), features_(device), views_(device), nodes_(device),
        picks_(device), thresholds_(device), hist_(device), scratch_(device), candidates_(device), nodeSplits_(device), objective_(device),
        pieces_(device), activeNode_(device), nodeFeature_(device), nodeThreshold_(device), flags_(device),
        extra_(device), reached_(device) {
    HF_CUDA_CHECK(cudaSetDevice(device.index()));
    // Tuning knobs for measurements (every value gives the same histograms): features per
    // histogram block (1, 2 or 4). The default, 2 features with 3 resident blocks per
    // multiprocessor, was the fastest of 4:2 4:3 4:4 2:3 2:4 1:4 on an H200 (one
    // Standard-preset tree on 72 images: 584 ms of histograms against 593–660 ms), and
    // again with the 32-bit block counters (529 ms; 2:4 549, 4:3 602; also tried: the
    // next sample loaded ahead 550, the shared-memory carveout at 0 % 624).
    if (const char* k = std::getenv("HF_CUDA_HISTOGRAM_FEATURES")) {
      const int v = std::atoi(k);
      if (v == 1 || v == 2 || v == 4) featuresPerBlock_ = v;
    }
    // And the resident blocks per multiprocessor the kernel's registers allow (2 to 4).
    if (const char* b = std::getenv("HF_CUDA_HISTOGRAM_BLOCKS")) blocksPerSm_ = std::clamp(std::atoi(b), 2, 4);
  }

  std::size_t histogramBudgetBytes() const override { return std::size_t(1) << 30; }
  std::int64_t maxPieceSamples() const override { return kPieceSamples; }

  void setXlnxTable(const std::vector<double>& table) override {
    xlnx_.upload(table);
    xlnxSize_ = std::int64_t(table.size());
  }
  void setSamples(const std::vector<TrainingSample>& samples) override {
    samples_.upload(samples);
    sampleCount_ = std::int64_t(samples.size());
  }
  void permuteSamples(const std::vector<std::int32_t>& source) override {
    // The samples stay on the device: 4 bytes per sample up instead of 28.
    const std::int32_t* s = source_.upload(source);
    permuteSamplesImpl<Backend::Cuda>(samples_.data(), s, permuted_.reserve(std::size_t(sampleCount_)),
                                      sampleCount_);
    HF_CUDA_CHECK(cudaStreamSynchronize(cudaStreamPerThread));
    std::swap(samples_, permuted_);
  }
  void setFeatures(const std::vector<Feature>& features) override { features_.upload(features); }
  void setImages(const std::vector<FeatureImagesView>& views, int firstImage) override {
    views_.upload(views);
    imageCount_ = int(views.size());
    firstImage_ = firstImage;
  }

  void beginChunk(const std::vector<NodeSegment>& nodes, const LevelSettings& settings) override {
    settings_ = settings;
    chunkNodes_ = std::int64_t(nodes.size());
    const NodeSegment* d = nodes_.upload(nodes);
    thresholdSamplesImpl<Backend::Cuda>(d, picks_.reserve(nodes.size() * std::size_t(settings.thresholds)),
                                        int(nodes.size()), settings.thresholds, settings.seed,
                                        settings.thresholdStream);
    const std::size_t pairs = std::size_t(chunkNodes_) * std::size_t(settings.featureCount);
    const std::size_t t = pairs * std::size_t(settings.thresholds);
    HF_CUDA_CHECK(cudaMemset(thresholds_.reserve(t), 0, t * sizeof(float)));
    const std::size_t h = pairs * std::size_t(settings.thresholds + 1) * std::size_t(settings.stride);
    HF_CUDA_CHECK(cudaMemset(hist_.reserve(h), 0, h * sizeof(unsigned long long)));
    HF_REQUIRE(histogramSharedBytes(1, settings.thresholds, narrowStride(settings.classCount, settings.offsetGroups)) <=
                   kMaxSharedBytes,
               "CUDA training: " + std::to_string(settings.classCount) + " classes and " +
                   std::to_string(settings.thresholds) +
                   " thresholds need more shared memory than a block has; use fewer");
  }

  void thresholdResponses() override {
    thresholdResponsesImpl<Backend::Cuda>(views_.data(), firstImage_, imageCount_, samples_.data(), features_.data(),
                                          picks_.data(), thresholds_.data(), int(chunkNodes_), settings_.featureCount,
                                          settings_.thresholds);
    HF_CUDA_CHECK(cudaStreamSynchronize(cudaStreamPerThread));
  }
  void sortThresholds() override {
    sortThresholdsImpl<Backend::Cuda>(thresholds_.data(), chunkNodes_ * settings_.featureCount, settings_.thresholds);
    HF_CUDA_CHECK(cudaStreamSynchronize(cudaStreamPerThread));
  }

  void accumulate(const std::vector<HistogramPiece>& pieces) override {
    if (pieces.empty()) return;
    for (const HistogramPiece& p : pieces)  // the 32-bit block counters' bound
      HF_REQUIRE(p.end - p.begin <= kPieceSamples, "CUDA histograms: a piece of " + std::to_string(p.end - p.begin) +
                                                       " samples, more than " + std::to_string(kPieceSamples));
    const HistogramPiece* d = pieces_.upload(pieces);
    const int T = settings_.thresholds, stride = settings_.stride, F = settings_.featureCount;
    const int narrow = narrowStride(settings_.classCount, settings_.offsetGroups);
    int K = featuresPerBlock_;
    while (K > 1 && histogramSharedBytes(K, T, narrow) > kMaxSharedBytes) K /= 2;
    const std::size_t sharedBytes = histogramSharedBytes(K, T, narrow);
    constexpr std::size_t kMaxGridY = 65535;
    for (std::size_t p0 = 0; p0 < pieces.size(); p0 += kMaxGridY) {
      const unsigned count = unsigned(std::min<std::size_t>(pieces.size() - p0, kMaxGridY));
      const dim3 grid(unsigned((F + K - 1) / K), count);
      histogramLaunch(K, blocksPerSm_)(grid, sharedBytes, views_.data(), firstImage_, samples_.data(),
                                       features_.data(), thresholds_.data(), d + p0, hist_.data(), F, T,
                                       settings_.classCount, stride, settings_.relaxed);
      HF_CUDA_CHECK_LAUNCH();
    }
    HF_CUDA_CHECK(cudaStreamSynchronize(cudaStreamPerThread));
  }

  void bestSplits(const std::vector<std::uint8_t>& objective, std::uint8_t which,
                  std::vector<SplitCandidate>& out) override {
    const std::int64_t pairs = chunkNodes_ * settings_.featureCount;
    out.resize(std::size_t(pairs));
    if (!scoreCandidates(objective, which)) return;
    // The kernel wrote the pairs of this objective's nodes only: copy those, and keep the
    // other objective's results in `out` (no upload of `out` to preserve them on the device).
    downloaded_.resize(std::size_t(pairs));
    candidates_.download(downloaded_.data(), downloaded_.size());  // synchronises
    const std::size_t F = std::size_t(settings_.featureCount);
    for (std::size_t a = 0; a < objective.size(); ++a)
      if (objective[a] == which)
        std::copy(downloaded_.begin() + std::ptrdiff_t(a * F), downloaded_.begin() + std::ptrdiff_t((a + 1) * F),
                  out.begin() + std::ptrdiff_t(a * F));
  }

  void bestNodeSplits(const std::vector<std::uint8_t>& objective, std::uint8_t which,
                      std::vector<NodeSplit>& out) override {
    out.resize(objective.size());
    if (!scoreCandidates(objective, which)) return;
    // Only one candidate per node comes back (the per-feature array, ~13 MB for a chunk of
    // the Standard preset, was copied to pageable memory twice per chunk: ~2.5 s of a
    // Standard forest on an H100).
    NodeSplit* chosen = nodeSplits_.reserve(objective.size());
    nodeSplitsKernel<<<unsigned(objective.size()), kNodeSplitBlock>>>(candidates_.data(), objective_.data(), which,
                                                                       settings_.featureCount, chosen);
    HF_CUDA_CHECK_LAUNCH();
    nodeSplitsHost_.resize(objective.size());
    nodeSplits_.download(nodeSplitsHost_.data(), nodeSplitsHost_.size());  // synchronises
    for (std::size_t a = 0; a < objective.size(); ++a)
      if (objective[a] == which) out[a] = nodeSplitsHost_[a];
  }

  void splitFlags(const std::vector<std::int32_t>& activeNodeOfSample, const std::vector<Feature>& nodeFeature,
                  const std::vector<float>& nodeThreshold, int imageCount, std::vector<std::uint8_t>& flags) override {
    const std::int32_t* active = activeNode_.upload(activeNodeOfSample);
    const Feature* nf = nodeFeature_.upload(nodeFeature);
    const float* nt = nodeThreshold_.upload(nodeThreshold);
    std::uint8_t* f = flags_.upload(flags);  // flags of other batches are kept
    splitFlagsImpl<Backend::Cuda>(views_.data(), firstImage_, imageCount, samples_.data(), active, nf, nt, f,
                                  sampleCount_);
    HF_CUDA_CHECK(cudaStreamSynchronize(cudaStreamPerThread));
    flags_.download(flags.data(), flags.size());
  }

  void traverse(const Tree& tree, const std::vector<TrainingSample>& samples, int imageCount,
                std::vector<std::int32_t>& reached) override {
    if (samples.empty()) return;
    const DeviceTree d = DeviceTree::upload(tree, device_);
    const TrainingSample* s = extra_.upload(samples);
    std::int32_t* r = reached_.upload(reached);
    traverseImpl<Backend::Cuda>(views_.data(), firstImage_, imageCount, d.view(), s, r, std::int64_t(samples.size()));
    HF_CUDA_CHECK(cudaStreamSynchronize(cudaStreamPerThread));
    reached_.download(reached.data(), reached.size());
  }

 private:
  /// Queues the best threshold of every (node, feature) of the nodes whose objective is
  /// `which` into candidates_ (objective_ holds the objectives); false when there are none.
  bool scoreCandidates(const std::vector<std::uint8_t>& objective, std::uint8_t which) {
    if (std::find(objective.begin(), objective.end(), which) == objective.end()) return false;
    const std::int64_t pairs = chunkNodes_ * settings_.featureCount;
    const std::uint8_t* obj = objective_.upload(objective);
    bestSplitsImpl<Backend::Cuda>(reinterpret_cast<const std::int64_t*>(hist_.data()), thresholds_.data(), obj, which,
                                  scratch_.reserve(std::size_t(pairs) * std::size_t(settings_.thresholds)),
                                  candidates_.reserve(std::size_t(pairs)), pairs, settings_.featureCount,
                                  scoreSettings());
    HF_CUDA_CHECK_LAUNCH();
    return true;
  }

  ScoreSettings scoreSettings() {
    ScoreSettings s;
    s.classCount = settings_.classCount;
    s.thresholds = settings_.thresholds;
    s.stride = settings_.stride;
    s.offsetGroups = settings_.offsetGroups;
    s.relaxed = settings_.relaxed;
    s.backgroundWeight = settings_.backgroundWeight;
    s.xlnxTable = xlnx_.data();
    s.xlnxTableSize = xlnxSize_;
    return s;
  }

  Device device_;
  int featuresPerBlock_ = 2;
  int blocksPerSm_ = 3;
  Scratch<double> xlnx_;
  std::int64_t xlnxSize_ = 0;
  Scratch<TrainingSample> samples_, permuted_;  ///< the tree's samples, resident; permuted_ is the next order
  Scratch<std::int32_t> source_;
  std::int64_t sampleCount_ = 0;
  Scratch<Feature> features_;
  Scratch<FeatureImagesView> views_;
  int imageCount_ = 0, firstImage_ = 0;
  Scratch<NodeSegment> nodes_;
  Scratch<std::int64_t> picks_;  ///< [chunk nodes, thresholds] the samples of the thresholds
  std::int64_t chunkNodes_ = 0;
  LevelSettings settings_;
  Scratch<float> thresholds_;
  Scratch<unsigned long long> hist_;
  Scratch<double> scratch_;
  Scratch<SplitCandidate> candidates_;
  std::vector<SplitCandidate> downloaded_;
  Scratch<NodeSplit> nodeSplits_;
  std::vector<NodeSplit> nodeSplitsHost_;
  Scratch<std::uint8_t> objective_;
  Scratch<HistogramPiece> pieces_;
  Scratch<std::int32_t> activeNode_;
  Scratch<Feature> nodeFeature_;
  Scratch<float> nodeThreshold_;
  Scratch<std::uint8_t> flags_;
  Scratch<TrainingSample> extra_;
  Scratch<std::int32_t> reached_;
};

}  // namespace

std::unique_ptr<LevelBackend> makeCudaLevelBackend(const Device& device) {
  return std::make_unique<CudaLevelBackend>(device);
}

std::size_t cudaCacheBudget(const Device& device) {
  HF_CUDA_CHECK(cudaSetDevice(device.index()));
  std::size_t freeBytes = 0, totalBytes = 0;
  HF_CUDA_CHECK(cudaMemGetInfo(&freeBytes, &totalBytes));
  const std::size_t reserve = std::size_t(3) << 30;  // histograms, samples, scratch
  return freeBytes > 2 * reserve ? freeBytes - reserve : freeBytes / 2;
}

}  // namespace hf::forest::detail
