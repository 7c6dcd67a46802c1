// Breadth-first Hough-forest training (thesis Algorithm 1). The host owns samples,
// nodes and every decision; the LevelBackend (CPU or CUDA) evaluates thresholds,
// histograms, scores and split flags with the shared kernels, so both give the same
// tree. Random numbers: CounterRng(seed, stream(purpose, tree, level), index).

#include "hf/forest/Trainer.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <exception>
#include <map>
#include <numeric>
#include <tuple>
#include <unistd.h>

#include "forest/ImageStore.h"
#include "forest/LevelBackend.h"
#include "forest/SplitKernels.h"
#include "hf/Config.h"
#include "hf/core/Error.h"
#include "hf/core/Random.h"
#include "hf/io/DatasetReader.h"
#include "hf/io/ObjectAnnotationJson.h"

namespace hf::forest {

namespace {

using detail::HistogramPiece;
using detail::NodeSegment;
using detail::SplitCandidate;
using detail::TrainingSample;

enum Purpose : std::uint32_t { kImages = 1, kSampling = 2, kFeatures = 3, kThresholds = 4, kObjective = 5, kAugment = 6 };

std::uint32_t streamOf(Purpose purpose, int tree, int level) {
  return (std::uint32_t(purpose) << 28) | (std::uint32_t(tree & 0xFFFF) << 12) | std::uint32_t(level & 0xFFF);
}

using Quaternion = std::array<float, 4>;

/// The frames a tree trains on, ascending.
std::vector<std::int64_t> framesOfTree(std::int64_t frameCount, const TrainingParameters& p, int tree) {
  const std::int64_t n = std::min<std::int64_t>(p.maxTrainingSamples, frameCount);
  std::vector<std::int64_t> all(static_cast<std::size_t>(frameCount));
  for (std::int64_t i = 0; i < frameCount; ++i) all[std::size_t(i)] = i;
  if (n < frameCount) {
    CounterRng rng(p.randomSeed, streamOf(kImages, p.randomBucketEachTree ? tree : 0, 0), 0);
    for (std::int64_t i = 0; i < n; ++i) {
      const std::int64_t j = i + std::int64_t(rng.below(std::uint32_t(frameCount - i)));
      std::swap(all[std::size_t(i)], all[std::size_t(j)]);
    }
    all.resize(std::size_t(n));
    std::sort(all.begin(), all.end());
  }
  return all;
}

/// 1 + the largest class id of any object in the dataset (at least 2).
int scanClassCount(const io::DatasetReader& reader) {
  const std::int64_t n = reader.frameCount();
  std::vector<int> maxClass(static_cast<std::size_t>(n), 0);
  std::vector<std::exception_ptr> errors(static_cast<std::size_t>(n));
#pragma omp parallel for schedule(dynamic, 16)
  for (std::int64_t i = 0; i < n; ++i) {
    try {
      for (const io::ObjectAnnotation& o : io::readObjectAnnotations(reader.paths(i).json))
        maxClass[std::size_t(i)] = std::max(maxClass[std::size_t(i)], o.classId);
    } catch (...) {
      errors[std::size_t(i)] = std::current_exception();
    }
  }
  for (auto& e : errors)
    if (e) std::rethrow_exception(e);
  const int m = n ? *std::max_element(maxClass.begin(), maxClass.end()) : 0;
  HF_REQUIRE(m + 1 <= detail::kMaxClasses, reader.folder().string() + ": class id " + std::to_string(m) +
                                               " is too large (at most " + std::to_string(detail::kMaxClasses - 1) +
                                               " classes)");
  return std::max(2, m + 1);
}

struct ObjectInfo {
  int classId = 0;
  float centre[3] = {0, 0, 0};
  Quaternion q{0, 0, 0, 1};
};

/// Draws `count` training pixels of one image (valid depth only).
void sampleImage(const detail::CachedImage& image, int localImage, int count, const TrainingParameters& p,
                 std::uint32_t stream, int classCount, const io::DatasetReader& reader,
                 std::vector<TrainingSample>& samples, std::vector<Quaternion>& quats) {
  const std::string where = reader.paths(image.frame).mask.string();
  std::map<int, ObjectInfo> objects;
  for (const io::ObjectAnnotation& o : image.objects) {
    ObjectInfo info;
    info.classId = o.classId;
    const Eigen::Vector3f c = o.cameraFromObject * Eigen::Vector3f(0.0f, 0.0f, 0.5f * o.size.z());
    for (int k = 0; k < 3; ++k) info.centre[k] = c[k];
    info.q = quaternionXyzwPositive(o.cameraFromObject.linear());
    objects[o.id] = info;
  }
  const ImageView<const float> depth = image.queryDepth();
  const int w = depth.width, h = depth.height;
  HF_REQUIRE(image.mask.sameSize(w, h), where + ": the mask is missing or has the wrong size");
  // The pools of candidate pixels, per class or all together: the thread's own, reused
  // from image to image (every tree samples every image; fresh vectors grew by doubling
  // through ~300,000 pixels each time).
  thread_local std::vector<std::vector<std::int32_t>> byClass;
  thread_local std::vector<std::int32_t> all;
  byClass.resize(static_cast<std::size_t>(classCount));
  for (auto& pool : byClass) pool.clear();
  all.clear();
  int lastId = 0, lastLabel = 0;  // neighbouring pixels mostly show the same object
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      if (!(depth(x, y) > 0.0f)) continue;
      const int id = image.mask(x, y);
      int label = 0;
      if (id != 0 && id == lastId) {
        label = lastLabel;
      } else if (id != 0) {
        const auto it = objects.find(id);
        if (it == objects.end())
          throw Error(where + ": pixel (" + std::to_string(x) + ", " + std::to_string(y) + ") has object id " +
                      std::to_string(id) + ", which " + reader.paths(image.frame).json.filename().string() +
                      " does not list");
        label = it->second.classId;
        lastId = id;
        lastLabel = label;
      }
      const std::int32_t pixel = y * w + x;
      if (p.subsamplingType == SubsamplingType::ClassUniform) byClass[std::size_t(label)].push_back(pixel);
      else all.push_back(pixel);
    }
  CounterRng rng(p.randomSeed, stream, std::uint64_t(image.frame));
  std::vector<std::int32_t> chosen;
  auto pick = [&](std::vector<std::int32_t>& pool, int k) {
    const int n = int(pool.size());
    k = std::min(k, n);
    for (int i = 0; i < k; ++i) {
      const int j = i + int(rng.below(std::uint32_t(n - i)));
      std::swap(pool[std::size_t(i)], pool[std::size_t(j)]);
      chosen.push_back(pool[std::size_t(i)]);
    }
  };
  if (p.subsamplingType == SubsamplingType::ClassUniform) {
    int present = 0;
    for (const auto& v : byClass) present += v.empty() ? 0 : 1;
    int k = 0;
    for (auto& v : byClass) {
      if (v.empty()) continue;
      pick(v, count / present + (k < count % present ? 1 : 0));
      ++k;
    }
  } else {
    pick(all, count);
  }
  std::sort(chosen.begin(), chosen.end());
  const Intrinsics& K = image.intrinsics;
  for (std::int32_t pixel : chosen) {
    const int x = pixel % w, y = pixel / w;
    TrainingSample s;
    s.image = localImage;
    s.x = std::int16_t(x);
    s.y = std::int16_t(y);
    s.depth = depth(x, y);
    const int id = image.mask(x, y);
    Quaternion q{0, 0, 0, 1};
    if (id != 0) {
      const ObjectInfo& o = objects.at(id);
      s.label = o.classId;
      if (s.label > 0) {
        float px, py;
        K.backProject(float(x), float(y), s.depth, px, py);
        const float point[3] = {px, py, s.depth};
        for (int k = 0; k < 3; ++k) {
          const double fixed = std::nearbyint(double(o.centre[k] - point[k]) * 65536.0);
          s.offset[k] = std::int32_t(std::clamp(fixed, -8.0 * 65536.0, 8.0 * 65536.0));
        }
        q = o.q;
      }
    }
    samples.push_back(s);
    quats.push_back(q);
  }
}

Feature randomFeature(const TrainingParameters& p, int tree, int level, int index) {
  CounterRng rng(p.randomSeed, streamOf(kFeatures, tree, level), std::uint64_t(index));
  Feature f;
  f.type = rng.below(2) == 0 ? FeatureType::Depth : FeatureType::Colour;
  f.channel1 = std::uint8_t(f.type == FeatureType::Colour ? rng.below(3) : 0);
  f.channel2 = std::uint8_t(f.type == FeatureType::Colour ? rng.below(3) : 0);
  const int r = p.boxRadius, g = p.regionSize;
  f.offset1x = std::int16_t(rng.between(-r, r));
  f.offset1y = std::int16_t(rng.between(-r, r));
  f.region1x = std::int16_t(rng.between(1, g));
  f.region1y = std::int16_t(rng.between(1, g));
  f.offset2x = std::int16_t(rng.between(-r, r));
  f.offset2y = std::int16_t(rng.between(-r, r));
  f.region2x = std::int16_t(rng.between(1, g));
  f.region2y = std::int16_t(rng.between(1, g));
  return f;
}

std::size_t automaticCacheBytes(const Device& device) {
  (void)device;
  const long pages = sysconf(_SC_PHYS_PAGES), pageSize = sysconf(_SC_PAGE_SIZE);
  const std::size_t ram = pages > 0 && pageSize > 0 ? std::size_t(pages) * std::size_t(pageSize) : (std::size_t(8) << 30);
  std::size_t limit = ram / 2;
#if HF_HAVE_CUDA
  if (device.isCuda()) limit = std::min(limit, detail::cudaCacheBudget(device));
#endif
  return limit;
}

// Shares of a tree's work (hf::Progress and TrainingReport::treeFraction). The levels'
// histograms and feature responses are most of it (Fast Forest on 2 cores: histograms
// ~85 % of the wall, feature responses ~3 %; image loading, integral images and sampling
// ~8 %, most of it in the first tree; leaf statistics < 1 %: docs/forest.md), and a
// level's cost is in proportion to the samples of the nodes it splits.
constexpr double kSamplingShare = 0.06;
constexpr double kLeafShare = 0.01;
constexpr double kLevelShare = 1.0 - kSamplingShare - kLeafShare;

/// The work done of a tree's levels so far, in [0, 1], for a level about to split
/// `samples` samples with `levelsLeft` splitting levels left (itself included). Levels
/// further down split at most as many samples as this one (their nodes' samples are a
/// subset of it), so the estimate of the rest is an upper bound that shrinks as levels
/// finish: the fraction never goes back.
double levelWorkDone(std::int64_t samplesDone, std::int64_t samples, int levelsLeft) {
  const double rest = double(samples) * double(std::max(levelsLeft, 0));
  const double total = double(samplesDone) + rest;
  return total > 0.0 ? double(samplesDone) / total : 1.0;
}

/// Everything one tree's training needs.
class TreeTrainer {
 public:
  TreeTrainer(const io::DatasetReader& reader, const TrainingParameters& p, int tree, int classCount,
              const Device& device, detail::ImageStore& store, detail::LevelBackend& backend,
              const Progress& progress, StageTimings* timings, const TrainingObserver& observer, int trees)
      : reader_(reader), p_(p), treeIndex_(tree), classCount_(classCount), device_(device), store_(store),
        backend_(backend), progress_(progress), timings_(timings), observer_(observer), trees_(trees) {}

  Tree run() {
    frames_ = framesOfTree(reader_.frameCount(), p_, treeIndex_);
    batches_ = store_.batches(frames_);
    drawSamples();
    grow();
    report(TrainingReport::Stage::LeafStatistics, kSamplingShare + kLevelShare);
    Tree tree = finish();
    report(TrainingReport::Stage::TreeDone, 1.0);
    return tree;
  }

 private:
  /// Acquires batch b and hands its views to the backend; returns the first local image.
  int bindBatch(std::size_t b) {
    const std::vector<const detail::CachedImage*> images = store_.acquire(batches_[b]);
    std::vector<FeatureImagesView> views;
    for (const auto* image : images) views.push_back(image->view());
    backend_.setImages(views, batchFirst(b));
    return batchFirst(b);
  }
  int batchFirst(std::size_t b) const {
    int first = 0;
    for (std::size_t i = 0; i < b; ++i) first += int(batches_[i].size());
    return first;
  }

  /// Sets the tree's fraction done and tells the observer where training is.
  void report(TrainingReport::Stage stage, double treeFraction, int level = 0, std::int64_t nodesOpen = 0,
              std::int64_t samples = 0) {
    progress_.update(treeFraction);
    if (!observer_) return;
    TrainingReport r;
    r.stage = stage;
    r.tree = treeIndex_;
    r.trees = trees_;
    r.level = level;
    r.maxDepth = p_.maxDepth;
    r.nodesOpen = nodesOpen;
    r.samples = samples;
    r.treeSamples = std::int64_t(samples_.size());
    r.nodes = std::int64_t(nodes_.size());
    r.treeFraction = treeFraction;
    observer_(r);
  }

  void drawSamples() {
    progress_.setStage("loading images");
    report(TrainingReport::Stage::Sampling, 0.0);
    for (std::size_t b = 0; b < batches_.size(); ++b) {
      const std::vector<const detail::CachedImage*> images = store_.acquire(batches_[b]);
      ScopedTimer timer(timings_, "sampling");
      const int first = batchFirst(b);
      std::vector<std::vector<TrainingSample>> perImage(images.size());
      std::vector<std::vector<Quaternion>> perImageQ(images.size());
      std::vector<std::exception_ptr> errors(images.size());
      const long n = long(images.size());
#pragma omp parallel for schedule(dynamic, 1)
      for (long i = 0; i < n; ++i) {
        try {
          sampleImage(*images[std::size_t(i)], first + int(i), p_.samplesPerImage, p_,
                      streamOf(kSampling, treeIndex_, 0), classCount_, reader_, perImage[std::size_t(i)],
                      perImageQ[std::size_t(i)]);
        } catch (...) {
          errors[std::size_t(i)] = std::current_exception();
        }
      }
      for (auto& e : errors)
        if (e) std::rethrow_exception(e);
      // One allocation each: growing by doubling copied the samples into fresh memory
      // again and again (~60 MB of page faults per tree).
      std::size_t total = samples_.size();
      for (const auto& v : perImage) total += v.size();
      samples_.reserve(total);
      quats_.reserve(total);
      for (std::size_t i = 0; i < images.size(); ++i) {
        samples_.insert(samples_.end(), perImage[i].begin(), perImage[i].end());
        quats_.insert(quats_.end(), perImageQ[i].begin(), perImageQ[i].end());
      }
      progress_.throwIfCancelled();
      report(TrainingReport::Stage::Sampling, kSamplingShare * double(b + 1) / double(batches_.size()));
    }
    HF_REQUIRE(!samples_.empty(), reader_.folder().string() + ": no training samples: none of the " +
                                      std::to_string(frames_.size()) + " images has a pixel with valid depth");
    HF_REQUIRE(samples_.size() < (std::size_t(1) << 31) / 2, "too many training samples for one tree (" +
                                                                 std::to_string(samples_.size()) + ")");
    ScopedTimer timer(timings_, "sampling");  // the tree's tables from here on
    origin_.resize(samples_.size());
    std::iota(origin_.begin(), origin_.end(), std::int32_t(0));
    // n·ln n table for the scores, shared by both backends.
    const std::size_t tableSize = std::min<std::size_t>(samples_.size() + 1, std::size_t(1) << 20);
    std::vector<double> table(tableSize, 0.0);
    const long tableCount = long(tableSize);  // up to 2^20 logarithms: ~20 ms on one core, per tree
#pragma omp parallel for schedule(static)
    for (long k = 1; k < tableCount; ++k) table[std::size_t(k)] = double(k) * detail::exactLog(double(k));
    backend_.setXlnxTable(table);
    TreeNode root;
    root.depth = 1;
    nodes_.push_back(root);
    begin_.push_back(0);
    count_.push_back(std::int64_t(samples_.size()));
    parent_.push_back(-1);
  }

  /// The class counts of a node's samples.
  std::vector<std::int64_t> classCounts(int node) const {
    std::vector<std::int64_t> c(std::size_t(classCount_), 0);
    for (std::int64_t i = begin_[std::size_t(node)]; i < begin_[std::size_t(node)] + count_[std::size_t(node)]; ++i)
      ++c[std::size_t(samples_[std::size_t(i)].label)];
    return c;
  }

  void grow() {
    std::vector<int> current{0};
    const int F = p_.featureCount, T = p_.numThresholds;
    const int groups = p_.relaxedOffsetUncertainty ? classCount_ - 1 : 1;
    HF_REQUIRE(groups <= detail::kMaxOffsetGroups,
               reader_.folder().string() + ": the relaxed offset uncertainty (relaxedOffsetUncertainty) handles at most " +
                   std::to_string(detail::kMaxOffsetGroups) + " object classes, the dataset has " +
                   std::to_string(classCount_ - 1));
    detail::LevelSettings settings;
    settings.featureCount = F;
    settings.thresholds = T;
    settings.classCount = classCount_;
    settings.offsetGroups = groups;
    settings.relaxed = p_.relaxedOffsetUncertainty;
    settings.stride = detail::histogramStride(classCount_, groups);
    settings.backgroundWeight = p_.backgroundWeight;
    settings.seed = p_.randomSeed;
    const std::size_t pairBytes = std::size_t(F) * std::size_t(T + 1) * std::size_t(settings.stride) * 8;
    {
      ScopedTimer timer(timings_, "sampling");  // the samples made resident in the backend
      backend_.setSamples(samples_);
    }

    std::int64_t samplesDone = 0;  // the samples of the levels split so far (their work)
    for (int level = 1; !current.empty(); ++level) {
      progress_.throwIfCancelled();
      progress_.setStage("level " + std::to_string(level));
      // The level's bookkeeping (class counts, objectives, features) counts as partition.
      ScopedTimer setupTimer(timings_, "partition");
      // Which nodes split, and with which objective.
      std::vector<int> active;
      std::vector<std::uint8_t> objective;
      // The largest class count of each node (a pass over all the level's samples).
      std::vector<std::int64_t> largestOf(current.size());
      const long currentCount = long(current.size());
#pragma omp parallel for schedule(dynamic, 4)
      for (long k = 0; k < currentCount; ++k) {
        const std::vector<std::int64_t> counts = classCounts(current[std::size_t(k)]);
        largestOf[std::size_t(k)] = *std::max_element(counts.begin(), counts.end());
      }
      for (std::size_t k = 0; k < current.size(); ++k) {
        const int node = current[k];
        const std::int64_t n = count_[std::size_t(node)];
        const std::int64_t largest = largestOf[k];
        if (level >= p_.maxDepth || n < p_.minSampleCount || largest == n) continue;
        const bool nearlyPure = double(largest) > 0.95 * double(n);
        CounterRng rng(p_.randomSeed, streamOf(kObjective, treeIndex_, level), std::uint64_t(node));
        const bool offset = nearlyPure || double(rng.uniform()) * 100.0 < p_.percentageUsageOfDispersion;
        active.push_back(node);
        objective.push_back(offset ? detail::kOffsetObjective : detail::kClassObjective);
      }
      if (active.empty()) break;
      std::int64_t levelSamples = 0;
      for (int node : active) levelSamples += count_[std::size_t(node)];
      report(TrainingReport::Stage::Level,
             kSamplingShare + kLevelShare * levelWorkDone(samplesDone, levelSamples, p_.maxDepth - level), level,
             std::int64_t(active.size()), levelSamples);
      samplesDone += levelSamples;

      std::vector<Feature> features(static_cast<std::size_t>(F));
      for (int f = 0; f < F; ++f) features[std::size_t(f)] = randomFeature(p_, treeIndex_, level, f);
      // Grouped by type and channels (as CURFIL does): coherent branches and cache use.
      std::stable_sort(features.begin(), features.end(), [](const Feature& a, const Feature& b) {
        return std::tuple(int(a.type), a.channel1, a.channel2) < std::tuple(int(b.type), b.channel1, b.channel2);
      });
      backend_.setFeatures(features);
      settings.thresholdStream = streamOf(kThresholds, treeIndex_, level);
      setupTimer.stop();

      std::vector<int> bestFeature(active.size(), -1);
      std::vector<SplitCandidate> best(active.size());
      const std::size_t chunkNodes = std::max<std::size_t>(1, backend_.histogramBudgetBytes() / pairBytes);
      for (std::size_t c0 = 0; c0 < active.size(); c0 += chunkNodes) {
        const std::size_t c1 = std::min(active.size(), c0 + chunkNodes);
        std::vector<NodeSegment> segments;
        for (std::size_t a = c0; a < c1; ++a) {
          const int node = active[a];
          segments.push_back(NodeSegment{begin_[std::size_t(node)], count_[std::size_t(node)], node});
        }
        {
          ScopedTimer timer(timings_, "histograms");  // sizes and zeroes them (and draws the threshold samples)
          backend_.beginChunk(segments, settings);
        }
        {
          ScopedTimer timer(timings_, "feature responses");
          for (std::size_t b = 0; b < batches_.size(); ++b) {
            bindBatch(b);
            backend_.thresholdResponses();
          }
          backend_.sortThresholds();
        }
        for (std::size_t b = 0; b < batches_.size(); ++b) {
          const int first = bindBatch(b);
          const int last = first + int(batches_[b].size());
          ScopedTimer timer(timings_, "histograms");
          backend_.accumulate(pieces(segments, first, last));
        }
        std::vector<std::uint8_t> chunkObjective(objective.begin() + std::ptrdiff_t(c0),
                                                 objective.begin() + std::ptrdiff_t(c1));
        std::vector<detail::NodeSplit> chosen;
        {
          ScopedTimer timer(timings_, "split selection");
          backend_.bestNodeSplits(chunkObjective, detail::kClassObjective, chosen);
        }
        {
          ScopedTimer timer(timings_, "offset uncertainty");
          backend_.bestNodeSplits(chunkObjective, detail::kOffsetObjective, chosen);
        }
        for (std::size_t a = c0; a < c1; ++a) {
          const detail::NodeSplit& split = chosen[a - c0];
          bestFeature[a] = split.feature;
          if (split.feature >= 0) best[a] = split.split;
        }
        progress_.throwIfCancelled();
      }

      // Split flags and partition.
      // Per-level arrays are members, so that their memory is not fresh at every level.
      std::vector<std::int32_t>& activeOfSample = activeOfSample_;
      std::vector<std::uint8_t>& flags = flags_;
      std::vector<Feature> nodeFeature(active.size());
      std::vector<float> nodeThreshold(active.size(), 0.0f);
      {
        ScopedTimer timer(timings_, "partition");
        activeOfSample.assign(samples_.size(), -1);
        flags.assign(samples_.size(), 0);
        for (std::size_t a = 0; a < active.size(); ++a) {
          if (bestFeature[a] < 0) continue;
          nodeFeature[a] = features[std::size_t(bestFeature[a])];
          nodeThreshold[a] = best[a].value;
        }
        const long activeCount = long(active.size());
#pragma omp parallel for schedule(dynamic, 4)
        for (long a = 0; a < activeCount; ++a) {
          if (bestFeature[std::size_t(a)] < 0) continue;
          const int node = active[std::size_t(a)];
          std::fill(activeOfSample.begin() + begin_[std::size_t(node)],
                    activeOfSample.begin() + begin_[std::size_t(node)] + count_[std::size_t(node)], std::int32_t(a));
        }
      }
      {
        ScopedTimer timer(timings_, "feature responses");
        for (std::size_t b = 0; b < batches_.size(); ++b) {
          const int first = bindBatch(b);
          (void)first;
          backend_.splitFlags(activeOfSample, nodeFeature, nodeThreshold, int(batches_[b].size()), flags);
        }
      }
      ScopedTimer partitionTimer(timings_, "partition");
      // (Permuting each split node's range inside the per-node loop instead, so that the
      // leaves' samples stay put, was slower on 16 cores: the top levels' few large nodes
      // then copy on one thread each; Standard forest, H200: partition 1.31 → 2.37 s.)
      // Stable partition of each split node's samples (left, then right, each in order),
      // as a permutation that the host arrays and the backend's copy both apply. Nodes
      // own disjoint sample ranges: partitioned in parallel, the children made in order.
      std::vector<std::int32_t>& source = source_;
      source.resize(samples_.size());
      const long sampleCount = long(source.size());
#pragma omp parallel for schedule(static)
      for (long i = 0; i < sampleCount; ++i) source[std::size_t(i)] = std::int32_t(i);
      std::vector<std::int64_t> leftOf(active.size(), 0);
      const long splitCount = long(active.size());
#pragma omp parallel for schedule(dynamic, 4)
      for (long a = 0; a < splitCount; ++a) {
        if (bestFeature[std::size_t(a)] < 0) continue;
        const int node = active[std::size_t(a)];
        const std::int64_t b = begin_[std::size_t(node)], n = count_[std::size_t(node)];
        std::int64_t left = 0;
        for (std::int64_t i = b; i < b + n; ++i) left += flags[std::size_t(i)] ? 1 : 0;
        std::int64_t toLeft = b, toRight = b + left;
        for (std::int64_t i = b; i < b + n; ++i) {
          const std::int64_t to = flags[std::size_t(i)] ? toLeft++ : toRight++;
          source[std::size_t(to)] = std::int32_t(i);
        }
        leftOf[std::size_t(a)] = left;
      }
      std::vector<int> next;
      for (std::size_t a = 0; a < active.size(); ++a) {
        if (bestFeature[a] < 0) continue;
        const int node = active[a];
        const std::int64_t b = begin_[std::size_t(node)], n = count_[std::size_t(node)];
        const std::int64_t left = leftOf[a];
        if (left == 0 || left == n) continue;  // cannot happen for a valid split; keep it a leaf
        TreeNode& parent = nodes_[std::size_t(node)];
        parent.feature = nodeFeature[a];
        parent.threshold = nodeThreshold[a];
        parent.left = int(nodes_.size());
        const int depth = parent.depth + 1;
        for (int side = 0; side < 2; ++side) {
          TreeNode child;
          child.depth = depth;
          nodes_.push_back(child);
          begin_.push_back(side == 0 ? b : b + left);
          count_.push_back(side == 0 ? left : n - left);
          parent_.push_back(node);
          next.push_back(int(nodes_.size()) - 1);
        }
      }
      permute(samples_, source, samplesScratch_);
      permute(origin_, source, originScratch_);
      backend_.permuteSamples(source);
      current = std::move(next);
    }
  }

  /// v[i] = former v[source[i]], through `scratch` (kept, so its memory is not fresh at
  /// every level), on all threads.
  template <class T>
  static void permute(std::vector<T>& v, const std::vector<std::int32_t>& source, std::vector<T>& scratch) {
    scratch.resize(v.size());
    const long n = long(v.size());
#pragma omp parallel for schedule(static)
    for (long i = 0; i < n; ++i) scratch[std::size_t(i)] = v[std::size_t(source[std::size_t(i)])];
    v.swap(scratch);
  }

  /// Per-node pieces of samples whose images are in [first, last) (samples of a node are sorted by image).
  std::vector<HistogramPiece> pieces(const std::vector<NodeSegment>& segments, int first, int last) const {
    std::vector<HistogramPiece> out;
    const std::int64_t maxPiece = backend_.maxPieceSamples();
    for (std::size_t a = 0; a < segments.size(); ++a) {
      const auto b = samples_.begin() + segments[a].begin, e = b + segments[a].count;
      const auto lo = std::lower_bound(b, e, first, [](const TrainingSample& s, int v) { return s.image < v; });
      const auto hi = std::lower_bound(lo, e, last, [](const TrainingSample& s, int v) { return s.image < v; });
      for (std::int64_t i = lo - samples_.begin(); i < hi - samples_.begin(); i += maxPiece) {
        const std::int64_t end = std::min<std::int64_t>(hi - samples_.begin(), i + maxPiece);
        out.push_back(HistogramPiece{std::int32_t(a), std::int32_t(i), std::int32_t(end)});
      }
    }
    return out;
  }

  Tree finish() {
    // Leaf augmentation (Listing 4.1): more samples pushed down the finished tree.
    std::vector<TrainingSample> extra;
    std::vector<Quaternion> extraQ;
    std::vector<std::int32_t> reached;
    Tree tree;
    tree.parameters = p_;
    tree.index = treeIndex_;
    tree.classCount = classCount_;
    tree.nodes = nodes_;
    if (p_.maxAdditionalSamples > 0) {
      const int images = int(frames_.size());
      for (std::size_t b = 0; b < batches_.size(); ++b) {
        const std::vector<const detail::CachedImage*> batch = store_.acquire(batches_[b]);
        const int first = batchFirst(b);
        std::vector<TrainingSample> bs;
        std::vector<Quaternion> bq;
        {
          ScopedTimer timer(timings_, "sampling");
          for (std::size_t i = 0; i < batch.size(); ++i) {
            const int local = first + int(i);
            const int quota = p_.maxAdditionalSamples / images + (local < p_.maxAdditionalSamples % images ? 1 : 0);
            if (quota > 0)
              sampleImage(*batch[i], local, quota, p_, streamOf(kAugment, treeIndex_, 0), classCount_, reader_, bs, bq);
          }
        }
        std::vector<FeatureImagesView> views;
        for (const auto* image : batch) views.push_back(image->view());
        backend_.setImages(views, first);
        std::vector<std::int32_t> r(bs.size(), 0);
        {
          ScopedTimer timer(timings_, "leaf statistics");
          backend_.traverse(tree, bs, int(batch.size()), r);
        }
        extra.insert(extra.end(), bs.begin(), bs.end());
        extraQ.insert(extraQ.end(), bq.begin(), bq.end());
        reached.insert(reached.end(), r.begin(), r.end());
      }
    }
    ScopedTimer timer(timings_, "leaf statistics");
    const int nodeCount = int(nodes_.size());
    std::vector<int> statsIndex(static_cast<std::size_t>(nodeCount), -1);
    int statsCount = 0;
    for (int i = 0; i < nodeCount; ++i)
      if (p_.trainAllDepths || nodes_[std::size_t(i)].isLeaf()) statsIndex[std::size_t(i)] = statsCount++;
    // Extra samples per node (every node on the path when all depths keep statistics).
    std::vector<std::vector<std::int32_t>> extraOf(static_cast<std::size_t>(nodeCount));
    for (std::size_t k = 0; k < extra.size(); ++k)
      for (int node = reached[k]; node >= 0; node = parent_[std::size_t(node)]) {
        if (statsIndex[std::size_t(node)] >= 0) extraOf[std::size_t(node)].push_back(std::int32_t(k));
        if (!p_.trainAllDepths) break;
      }
    struct Sparse {
      std::vector<std::uint32_t> classes, voteBin, voteCount, oriBin, oriCount;
    };
    std::vector<Sparse> sparse(static_cast<std::size_t>(statsCount));
    const VoteCubeGeometry cube = p_.voteCube;
    const OrientationGeometry ori = p_.orientation;
    const int voteBins = cube.bins * cube.bins * cube.bins, oriBins = ori.bins * ori.bins * ori.bins;
#pragma omp parallel
    {
      std::vector<std::uint32_t> votes(static_cast<std::size_t>(voteBins)), orientations(static_cast<std::size_t>(oriBins));
#pragma omp for schedule(dynamic, 4)
      for (int node = 0; node < nodeCount; ++node) {
        const int s = statsIndex[std::size_t(node)];
        if (s < 0) continue;
        Sparse& out = sparse[std::size_t(s)];
        out.classes.assign(std::size_t(classCount_), 0);
        std::fill(votes.begin(), votes.end(), 0u);
        std::fill(orientations.begin(), orientations.end(), 0u);
        auto add = [&](const TrainingSample& t, const Quaternion& q) {
          ++out.classes[std::size_t(t.label)];
          if (t.label == 0) return;
          const int v = voteBinOf(cube, float(t.offset[0] * detail::kOffsetUnit), float(t.offset[1] * detail::kOffsetUnit),
                                  float(t.offset[2] * detail::kOffsetUnit));
          if (v >= 0) ++votes[std::size_t(v)];
          ++orientations[std::size_t(orientationBinOf(ori, q[0], q[1], q[2]))];
        };
        const std::int64_t b = begin_[std::size_t(node)], n = count_[std::size_t(node)];
        for (std::int64_t i = b; i < b + n; ++i)
          add(samples_[std::size_t(i)], quats_[std::size_t(origin_[std::size_t(i)])]);
        for (std::int32_t k : extraOf[std::size_t(node)]) add(extra[std::size_t(k)], extraQ[std::size_t(k)]);
        for (int v = 0; v < voteBins; ++v)
          if (votes[std::size_t(v)]) {
            out.voteBin.push_back(std::uint32_t(v));
            out.voteCount.push_back(votes[std::size_t(v)]);
          }
        for (int v = 0; v < oriBins; ++v)
          if (orientations[std::size_t(v)]) {
            out.oriBin.push_back(std::uint32_t(v));
            out.oriCount.push_back(orientations[std::size_t(v)]);
          }
      }
    }
    for (int i = 0; i < nodeCount; ++i) tree.nodes[std::size_t(i)].statistics = statsIndex[std::size_t(i)];
    for (const Sparse& s : sparse) {
      tree.classCounts.insert(tree.classCounts.end(), s.classes.begin(), s.classes.end());
      tree.voteBin.insert(tree.voteBin.end(), s.voteBin.begin(), s.voteBin.end());
      tree.voteCount.insert(tree.voteCount.end(), s.voteCount.begin(), s.voteCount.end());
      tree.voteBegin.push_back(std::uint32_t(tree.voteBin.size()));
      tree.orientationBin.insert(tree.orientationBin.end(), s.oriBin.begin(), s.oriBin.end());
      tree.orientationCount.insert(tree.orientationCount.end(), s.oriCount.begin(), s.oriCount.end());
      tree.orientationBegin.push_back(std::uint32_t(tree.orientationBin.size()));
    }
    return tree;
  }

  const io::DatasetReader& reader_;
  const TrainingParameters& p_;
  int treeIndex_;
  int classCount_;
  Device device_;
  detail::ImageStore& store_;
  detail::LevelBackend& backend_;
  Progress progress_;
  StageTimings* timings_;
  const TrainingObserver& observer_;
  int trees_;

  std::vector<std::int64_t> frames_;
  std::vector<std::vector<std::int64_t>> batches_;
  std::vector<TrainingSample> samples_, samplesScratch_;
  std::vector<Quaternion> quats_;  ///< in sampling order: sample i's is quats_[origin_[i]]
  /// Where each sample was drawn (its index in quats_), permuted with the samples at every
  /// level: 4 bytes a sample instead of the quaternion's 16.
  std::vector<std::int32_t> origin_, originScratch_;
  std::vector<std::int32_t> activeOfSample_, source_;  ///< grow(): per level
  std::vector<std::uint8_t> flags_;
  std::vector<TreeNode> nodes_;
  std::vector<std::int64_t> begin_, count_;
  std::vector<int> parent_;
};

std::unique_ptr<detail::LevelBackend> makeBackend(const Device& device) {
  if (device.isCpu()) return detail::makeCpuLevelBackend();
#if HF_HAVE_CUDA
  return detail::makeCudaLevelBackend(device);
#else
  throw Error("training on " + device.toString() + ": this build of HoughFusion was built without CUDA");
#endif
}

struct Session {
  io::DatasetReader reader;
  int classCount;
  std::unique_ptr<detail::LevelBackend> backend;
  std::unique_ptr<detail::ImageStore> store;

  Session(const std::filesystem::path& folder, const TrainingParameters& p, const Device& device,
          StageTimings* timings)
      : reader(openReader(folder)), classCount(0) {
    p.validate();
    backend = makeBackend(device);
    {
      ScopedTimer timer(timings, "image loading");
      classCount = scanClassCount(reader);
    }
    const std::size_t limit = p.cacheSizeLimitMiB > 0 ? std::size_t(p.cacheSizeLimitMiB) << 20 : automaticCacheBytes(device);
    store = std::make_unique<detail::ImageStore>(reader, FeatureImageOptions{p.useCIELab, p.useDepthFilling}, device,
                                                 limit, timings);
  }
  static io::DatasetReader openReader(const std::filesystem::path& folder) {
    HF_REQUIRE(std::filesystem::is_directory(folder), "training folder " + folder.string() + " does not exist");
    HF_REQUIRE(io::DatasetReader::isDataset(folder),
               folder.string() + " is not a dataset folder (no camera.json with frame-*.json, here or in subfolders)");
    io::DatasetReader reader(folder);
    HF_REQUIRE(reader.frameCount() > 0, folder.string() + ": the dataset has no frames");
    return reader;
  }
};

}  // namespace

std::vector<Tree> trainForest(const std::filesystem::path& folder, const TrainingParameters& parameters,
                              const Device& device, const Progress& progress, StageTimings* timings,
                              const TrainingObserver& observer) {
  Session session(folder, parameters, device, timings);
  std::vector<Tree> trees;
  for (int t = 0; t < parameters.trees; ++t) {
    const Progress part = progress.portion(double(t) / parameters.trees, double(t + 1) / parameters.trees,
                                           "tree " + std::to_string(t + 1) + "/" + std::to_string(parameters.trees));
    TreeTrainer trainer(session.reader, parameters, t, session.classCount, device, *session.store, *session.backend,
                        part, timings, observer, parameters.trees);
    trees.push_back(trainer.run());
    part.finish();
  }
  return trees;
}

Tree trainTree(const std::filesystem::path& folder, const TrainingParameters& parameters, int treeIndex,
               const Device& device, const Progress& progress, StageTimings* timings,
               const TrainingObserver& observer) {
  HF_REQUIRE(treeIndex >= 0 && treeIndex < parameters.trees, "trainTree: tree index " + std::to_string(treeIndex) +
                                                                 " outside [0, " + std::to_string(parameters.trees) + ")");
  Session session(folder, parameters, device, timings);
  TreeTrainer trainer(session.reader, parameters, treeIndex, session.classCount, device, *session.store,
                      *session.backend, progress, timings, observer, parameters.trees);
  return trainer.run();
}

}  // namespace hf::forest
