#pragma once
// DeviceGuard: makes an object's CUDA device the calling thread's current one for a
// scope and restores the device that was current before. Kernel launches, copies and
// frees go to the thread's current device, and each thread has its own; an object built
// for cuda:1 and called from a thread whose current device is cuda:0 would otherwise
// launch on cuda:0. Every engine object that owns device memory opens one in each call
// that touches it (construction, per-frame work, queries, destruction):
//
//   FrameDetections Detector::detect(...) {
//     const DeviceGuard guard(device_);   // cuda:N current until the call returns
//     ...
//   }
//
// For the CPU a guard does nothing (and needs no CUDA in the build).

#include <new>

#include "hf/core/Device.h"

namespace hf {

class DeviceGuard {
 public:
  /// Makes `device` current (CUDA); throws hf::DeviceError when the runtime refuses.
  explicit DeviceGuard(const Device& device);
  /// The same for destructors and moves: a failure leaves the current device as it was
  /// and is reported on stderr, never thrown.
  DeviceGuard(const Device& device, std::nothrow_t) noexcept;
  /// Makes the previous device current again (never throws).
  ~DeviceGuard();
  DeviceGuard(const DeviceGuard&) = delete;
  DeviceGuard& operator=(const DeviceGuard&) = delete;

  /// True when the guard switched devices and will switch back.
  bool switched() const { return previous_ >= 0; }
  /// The CUDA device index current before the guard, or -1 when it switched nothing.
  int previous() const { return previous_; }

 private:
  int previous_ = -1;
};

/// The calling thread's current CUDA device index; throws hf::DeviceError without CUDA.
int currentCudaDevice();

}  // namespace hf
