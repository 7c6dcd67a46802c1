#pragma once
// The per-element maths of RandomFill, compiled once for the CPU (RandomFillCPU.cpp)
// and once for CUDA (RandomFillCUDA.cu).

#include <cstdint>

#include "hf/core/ParallelFor.h"
#include "hf/core/Random.h"

namespace hf::detail {

template <Backend B>
void randomWordsImpl(std::uint32_t* out,  // [count, draws]
                     std::uint64_t seed, std::uint32_t stream, std::int64_t count, int draws) {
  parallelFor<B>(count, [=] HF_HD(std::int64_t i) {
    CounterRng rng(seed, stream, std::uint64_t(i));
    for (int d = 0; d < draws; ++d) out[i * draws + d] = rng.nextU32();
  });
}

template <Backend B>
void uniformFloatsImpl(float* out,  // [count]
                       std::uint64_t seed, std::uint32_t stream, std::int64_t count) {
  parallelFor<B>(count, [=] HF_HD(std::int64_t i) { out[i] = CounterRng(seed, stream, std::uint64_t(i)).uniform(); });
}

}  // namespace hf::detail
