#include "hf/core/DeviceGuard.h"

#include <cstdio>

#include "hf/Config.h"
#include "hf/core/Error.h"

#if HF_HAVE_CUDA
#include <cuda_runtime_api.h>

#include "hf/core/CudaCheck.h"
#endif

namespace hf {

#if HF_HAVE_CUDA

int currentCudaDevice() {
  int index = 0;
  HF_CUDA_CHECK(cudaGetDevice(&index));
  return index;
}

DeviceGuard::DeviceGuard(const Device& device) {
  if (!device.isCuda()) return;
  const int current = currentCudaDevice();
  if (current == device.index()) return;  // nothing to switch, nothing to restore
  HF_CUDA_CHECK(cudaSetDevice(device.index()));
  previous_ = current;
}

DeviceGuard::DeviceGuard(const Device& device, std::nothrow_t) noexcept {
  if (!device.isCuda()) return;
  int current = 0;
  cudaError_t status = cudaGetDevice(&current);
  if (status == cudaSuccess && current == device.index()) return;
  if (status == cudaSuccess) status = cudaSetDevice(device.index());
  if (status != cudaSuccess) {
    cudaGetLastError();
    std::fprintf(stderr, "HoughFusion: cannot make %s current: %s\n", device.toString().c_str(),
                 cudaGetErrorString(status));
    return;
  }
  previous_ = current;
}

DeviceGuard::~DeviceGuard() {
  if (previous_ < 0) return;
  const cudaError_t status = cudaSetDevice(previous_);
  if (status != cudaSuccess) {
    cudaGetLastError();
    std::fprintf(stderr, "HoughFusion: cannot make cuda:%d current again: %s\n", previous_,
                 cudaGetErrorString(status));
  }
}

#else  // no CUDA in this build: a CUDA Device cannot be made (Device::cuda throws)

int currentCudaDevice() { throw DeviceError("no current CUDA device: this build of HoughFusion has no CUDA backend"); }

DeviceGuard::DeviceGuard(const Device& device) {
  if (device.isCuda())
    throw DeviceError("cannot make " + device.toString() + " current: this build of HoughFusion has no CUDA backend");
}
DeviceGuard::DeviceGuard(const Device&, std::nothrow_t) noexcept {}
DeviceGuard::~DeviceGuard() = default;

#endif

}  // namespace hf
