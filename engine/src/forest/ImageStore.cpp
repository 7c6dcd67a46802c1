#include "forest/ImageStore.h"

#include <algorithm>
#include <chrono>
#include <exception>
#include <mutex>
#include <utility>
#include <set>

#include "forest/FeatureImagesBackends.h"
#include "hf/core/Error.h"

namespace hf::forest::detail {

ImageStore::ImageStore(const io::DatasetReader& reader, const FeatureImageOptions& options, const Device& device,
                       std::size_t limitBytes, StageTimings* timings)
    : reader_(reader), options_(options), device_(device), limitBytes_(limitBytes), timings_(timings) {}

std::size_t ImageStore::estimatedBytes(std::int64_t frame) const {
  const Intrinsics& k = reader_.info(reader_.sequenceOf(frame)).intrinsics;
  const std::size_t w = std::size_t(k.width), h = std::size_t(k.height);
  // On the GPU also the colour planes' per-pixel values (3 × int16).
  return (w + 1) * (h + 1) * kFeaturePlaneCount * 4 + w * h * (4 + 4 + 2 + (device_.isCuda() ? 6 : 0));
}

std::vector<std::vector<std::int64_t>> ImageStore::batches(const std::vector<std::int64_t>& frames) const {
  std::vector<std::vector<std::int64_t>> out;
  std::size_t bytes = 0;
  for (std::int64_t f : frames) {
    const std::size_t b = estimatedBytes(f);
    if (out.empty() || (bytes + b > limitBytes_ && !out.back().empty())) {
      out.emplace_back();
      bytes = 0;
    }
    out.back().push_back(f);
    bytes += b;
  }
  return out;
}

std::unique_ptr<CachedImage> ImageStore::newImage(std::int64_t frame, io::DatasetFrame& raw) const {
  auto image = std::make_unique<CachedImage>();
  image->frame = frame;
  image->intrinsics = reader_.info(reader_.sequenceOf(frame)).intrinsics;
  image->mask = std::move(raw.mask);
  image->objects = std::move(raw.objects);
  image->bytes = estimatedBytes(frame);
  return image;
}

std::vector<std::unique_ptr<CachedImage>> ImageStore::loadForHost(const std::vector<std::int64_t>& missing) {
  // One pass per frame: decode, depth in metres, planes. The frame's decoded colour and
  // depth are still in cache when the planes read them, and its temporaries (~2.7 MB a
  // frame) are freed before the thread's next frame, so malloc hands the same memory out
  // again; reading the whole batch first kept ~0.8 GB of them alive per 300 frames, all
  // fresh pages (page faults and kernel zeroing were ~10 % of a 1-tree profile).
  std::vector<std::unique_ptr<CachedImage>> loaded(missing.size());
  std::vector<std::exception_ptr> errors(missing.size());
  const long n = long(missing.size());
  double loadingSeconds = 0, planeSeconds = 0;  // summed over the threads
  const auto start = std::chrono::steady_clock::now();
#pragma omp parallel reduction(+ : loadingSeconds, planeSeconds)
  {
    Image<float> depth;  // the thread's depth in metres, reused from frame to frame
#pragma omp for schedule(dynamic, 1)
    for (long i = 0; i < n; ++i) {
      try {
        const std::size_t k = std::size_t(i);
        const auto t0 = std::chrono::steady_clock::now();
        io::DatasetFrame raw = reader_.read(missing[k]);
        const auto t1 = std::chrono::steady_clock::now();
        depthMetresInto(raw.depthMm, reader_.info(reader_.sequenceOf(missing[k])).depthUnitMetres, depth);
        auto image = newImage(missing[k], raw);
        image->host = computeFeatureImages(raw.color.view(), depth.view(), options_);
        loaded[k] = std::move(image);
        const auto t2 = std::chrono::steady_clock::now();
        loadingSeconds += std::chrono::duration<double>(t1 - t0).count();
        planeSeconds += std::chrono::duration<double>(t2 - t1).count();
      } catch (...) {
        errors[std::size_t(i)] = std::current_exception();
      }
    }
  }
  addLoadTimes(start, loadingSeconds, planeSeconds);
  for (auto& e : errors)
    if (e) std::rethrow_exception(e);
  return loaded;
}

std::vector<std::unique_ptr<CachedImage>> ImageStore::loadForDevice(const std::vector<std::int64_t>& missing,
                                                                    std::vector<DeviceFeatureImages> recycled) {
  // As loadForHost, one pass per frame on every thread: decode, depth in metres, then the
  // upload and the planes' kernels, one thread at a time (the builder's upload buffers
  // are shared; the copies and kernels queue on the device's default stream, one
  // synchronisation for the batch), while the other threads decode. Decoding the whole
  // batch first had kept every decoded frame alive (fresh pages) and left the device
  // idle until the last frame was read.
  if (!builder_) builder_ = std::make_unique<DeviceFeatureImagesBuilder>(device_);
  std::vector<std::unique_ptr<CachedImage>> loaded(missing.size());
  std::vector<std::exception_ptr> errors(missing.size());
  std::mutex deviceMutex;
  const long n = long(missing.size());
  double loadingSeconds = 0, planeSeconds = 0;  // summed over the threads
  const auto start = std::chrono::steady_clock::now();
#pragma omp parallel for schedule(dynamic, 1) reduction(+ : loadingSeconds, planeSeconds)
  for (long i = 0; i < n; ++i) {
    try {
      const std::size_t k = std::size_t(i);
      const auto t0 = std::chrono::steady_clock::now();
      io::DatasetFrame raw = reader_.read(missing[k]);
      const auto t1 = std::chrono::steady_clock::now();
      auto image = newImage(missing[k], raw);
      image->depth = depthMetresFromMillimetres(raw.depthMm, reader_.info(reader_.sequenceOf(missing[k])).depthUnitMetres);
      HF_REQUIRE(raw.color.sameSize(image->depth),
                 reader_.paths(missing[k]).color.string() + ": colour and depth sizes differ");
      {
        const std::lock_guard<std::mutex> lock(deviceMutex);
        DeviceFeatureImages reuse;
        if (!recycled.empty()) {
          reuse = std::move(recycled.back());
          recycled.pop_back();
        }
        image->device = builder_->build(raw.color.view(), image->depth.view(), options_, std::move(reuse));
        if (options_.fillDepth) {
          // Sampling must see the filled depth the planes were built from.
          const std::vector<float> filled = image->device.depthToHost();
          std::copy(filled.begin(), filled.end(), image->depth.data());
        }
      }
      loaded[k] = std::move(image);
      const auto t2 = std::chrono::steady_clock::now();
      loadingSeconds += std::chrono::duration<double>(t1 - t0).count();
      planeSeconds += std::chrono::duration<double>(t2 - t1).count();
    } catch (...) {
      errors[std::size_t(i)] = std::current_exception();
    }
  }
  synchronize(device_);
  addLoadTimes(start, loadingSeconds, planeSeconds);
  for (auto& e : errors)
    if (e) std::rethrow_exception(e);
  return loaded;
}

void ImageStore::addLoadTimes(std::chrono::steady_clock::time_point start, double loadingSeconds,
                              double planeSeconds) const {
  if (!timings_) return;
  // The pass's wall time, split between the two stages as the threads spent it.
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const double sum = loadingSeconds + planeSeconds;
  const double share = sum > 0 ? loadingSeconds / sum : 0.5;
  timings_->add("image loading", wall * share);
  timings_->add("integral images", wall * (1 - share));
}

std::vector<const CachedImage*> ImageStore::acquire(const std::vector<std::int64_t>& frames) {
  const std::set<std::int64_t> wanted(frames.begin(), frames.end());
  std::vector<std::int64_t> missing;
  std::size_t neededBytes = 0;
  for (std::int64_t f : frames)
    if (!cache_.count(f)) {
      missing.push_back(f);
      neededBytes += estimatedBytes(f);
    }
  // Evict what this batch does not need until the new images fit; the GPU planes of
  // evicted frames are refilled by this batch's frames (same size) instead of freed.
  std::vector<DeviceFeatureImages> recycled;
  for (auto it = cache_.begin(); it != cache_.end() && cachedBytes_ + neededBytes > limitBytes_;) {
    if (!wanted.count(it->first)) {
      cachedBytes_ -= it->second->bytes;
      if (it->second->device.width() > 0 && recycled.size() < missing.size())
        recycled.push_back(std::move(it->second->device));
      it = cache_.erase(it);
    } else {
      ++it;
    }
  }
  if (!missing.empty()) {
    std::vector<std::unique_ptr<CachedImage>> loaded =
        device_.isCuda() ? loadForDevice(missing, std::move(recycled)) : loadForHost(missing);
    for (auto& image : loaded) {
      cachedBytes_ += image->bytes;
      const std::int64_t f = image->frame;
      cache_[f] = std::move(image);
    }
  }
  std::vector<const CachedImage*> out;
  out.reserve(frames.size());
  for (std::int64_t f : frames) out.push_back(cache_.at(f).get());
  return out;
}

}  // namespace hf::forest::detail
