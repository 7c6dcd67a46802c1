#include "hf/forest/FeatureImages.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <new>
#include <string>
#include <utility>

#include "forest/FeatureImagesBackends.h"
#include "hf/Config.h"
#include "hf/core/Error.h"
#include "hf/core/HugePages.h"

namespace hf::forest {

namespace detail {
const float* srgbLinearTable() {
  static const std::array<float, 256> table = [] {
    std::array<float, 256> t{};
    for (int i = 0; i < 256; ++i) {
      const double e = double(i) / 255.0;
      t[std::size_t(i)] = float(e <= 0.04045 ? e / 12.92 : std::pow((e + 0.055) / 1.055, 2.4));
    }
    return t;
  }();
  return table.data();
}

void* allocatePlaneMemory(std::size_t bytes) {
  if (bytes < 2 * kHugePageBytes) {
    if (void* p = std::malloc(bytes ? bytes : 1)) return p;
    throw std::bad_alloc();
  }
  // Aligned to and rounded up to huge pages, all of them advised: the tail of a block
  // (a frame's planes are 5.9 MiB) in 4 KiB pages took most of a frame's page faults.
  const std::size_t rounded = (bytes + kHugePageBytes - 1) / kHugePageBytes * kHugePageBytes;
  void* p = std::aligned_alloc(kHugePageBytes, rounded);
  if (!p) throw std::bad_alloc();
  adviseHugePages(p, rounded);
  return p;
}

void freePlaneMemory(void* p) { std::free(p); }

}  // namespace detail

namespace {
void checkSizes(ImageView<const Rgb8> color, ImageView<const float> depth) {
  HF_REQUIRE(!color.empty() && color.width == depth.width && color.height == depth.height,
             "feature images: colour is " + std::to_string(color.width) + "x" + std::to_string(color.height) +
                 " but depth is " + std::to_string(depth.width) + "x" + std::to_string(depth.height));
  HF_REQUIRE(color.contiguous() && depth.contiguous(), "feature images: colour and depth must be contiguous");
}
float colourScaleOf(bool lab) { return lab ? 1.0f / float(kLabFixedPointScale) : 1.0f; }
}  // namespace

void FeatureImages::allocate(int width, int height) {
  width_ = width;
  height_ = height;
  const std::size_t depthAt = (planeCount() * 4 + 63) / 64 * 64;
  block_.reset(static_cast<std::byte*>(detail::allocatePlaneMemory(depthAt + pixelCount() * sizeof(float))));
  planes_ = reinterpret_cast<std::uint32_t*>(block_.get());
  depth_ = reinterpret_cast<float*>(block_.get() + depthAt);
}

FeatureImages::FeatureImages(const FeatureImages& other) { *this = other; }

FeatureImages& FeatureImages::operator=(const FeatureImages& other) {
  if (this == &other) return *this;
  if (!other.block_) {
    *this = FeatureImages();
    return *this;
  }
  allocate(other.width_, other.height_);
  cieLab_ = other.cieLab_;
  std::copy(other.planes_, other.planes_ + planeCount(), planes_);
  std::copy(other.depth_, other.depth_ + pixelCount(), depth_);
  return *this;
}

// Out of line: nvcc warns (#554) about ImageView<const float>'s conversion operator
// wherever a header instantiates that class.
ImageView<const float> FeatureImages::depth() const { return ImageView<const float>{depth_, width_, height_, width_}; }

FeatureImagesView FeatureImages::view() const {
  return FeatureImagesView{planes_, depth_, width_, height_, colourScaleOf(cieLab_), PlaneLayout::interleaved()};
}

FeatureImagesView DeviceFeatureImages::view() const {
  return FeatureImagesView{planes_.data(), depth_.data(), width_, height_, colourScaleOf(cieLab_),
                           PlaneLayout::planar(width_, height_), pixelColour_.data()};
}

std::vector<std::uint32_t> DeviceFeatureImages::planesToHost() const {
  const std::vector<std::uint32_t> planar = planes_.toHost();
  std::vector<std::uint32_t> interleaved(planar.size());
  const PlaneLayout layout = PlaneLayout::planar(width_, height_);
  const std::int64_t pixels = std::int64_t(width_ + 1) * std::int64_t(height_ + 1);
  for (std::int64_t i = 0; i < pixels && !planar.empty(); ++i)
    for (int p = 0; p < kFeaturePlaneCount; ++p)
      interleaved[std::size_t(i * kFeaturePlaneCount + p)] = planar[std::size_t(layout.index(p, i))];
  return interleaved;
}

FeatureImages computeFeatureImages(ImageView<const Rgb8> color, ImageView<const float> depth,
                                   const FeatureImageOptions& options) {
  checkSizes(color, depth);
  FeatureImages result;
  result.allocate(color.width, color.height);  // every plane element and depth pixel is written below
  result.cieLab_ = options.useCIELab;
  detail::featurePlanesCpu(color.data, depth.data, result.depth_, result.planes_, detail::srgbLinearTable(),
                           color.width, color.height, options.useCIELab, options.fillDepth);
  return result;
}

DeviceFeatureImagesBuilder::DeviceFeatureImagesBuilder(const Device& device) : device_(device) {
#if HF_HAVE_CUDA
  HF_REQUIRE(device.isCuda(), "feature images on the GPU need a CUDA device, got " + device.toString());
  table_ = DeviceBuffer<float>(256, device);
  table_.upload(detail::srgbLinearTable(), 256);
#else
  throw Error("feature images on " + device.toString() + ": this build of HoughFusion was built without CUDA");
#endif
}

DeviceFeatureImages DeviceFeatureImagesBuilder::buildFromDevice(const Rgb8* deviceColor, const float* deviceDepth,
                                                                int width, int height,
                                                                const FeatureImageOptions& options,
                                                                DeviceFeatureImages recycled) {
#if HF_HAVE_CUDA
  HF_REQUIRE(width > 0 && height > 0, "feature images on the GPU: empty image");
  const std::size_t planeCount = std::size_t(width + 1) * std::size_t(height + 1) * kFeaturePlaneCount;
  const std::size_t pixels = std::size_t(width) * std::size_t(height);
  DeviceFeatureImages result = std::move(recycled);
  if (result.planes_.size() != planeCount) result.planes_ = DeviceBuffer<std::uint32_t>(planeCount, device_);
  if (result.depth_.size() != pixels) result.depth_ = DeviceBuffer<float>(pixels, device_);
  if (result.pixelColour_.size() != 3 * pixels) result.pixelColour_ = DeviceBuffer<std::int16_t>(3 * pixels, device_);
  result.width_ = width;
  result.height_ = height;
  result.cieLab_ = options.useCIELab;
  detail::featurePlanesCuda(deviceColor, deviceDepth, result.depth_.data(), result.planes_.data(), table_.data(),
                            width, height, options.useCIELab, options.fillDepth, result.pixelColour_.data());
  return result;
#else
  (void)deviceColor, (void)deviceDepth, (void)width, (void)height, (void)options, (void)recycled;
  throw Error("feature images on " + device_.toString() + ": this build of HoughFusion was built without CUDA");
#endif
}

DeviceFeatureImages DeviceFeatureImagesBuilder::build(ImageView<const Rgb8> color, ImageView<const float> depth,
                                                      const FeatureImageOptions& options,
                                                      DeviceFeatureImages recycled) {
  checkSizes(color, depth);
  makeCurrent(device_);  // any thread may build (the trainer's loading threads do, one at a time)
  const std::size_t n = std::size_t(color.pixelCount());
  if (color_.size() != n) {
    color_ = DeviceBuffer<Rgb8>(n, device_);
    depth_ = DeviceBuffer<float>(n, device_);
  }
  // Ordered after the kernels of the previous frame on the default stream, which read
  // these buffers; the host buffers are free again when the copies return.
  color_.upload(color.data, n);
  depth_.upload(depth.data, n);
  return buildFromDevice(color_.data(), depth_.data(), color.width, color.height, options, std::move(recycled));
}

DeviceFeatureImages computeFeatureImagesCuda(const Rgb8* deviceColor, const float* deviceDepth, int width,
                                             int height, const FeatureImageOptions& options, const Device& device) {
  DeviceFeatureImagesBuilder builder(device);
  DeviceFeatureImages result = builder.buildFromDevice(deviceColor, deviceDepth, width, height, options);
  synchronize(device);
  return result;
}

DeviceFeatureImages computeFeatureImagesOnDevice(const Device& device, ImageView<const Rgb8> color,
                                                 ImageView<const float> depth, const FeatureImageOptions& options) {
  checkSizes(color, depth);
  DeviceFeatureImagesBuilder builder(device);
  DeviceFeatureImages result = builder.build(color, depth, options);
  synchronize(device);
  return result;
}

namespace detail {
void depthMetresInto(const Image<std::uint16_t>& depthMm, double metresPerUnit, Image<float>& out) {
  if (!out.sameSize(depthMm)) out.resize(depthMm.width(), depthMm.height());  // every pixel is written below
  const float scale = float(metresPerUnit);
  const std::int64_t n = depthMm.pixelCount();
  for (std::int64_t i = 0; i < n; ++i) out.data()[i] = depthMm.data()[i] ? float(depthMm.data()[i]) * scale : 0.0f;
}
}  // namespace detail

Image<float> depthMetresFromMillimetres(const Image<std::uint16_t>& depthMm, double metresPerUnit) {
  Image<float> out;
  detail::depthMetresInto(depthMm, metresPerUnit, out);
  return out;
}

}  // namespace hf::forest
