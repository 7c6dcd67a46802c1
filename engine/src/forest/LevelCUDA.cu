// The CUDA level backend: the shared kernels (LevelKernelsImpl.h) over device memory,
// and a histogram kernel that evaluates a whole level (every node piece × feature) in
// one launch, responses computed on the fly and accumulated with shared-memory integer
// atomics (exact, so the result does not depend on the order of the threads).

#include <cuda_runtime.h>

#include <algorithm>

#include "forest/LevelBackend.h"
#include "forest/LevelKernelsImpl.h"
#include "hf/core/CudaCheck.h"
#include "hf/core/DeviceBuffer.h"

namespace hf::forest::detail {

namespace {

constexpr int kHistogramBlock = 256;
constexpr std::int64_t kPieceSamples = 2048;

__global__ void histogramKernel(const FeatureImagesView* views,   // [images in batch]
                                int firstImage,
                                const TrainingSample* samples,    // [samples]
                                const Feature* features,          // [F]
                                const float* thresholds,          // [A, F, T] sorted
                                const HistogramPiece* pieces,     // [pieces]
                                unsigned long long* hist,         // [A, F, T+1, stride]
                                int F, int T, int C, int stride, bool relaxed) {
  extern __shared__ unsigned long long shared[];  // [(T+1) * stride] counters, then T thresholds
  const int entries = (T + 1) * stride;
  float* thr = reinterpret_cast<float*>(shared + entries);
  // Features vary fastest over the grid, so the blocks resident at one time work on the
  // same few pieces (the same images and pixels) and share the L2 cache.
  const HistogramPiece piece = pieces[blockIdx.y];
  const int f = int(blockIdx.x);
  const std::int64_t pair = std::int64_t(piece.chunkNode) * F + f;
  for (int i = int(threadIdx.x); i < entries; i += blockDim.x) shared[i] = 0ull;
  for (int t = int(threadIdx.x); t < T; t += blockDim.x) thr[t] = thresholds[pair * T + t];
  __syncthreads();
  const Feature feature = features[f];
  for (int i = piece.begin + int(threadIdx.x); i < piece.end; i += blockDim.x) {
    const TrainingSample s = samples[i];
    const float theta = featureResponse(views[s.image - firstImage], feature, s.x, s.y, s.depth);
    unsigned long long* h = shared + std::int64_t(responseBin(theta, thr, T)) * stride;
    atomicAdd(h + s.label, 1ull);
    if (s.label > 0) {
      unsigned long long* o = h + C + 4 * (relaxed ? s.label - 1 : 0);
      const std::int64_t x = s.offset[0], y = s.offset[1], z = s.offset[2];
      atomicAdd(o + 0, static_cast<unsigned long long>(x));
      atomicAdd(o + 1, static_cast<unsigned long long>(y));
      atomicAdd(o + 2, static_cast<unsigned long long>(z));
      atomicAdd(o + 3, static_cast<unsigned long long>(x * x + y * y + z * z));
    }
  }
  __syncthreads();
  unsigned long long* out = hist + pair * entries;
  for (int i = int(threadIdx.x); i < entries; i += blockDim.x) {
    const unsigned long long v = shared[i];
    if (v) atomicAdd(out + i, v);
  }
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
        picks_(device), thresholds_(device), hist_(device), scratch_(device), candidates_(device), objective_(device),
        pieces_(device), activeNode_(device), nodeFeature_(device), nodeThreshold_(device), flags_(device),
        extra_(device), reached_(device) {
    HF_CUDA_CHECK(cudaSetDevice(device.index()));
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
    HF_CUDA_CHECK(cudaDeviceSynchronize());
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
    const std::size_t sharedBytes =
        std::size_t(settings.thresholds + 1) * std::size_t(settings.stride) * 8 + std::size_t(settings.thresholds) * 4;
    HF_REQUIRE(sharedBytes <= 48 * 1024, "CUDA training: " + std::to_string(settings.classCount) + " classes and " +
                                             std::to_string(settings.thresholds) +
                                             " thresholds need more shared memory than a block has; use fewer");
  }

  void thresholdResponses() override {
    thresholdResponsesImpl<Backend::Cuda>(views_.data(), firstImage_, imageCount_, samples_.data(), features_.data(),
                                          picks_.data(), thresholds_.data(), int(chunkNodes_), settings_.featureCount,
                                          settings_.thresholds);
    HF_CUDA_CHECK(cudaDeviceSynchronize());
  }
  void sortThresholds() override {
    sortThresholdsImpl<Backend::Cuda>(thresholds_.data(), chunkNodes_ * settings_.featureCount, settings_.thresholds);
    HF_CUDA_CHECK(cudaDeviceSynchronize());
  }

  void accumulate(const std::vector<HistogramPiece>& pieces) override {
    if (pieces.empty()) return;
    const HistogramPiece* d = pieces_.upload(pieces);
    const int T = settings_.thresholds, stride = settings_.stride;
    const std::size_t sharedBytes = std::size_t(T + 1) * std::size_t(stride) * 8 + std::size_t(T) * 4;
    constexpr std::size_t kMaxGridY = 65535;
    for (std::size_t p0 = 0; p0 < pieces.size(); p0 += kMaxGridY) {
      const unsigned count = unsigned(std::min<std::size_t>(pieces.size() - p0, kMaxGridY));
      const dim3 grid(unsigned(settings_.featureCount), count);
      histogramKernel<<<grid, kHistogramBlock, sharedBytes>>>(
          views_.data(), firstImage_, samples_.data(), features_.data(), thresholds_.data(), d + p0, hist_.data(),
          settings_.featureCount, T, settings_.classCount, stride, settings_.relaxed);
      HF_CUDA_CHECK_LAUNCH();
    }
    HF_CUDA_CHECK(cudaDeviceSynchronize());
  }

  void bestSplits(const std::vector<std::uint8_t>& objective, std::uint8_t which,
                  std::vector<SplitCandidate>& out) override {
    const std::int64_t pairs = chunkNodes_ * settings_.featureCount;
    out.resize(std::size_t(pairs));
    if (std::find(objective.begin(), objective.end(), which) == objective.end()) return;
    const std::uint8_t* obj = objective_.upload(objective);
    SplitCandidate* cand = candidates_.reserve(std::size_t(pairs));
    bestSplitsImpl<Backend::Cuda>(reinterpret_cast<const std::int64_t*>(hist_.data()), thresholds_.data(), obj, which,
                                  scratch_.reserve(std::size_t(pairs) * std::size_t(settings_.thresholds)), cand,
                                  pairs, settings_.featureCount, scoreSettings());
    HF_CUDA_CHECK(cudaDeviceSynchronize());
    // The kernel wrote the pairs of this objective's nodes only: copy those, and keep the
    // other objective's results in `out` (no upload of `out` to preserve them on the device).
    downloaded_.resize(std::size_t(pairs));
    candidates_.download(downloaded_.data(), downloaded_.size());
    const std::size_t F = std::size_t(settings_.featureCount);
    for (std::size_t a = 0; a < objective.size(); ++a)
      if (objective[a] == which)
        std::copy(downloaded_.begin() + std::ptrdiff_t(a * F), downloaded_.begin() + std::ptrdiff_t((a + 1) * F),
                  out.begin() + std::ptrdiff_t(a * F));
  }

  void splitFlags(const std::vector<std::int32_t>& activeNodeOfSample, const std::vector<Feature>& nodeFeature,
                  const std::vector<float>& nodeThreshold, int imageCount, std::vector<std::uint8_t>& flags) override {
    const std::int32_t* active = activeNode_.upload(activeNodeOfSample);
    const Feature* nf = nodeFeature_.upload(nodeFeature);
    const float* nt = nodeThreshold_.upload(nodeThreshold);
    std::uint8_t* f = flags_.upload(flags);  // flags of other batches are kept
    splitFlagsImpl<Backend::Cuda>(views_.data(), firstImage_, imageCount, samples_.data(), active, nf, nt, f,
                                  sampleCount_);
    HF_CUDA_CHECK(cudaDeviceSynchronize());
    flags_.download(flags.data(), flags.size());
  }

  void traverse(const Tree& tree, const std::vector<TrainingSample>& samples, int imageCount,
                std::vector<std::int32_t>& reached) override {
    if (samples.empty()) return;
    const DeviceTree d = DeviceTree::upload(tree, device_);
    const TrainingSample* s = extra_.upload(samples);
    std::int32_t* r = reached_.upload(reached);
    traverseImpl<Backend::Cuda>(views_.data(), firstImage_, imageCount, d.view(), s, r, std::int64_t(samples.size()));
    HF_CUDA_CHECK(cudaDeviceSynchronize());
    reached_.download(reached.data(), reached.size());
  }

 private:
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
