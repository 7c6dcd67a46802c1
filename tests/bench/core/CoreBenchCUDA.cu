#include "CoreBenchKernels.h"
#include "hf/core/CudaCheck.h"

namespace hf::bench {

void saxpyCuda(std::int64_t n, float a, const float* x, float* y) {
  saxpyImpl<Backend::Cuda>(n, a, x, y);
  HF_CUDA_CHECK(cudaDeviceSynchronize());
}

}  // namespace hf::bench
