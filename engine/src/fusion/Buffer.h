#pragma once
// Buffer<T>: an array in the memory of a Device: zeroed host memory (calloc, so a
// large volume is not touched until used) for the CPU, a DeviceBuffer for CUDA. The
// fusion state keeps all its images and the volume in these.

#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <string>

#include "hf/core/Device.h"
#include "hf/core/DeviceBuffer.h"
#include "hf/core/Error.h"
#include "hf/core/HugePages.h"

namespace hf::fusion::detail {

struct FreeDeleter {
  void operator()(void* p) const noexcept { std::free(p); }
};

/// Physical memory of this machine in bytes (0 when unknown).
std::uint64_t hostPhysicalMemory();

template <class T>
class Buffer {
 public:
  Buffer() = default;
  /// `count` zeroed elements on `device`; `what` names the buffer in errors.
  Buffer(const Device& device, std::size_t count, const std::string& what = "buffer") : device_(device), size_(count) {
    if (count == 0) return;
    const std::uint64_t bytes = std::uint64_t(count) * sizeof(T);
    if (device.isCuda()) {
      gpu_ = DeviceBuffer<T>(count, device);
      gpu_.zero();
      return;
    }
    const std::uint64_t physical = hostPhysicalMemory();
    if (physical > 0 && bytes > physical)
      throw Error(what + ": asked for " + std::to_string(bytes >> 20) + " MiB, more than this machine's " +
                  std::to_string(physical >> 20) + " MiB of memory");
    host_.reset(static_cast<T*>(std::calloc(count, sizeof(T))));
    if (!host_) throw Error(what + ": could not allocate " + std::to_string(bytes >> 20) + " MiB of host memory");
    if (bytes >= 4 * kHugePageBytes) adviseHugePages(host_.get(), bytes);  // volumes, not small images
  }

  T* data() { return device_.isCuda() ? gpu_.data() : host_.get(); }
  const T* data() const { return device_.isCuda() ? gpu_.data() : host_.get(); }
  std::size_t size() const { return size_; }
  std::size_t sizeBytes() const { return size_ * sizeof(T); }
  const Device& device() const { return device_; }

  void zero() {
    if (size_ == 0) return;
    if (device_.isCuda())
      gpu_.zero();
    else
      std::memset(static_cast<void*>(host_.get()), 0, sizeBytes());
  }
  /// Copies `size()` elements from host memory.
  void upload(const T* host) {
    if (size_ == 0) return;
    if (device_.isCuda())
      gpu_.upload(host, size_);
    else
      std::memcpy(static_cast<void*>(host_.get()), host, sizeBytes());
  }
  /// Copies `size()` elements to host memory.
  void download(T* host) const {
    if (size_ == 0) return;
    if (device_.isCuda())
      gpu_.download(host, size_);
    else
      std::memcpy(static_cast<void*>(host), host_.get(), sizeBytes());
  }

 private:
  Device device_;
  std::size_t size_ = 0;
  std::unique_ptr<T, FreeDeleter> host_;
  DeviceBuffer<T> gpu_;
};

}  // namespace hf::fusion::detail
