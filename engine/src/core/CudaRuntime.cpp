// Host-side CUDA runtime calls behind the engine's CUDA-free headers. In a build
// without CUDA the same functions exist and say so, so callers need no #ifdefs.

#include <cstdio>
#include <string>

#include "hf/Config.h"
#include "hf/core/DeviceBuffer.h"

#if HF_HAVE_CUDA
#include "hf/core/CudaCheck.h"
#endif

namespace hf {

#if HF_HAVE_CUDA

bool cudaBuilt() { return true; }

int cudaDeviceCount() {
  int count = 0;
  if (cudaGetDeviceCount(&count) != cudaSuccess) {
    cudaGetLastError();  // clear the sticky "no driver" error so later calls start clean
    return 0;
  }
  return count;
}

std::string describeCudaDevice(int index) {
  cudaDeviceProp prop{};
  HF_CUDA_CHECK(cudaGetDeviceProperties(&prop, index));
  char text[512];
  std::snprintf(text, sizeof text, "%s, %.1f GiB, sm_%d%d, %d SMs", prop.name,
                double(prop.totalGlobalMem) / (1024.0 * 1024.0 * 1024.0), prop.major, prop.minor,
                prop.multiProcessorCount);
  return text;
}

namespace detail {

void* cudaAllocate(std::size_t bytes, int deviceIndex) {
  HF_CUDA_CHECK(cudaSetDevice(deviceIndex));
  void* pointer = nullptr;
  const cudaError_t status = cudaMalloc(&pointer, bytes);
  if (status != cudaSuccess) {
    cudaGetLastError();
    std::size_t freeBytes = 0, totalBytes = 0;
    cudaMemGetInfo(&freeBytes, &totalBytes);
    char text[256];
    std::snprintf(text, sizeof text,
                  "out of GPU memory on cuda:%d: asked for %.1f MiB, %.1f MiB free of %.1f MiB (%s)",
                  deviceIndex, double(bytes) / 1048576.0, double(freeBytes) / 1048576.0,
                  double(totalBytes) / 1048576.0, cudaGetErrorString(status));
    throw DeviceError(text);
  }
  return pointer;
}

void cudaRelease(void* pointer, int deviceIndex) noexcept {
  // Destructors never throw: report and carry on.
  cudaSetDevice(deviceIndex);
  const cudaError_t status = cudaFree(pointer);
  if (status != cudaSuccess)
    std::fprintf(stderr, "HoughFusion: cudaFree failed: %s\n", cudaGetErrorString(status));
}

void cudaCopyToDevice(void* dst, const void* src, std::size_t bytes) {
  HF_CUDA_CHECK(cudaMemcpy(dst, src, bytes, cudaMemcpyHostToDevice));
}
void cudaCopyToHost(void* dst, const void* src, std::size_t bytes) {
  HF_CUDA_CHECK(cudaMemcpy(dst, src, bytes, cudaMemcpyDeviceToHost));
}
void cudaCopyOnDevice(void* dst, const void* src, std::size_t bytes) {
  HF_CUDA_CHECK(cudaMemcpy(dst, src, bytes, cudaMemcpyDeviceToDevice));
}
void cudaZero(void* dst, std::size_t bytes) { HF_CUDA_CHECK(cudaMemset(dst, 0, bytes)); }
void cudaMakeCurrent(int deviceIndex) { HF_CUDA_CHECK(cudaSetDevice(deviceIndex)); }
void cudaSynchronize(int deviceIndex) {
  // The calling thread's stream only: another thread's session on the same GPU goes on.
  HF_CUDA_CHECK(cudaSetDevice(deviceIndex));
  HF_CUDA_CHECK(cudaStreamSynchronize(cudaStreamPerThread));
}

}  // namespace detail

#else  // no CUDA in this build

bool cudaBuilt() { return false; }
int cudaDeviceCount() { return 0; }
std::string describeCudaDevice(int) { return "no CUDA in this build"; }

namespace detail {
namespace {
[[noreturn]] void noCuda() {
  throw DeviceError("GPU memory requested, but this build of HoughFusion has no CUDA backend");
}
}  // namespace
void* cudaAllocate(std::size_t, int) { noCuda(); }
void cudaRelease(void*, int) noexcept {}
void cudaCopyToDevice(void*, const void*, std::size_t) { noCuda(); }
void cudaCopyToHost(void*, const void*, std::size_t) { noCuda(); }
void cudaCopyOnDevice(void*, const void*, std::size_t) { noCuda(); }
void cudaZero(void*, std::size_t) { noCuda(); }
void cudaMakeCurrent(int) { noCuda(); }
void cudaSynchronize(int) { noCuda(); }
}  // namespace detail

#endif

}  // namespace hf
