#pragma once
// A per-element workload written once and compiled for both backends, to check that
// parallelFor<Cpu> and parallelFor<Cuda> visit every index exactly once and compute the
// same values (integer exactly; float within rounding of the fused multiply-add).

#include <cstdint>

#include "hf/core/ParallelFor.h"

namespace hf::test {

template <Backend B>
void agreementWorkload(std::int64_t n, std::uint32_t* visits, float* values) {  // [n], [n]
  parallelFor<B>(n, [=] HF_HD(std::int64_t i) {
    visits[i] += 1u + std::uint32_t(i % 7);
    const float x = float(i % 1000) * 0.001f;
    values[i] = x * x * 0.5f - x + 0.25f;
  });
}

void agreementWorkloadCuda(std::int64_t n, std::uint32_t* visits, float* values);  // device pointers

}  // namespace hf::test
