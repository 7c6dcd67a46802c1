#pragma once
// HF_CUDA_CHECK: every CUDA call and launch is checked and turned into hf::Error
// with the file, line, the failing expression and the CUDA error text.
// Only for translation units that include the CUDA runtime.

#include <cuda_runtime_api.h>

#include <string>

#include "hf/core/Error.h"

namespace hf::detail {

[[noreturn]] inline void throwCudaError(cudaError_t code, const char* expr, const char* file, int line) {
  throw DeviceError(std::string("CUDA error ") + cudaGetErrorName(code) + " (" + cudaGetErrorString(code) +
              ") in `" + expr + "` at " + file + ":" + std::to_string(line));
}

}  // namespace hf::detail

#define HF_CUDA_CHECK(expr)                                                   \
  do {                                                                        \
    const cudaError_t hf_cuda_status_ = (expr);                               \
    if (hf_cuda_status_ != cudaSuccess)                                       \
      ::hf::detail::throwCudaError(hf_cuda_status_, #expr, __FILE__, __LINE__); \
  } while (0)

/// Checks the launch just made (configuration errors) without synchronising.
#define HF_CUDA_CHECK_LAUNCH() HF_CUDA_CHECK(cudaGetLastError())
