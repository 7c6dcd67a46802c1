#pragma once
// RAII GPU memory. DeviceBuffer<T> owns a CUDA allocation; DeviceImage<T> adds a
// width and height. Copies are checked (sizes must match; CUDA errors become
// hf::Error). In a build without CUDA, creating one throws a clear error.
// These headers need no CUDA include, so host-only code can hold device buffers.

#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include "hf/core/Device.h"
#include "hf/core/Error.h"
#include "hf/core/Image.h"

namespace hf::detail {
void* cudaAllocate(std::size_t bytes, int deviceIndex);  // throws, naming bytes asked and free
void cudaRelease(void* pointer, int deviceIndex) noexcept;
void cudaCopyToDevice(void* dst, const void* src, std::size_t bytes);
void cudaCopyToHost(void* dst, const void* src, std::size_t bytes);
void cudaCopyOnDevice(void* dst, const void* src, std::size_t bytes);
void cudaZero(void* dst, std::size_t bytes);
void cudaMakeCurrent(int deviceIndex);
void cudaSynchronize(int deviceIndex);
}  // namespace hf::detail

namespace hf {

/// Makes a CUDA device the calling thread's current one, which its kernel launches and
/// copies go to (each thread has its own; no-op for the CPU).
inline void makeCurrent(const Device& device) {
  if (device.isCuda()) detail::cudaMakeCurrent(device.index());
}

/// Waits until all work queued on the device has finished (no-op for the CPU).
inline void synchronize(const Device& device) {
  if (device.isCuda()) detail::cudaSynchronize(device.index());
}

template <class T>
class DeviceBuffer {
 public:
  DeviceBuffer() = default;
  /// Allocates `count` uninitialised elements on a CUDA device.
  explicit DeviceBuffer(std::size_t count, Device device = Device::cuda()) : device_(device) {
    HF_REQUIRE(device.isCuda(), "DeviceBuffer needs a CUDA device, got " + device.toString());
    if (count > 0) data_ = static_cast<T*>(detail::cudaAllocate(count * sizeof(T), device.index()));
    size_ = count;
  }
  static DeviceBuffer fromHost(const std::vector<T>& host, Device device = Device::cuda()) {
    DeviceBuffer buffer(host.size(), device);
    buffer.upload(host.data(), host.size());
    return buffer;
  }

  DeviceBuffer(const DeviceBuffer&) = delete;
  DeviceBuffer& operator=(const DeviceBuffer&) = delete;
  DeviceBuffer(DeviceBuffer&& other) noexcept { swap(other); }
  DeviceBuffer& operator=(DeviceBuffer&& other) noexcept {
    if (this != &other) {
      reset();
      swap(other);
    }
    return *this;
  }
  ~DeviceBuffer() { reset(); }

  void reset() noexcept {
    if (data_) detail::cudaRelease(data_, device_.index());
    data_ = nullptr;
    size_ = 0;
  }
  void swap(DeviceBuffer& other) noexcept {
    std::swap(data_, other.data_);
    std::swap(size_, other.size_);
    std::swap(device_, other.device_);
  }

  T* data() { return data_; }
  const T* data() const { return data_; }
  std::size_t size() const { return size_; }
  std::size_t sizeBytes() const { return size_ * sizeof(T); }
  bool empty() const { return size_ == 0; }
  const Device& device() const { return device_; }

  void upload(const T* host, std::size_t count) {
    checkCount(count, "upload");
    if (count) detail::cudaCopyToDevice(data_, host, count * sizeof(T));
  }
  void upload(const std::vector<T>& host) { upload(host.data(), host.size()); }
  void download(T* host, std::size_t count) const {
    checkCount(count, "download");
    if (count) detail::cudaCopyToHost(host, data_, count * sizeof(T));
  }
  std::vector<T> toHost() const {
    std::vector<T> host(size_);
    download(host.data(), size_);
    return host;
  }
  void copyFrom(const DeviceBuffer& other) {
    checkCount(other.size(), "copy");
    if (size_) detail::cudaCopyOnDevice(data_, other.data_, sizeBytes());
  }
  void zero() {
    if (size_) detail::cudaZero(data_, sizeBytes());
  }

 private:
  void checkCount(std::size_t count, const char* what) const {
    HF_REQUIRE(count == size_, std::string("DeviceBuffer ") + what + ": " + std::to_string(count) +
                                   " elements for a buffer of " + std::to_string(size_));
  }
  T* data_ = nullptr;
  std::size_t size_ = 0;
  Device device_;
};

/// A contiguous image in GPU memory.
template <class T>
class DeviceImage {
 public:
  DeviceImage() = default;
  DeviceImage(int width, int height, Device device = Device::cuda())
      : buffer_(std::size_t(width) * std::size_t(height), device), width_(width), height_(height) {}
  static DeviceImage fromHost(const Image<T>& image, Device device = Device::cuda()) {
    DeviceImage result(image.width(), image.height(), device);
    result.upload(image);
    return result;
  }

  void upload(const Image<T>& image) {
    HF_REQUIRE(image.sameSize(width_, height_),
               "DeviceImage upload: image is " + std::to_string(image.width()) + "x" +
                   std::to_string(image.height()) + ", device image " + std::to_string(width_) + "x" +
                   std::to_string(height_));
    buffer_.upload(image.data(), std::size_t(image.pixelCount()));
  }
  Image<T> toHost() const {
    Image<T> image(width_, height_);
    buffer_.download(image.data(), std::size_t(image.pixelCount()));
    return image;
  }

  int width() const { return width_; }
  int height() const { return height_; }
  ImageView<T> view() { return ImageView<T>{buffer_.data(), width_, height_, width_}; }
  ImageView<const T> view() const { return ImageView<const T>{buffer_.data(), width_, height_, width_}; }
  DeviceBuffer<T>& buffer() { return buffer_; }
  const DeviceBuffer<T>& buffer() const { return buffer_; }

 private:
  DeviceBuffer<T> buffer_;
  int width_ = 0;
  int height_ = 0;
};

}  // namespace hf
