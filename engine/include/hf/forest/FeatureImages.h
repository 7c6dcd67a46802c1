#pragma once
// The per-image feature planes (integral images of depth, valid-depth count and three
// colour channels; layout in hf/forest/Feature.h) built from one frame, on the CPU or
// on a CUDA device. Both backends produce bit-identical planes.
//
//   forest::FeatureImages host = forest::computeFeatureImages(frame.color.view(), depth.view(), options);
//   float theta = forest::featureResponse(host.view(), feature, x, y, depth(x, y));
//
//   forest::DeviceFeatureImages gpu = forest::computeFeatureImagesOnDevice(Device::cuda(), color, depth, options);
//   kernel(gpu.view());   // pointers in GPU memory

#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "hf/core/Device.h"
#include "hf/core/DeviceBuffer.h"
#include "hf/core/Image.h"
#include "hf/core/PixelTypes.h"
#include "hf/forest/Feature.h"

namespace hf::forest {

struct FeatureImageOptions {
  bool useCIELab = false;    ///< colour planes in CIELab (D65) instead of RGB
  bool fillDepth = false;    ///< fill missing depth from the nearest valid pixels of the row (Stückler-style)
};

namespace detail {
/// Host memory for feature planes (FeatureImages.cpp): not zeroed (every element is
/// written once), and large blocks are aligned to, rounded up to and advised for
/// transparent huge pages, so the first touch of a frame's ~6 MB costs a few page faults
/// instead of ~1500. Throws std::bad_alloc.
void* allocatePlaneMemory(std::size_t bytes);
void freePlaneMemory(void* p);
}  // namespace detail

/// Host feature planes of one image (value type). The planes and the query depth share
/// one block of plane memory (allocatePlaneMemory: whole huge pages, not zeroed), so a
/// frame's first touch costs a few page faults instead of ~800 (a fresh page costs
/// ~10 µs on a VM).
class FeatureImages {
 public:
  FeatureImages() = default;
  FeatureImages(const FeatureImages& other);
  FeatureImages& operator=(const FeatureImages& other);
  FeatureImages(FeatureImages&&) noexcept = default;
  FeatureImages& operator=(FeatureImages&&) noexcept = default;
  int width() const { return width_; }
  int height() const { return height_; }
  bool useCIELab() const { return cieLab_; }
  /// [height+1, width+1, kFeaturePlaneCount] interleaved integral planes.
  std::span<const std::uint32_t> planes() const { return {planes_, planeCount()}; }
  /// [height, width] depth in metres used for queries (filled if fillDepth), 0 = none.
  ImageView<const float> depth() const;
  /// A view for CPU code (host pointers).
  FeatureImagesView view() const;
  /// Bytes held (planes + depth).
  std::size_t sizeBytes() const { return planeCount() * 4 + pixelCount() * sizeof(float); }

 private:
  friend FeatureImages computeFeatureImages(ImageView<const Rgb8>, ImageView<const float>, const FeatureImageOptions&);
  std::size_t planeCount() const {
    return width_ > 0 ? std::size_t(width_ + 1) * std::size_t(height_ + 1) * kFeaturePlaneCount : 0;
  }
  std::size_t pixelCount() const { return std::size_t(width_) * std::size_t(height_); }
  /// Allocates the block for width × height (contents undefined).
  void allocate(int width, int height);
  struct Free {
    void operator()(std::byte* p) const { detail::freePlaneMemory(p); }
  };
  int width_ = 0, height_ = 0;
  bool cieLab_ = false;
  std::unique_ptr<std::byte, Free> block_;  ///< planes, then the depth (64-byte aligned)
  std::uint32_t* planes_ = nullptr;
  float* depth_ = nullptr;
};

class DeviceFeatureImagesBuilder;

/// Feature planes in GPU memory (move-only).
class DeviceFeatureImages {
 public:
  DeviceFeatureImages() = default;
  int width() const { return width_; }
  int height() const { return height_; }
  bool useCIELab() const { return cieLab_; }
  /// A view for CUDA kernels (device pointers).
  FeatureImagesView view() const;
  /// Copies the planes back (for tests and inspection), in FeatureImages::planes()'s
  /// interleaved layout (the GPU keeps them planar: PlaneLayout::planar).
  std::vector<std::uint32_t> planesToHost() const;
  std::vector<float> depthToHost() const { return depth_.toHost(); }

 private:
  friend class DeviceFeatureImagesBuilder;
  int width_ = 0, height_ = 0;
  bool cieLab_ = false;
  DeviceBuffer<std::uint32_t> planes_;
  DeviceBuffer<float> depth_;
  DeviceBuffer<std::int16_t> pixelColour_;  ///< [3, height, width] (FeatureImagesView::pixelColour)
};

/// Builds feature planes of successive frames on one CUDA device, keeping the colour
/// table and the upload buffers from frame to frame (a trainer's image cache, a frame
/// loop): per frame only the uploads, the kernels and, unless recycled, the planes'
/// allocation; no free and no device-wide synchronisation.
class DeviceFeatureImagesBuilder {
 public:
  /// Throws hf::Error when the device is not CUDA or this build has no CUDA.
  explicit DeviceFeatureImagesBuilder(const Device& device);
  /// Uploads a host frame (colour and depth in metres, same size) and builds its planes,
  /// into `recycled`'s memory when that has the frame's size. The planes are ready for
  /// work queued after this on the device's default stream; synchronize(device) before
  /// the host reads them.
  DeviceFeatureImages build(ImageView<const Rgb8> color, ImageView<const float> depth,
                            const FeatureImageOptions& options, DeviceFeatureImages recycled = {});
  /// The same for a frame already in GPU memory (contiguous [height, width]).
  DeviceFeatureImages buildFromDevice(const Rgb8* deviceColor,  // [height, width]
                                      const float* deviceDepth,  // [height, width] metres
                                      int width, int height, const FeatureImageOptions& options,
                                      DeviceFeatureImages recycled = {});

 private:
  Device device_;
  DeviceBuffer<float> table_;  ///< [256] sRGB → linear
  DeviceBuffer<Rgb8> color_;   ///< upload buffers
  DeviceBuffer<float> depth_;
};

/// Builds the planes on the CPU (all cores). colour and depth (metres, 0 = none) must
/// have the same size; throws hf::Error otherwise.
FeatureImages computeFeatureImages(ImageView<const Rgb8> color, ImageView<const float> depth,
                                   const FeatureImageOptions& options);

/// Uploads a host frame and builds its planes on a CUDA device; throws hf::Error when
/// the device is not CUDA or this build has no CUDA.
DeviceFeatureImages computeFeatureImagesOnDevice(const Device& device, ImageView<const Rgb8> color,
                                                 ImageView<const float> depth, const FeatureImageOptions& options);

/// Builds the planes from a frame already in GPU memory (contiguous [height, width]
/// colour and depth in metres), on `device`. Only in CUDA builds (throws otherwise).
DeviceFeatureImages computeFeatureImagesCuda(const Rgb8* deviceColor,  // [height, width]
                                             const float* deviceDepth,  // [height, width] metres
                                             int width, int height, const FeatureImageOptions& options,
                                             const Device& device);

/// Converts depth in millimetres (0 = none) to metres, as the trainer does for
/// dataset frames.
Image<float> depthMetresFromMillimetres(const Image<std::uint16_t>& depthMm, double metresPerUnit = 0.001);

}  // namespace hf::forest
