#pragma once
// The trainer's bounded cache of per-image data: feature planes (host for the CPU, GPU
// memory for CUDA) plus what sampling needs (depth, mask, objects, camera). Images
// outside the cache are read from disk again when a pass needs them, so a dataset
// larger than memory trains (more slowly).

#include <chrono>
#include <cstdint>
#include <list>
#include <map>
#include <memory>
#include <vector>

#include "hf/core/Device.h"
#include "hf/core/DeviceBuffer.h"
#include "hf/core/Timing.h"
#include "hf/forest/FeatureImages.h"
#include "hf/io/DatasetReader.h"

namespace hf::forest::detail {

struct CachedImage {
  std::int64_t frame = 0;
  FeatureImages host;            ///< CPU backend
  DeviceFeatureImages device;    ///< CUDA backend
  Image<float> depth;            ///< CUDA backend: metres, the query depth (filled if enabled)
  Image<std::uint16_t> mask;     ///< object id per pixel
  std::vector<io::ObjectAnnotation> objects;
  Intrinsics intrinsics;
  std::size_t bytes = 0;

  /// View for the backend that owns the planes.
  FeatureImagesView view() const { return device.width() > 0 ? device.view() : host.view(); }
  /// The query depth in metres (filled if enabled), on the host for sampling; the CPU
  /// backend's planes hold it already, so it is not copied.
  ImageView<const float> queryDepth() const { return host.width() > 0 ? host.depth() : depth.view(); }
};

class ImageStore {
 public:
  ImageStore(const io::DatasetReader& reader, const FeatureImageOptions& options, const Device& device,
             std::size_t limitBytes, StageTimings* timings);

  /// Estimated bytes of one cached frame.
  std::size_t estimatedBytes(std::int64_t frame) const;
  /// Splits frames (in order) into consecutive batches that each fit the cache.
  std::vector<std::vector<std::int64_t>> batches(const std::vector<std::int64_t>& frames) const;
  /// Makes all `frames` resident (loading in parallel, evicting others); returns them in order.
  std::vector<const CachedImage*> acquire(const std::vector<std::int64_t>& frames);

 private:
  /// A cache entry for `frame` that takes raw's mask and objects.
  std::unique_ptr<CachedImage> newImage(std::int64_t frame, io::DatasetFrame& raw) const;
  /// Reads the frames and builds their host planes (CPU backend).
  std::vector<std::unique_ptr<CachedImage>> loadForHost(const std::vector<std::int64_t>& missing);
  /// Reads the frames and builds their planes on the GPU, refilling `recycled` planes.
  std::vector<std::unique_ptr<CachedImage>> loadForDevice(const std::vector<std::int64_t>& missing,
                                                          std::vector<DeviceFeatureImages> recycled);
  /// Adds a loading pass's wall time since `start` to "image loading" and "integral
  /// images", split as the threads spent their time (seconds summed over them).
  void addLoadTimes(std::chrono::steady_clock::time_point start, double loadingSeconds, double planeSeconds) const;

  const io::DatasetReader& reader_;
  FeatureImageOptions options_;
  Device device_;
  std::size_t limitBytes_;
  StageTimings* timings_;
  std::map<std::int64_t, std::unique_ptr<CachedImage>> cache_;
  std::size_t cachedBytes_ = 0;
  std::unique_ptr<DeviceFeatureImagesBuilder> builder_;  ///< CUDA: table and upload buffers kept across frames
};

}  // namespace hf::forest::detail
