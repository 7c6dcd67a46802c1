#pragma once
// Workloads for the core benchmarks, written once for both backends.

#include <cstdint>

#include "hf/core/ParallelFor.h"

namespace hf::bench {

template <Backend B>
void saxpyImpl(std::int64_t n, float a, const float* x, float* y) {  // [n], [n]
  parallelFor<B>(n, [=] HF_HD(std::int64_t i) { y[i] = a * x[i] + y[i]; });
}

void saxpyCuda(std::int64_t n, float a, const float* x, float* y);  // device pointers; synchronises

}  // namespace hf::bench
