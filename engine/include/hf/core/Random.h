#pragma once
// Counter-based random numbers (Philox4x32-10, Salmon et al. 2011): the value for
// (seed, stream, index, draw) is a pure function, so the CPU and CUDA backends, any
// thread count and any evaluation order draw the same numbers. Use `stream` for the
// purpose (e.g. tree * 65536 + level) and `index` for the element.

#include <cstdint>

#include "hf/core/HostDevice.h"

namespace hf {

struct Philox4x32 {
  std::uint32_t v[4];
};

/// The Philox4x32 bijection with 10 rounds.
HF_HD_INLINE Philox4x32 philox4x32(Philox4x32 counter, std::uint32_t key0, std::uint32_t key1) {
  constexpr std::uint32_t kMul0 = 0xD2511F53u, kMul1 = 0xCD9E8D57u;
  constexpr std::uint32_t kWeyl0 = 0x9E3779B9u, kWeyl1 = 0xBB67AE85u;
  for (int round = 0; round < 10; ++round) {
    const std::uint64_t p0 = std::uint64_t(kMul0) * counter.v[0];
    const std::uint64_t p1 = std::uint64_t(kMul1) * counter.v[2];
    const std::uint32_t hi0 = std::uint32_t(p0 >> 32), lo0 = std::uint32_t(p0);
    const std::uint32_t hi1 = std::uint32_t(p1 >> 32), lo1 = std::uint32_t(p1);
    counter = Philox4x32{{hi1 ^ counter.v[1] ^ key0, lo1, hi0 ^ counter.v[3] ^ key1, lo0}};
    key0 += kWeyl0;
    key1 += kWeyl1;
  }
  return counter;
}

/// A generator positioned at (seed, stream, index); successive draws advance an
/// internal counter, four 32-bit words per Philox block.
class CounterRng {
 public:
  HF_HD CounterRng(std::uint64_t seed, std::uint32_t stream, std::uint64_t index)
      : key0_(std::uint32_t(seed)), key1_(std::uint32_t(seed >> 32)),
        index0_(std::uint32_t(index)), index1_(std::uint32_t(index >> 32)), stream_(stream) {}

  /// A uniformly distributed 32-bit word.
  HF_HD std::uint32_t nextU32() {
    if (lane_ == 4) {
      block_ = philox4x32(Philox4x32{{draw_, index0_, index1_, stream_}}, key0_, key1_);
      ++draw_;
      lane_ = 0;
    }
    return block_.v[lane_++];
  }
  /// Uniform in [0, 1), 24 bits of resolution (exact in float on every backend).
  HF_HD float uniform() { return float(nextU32() >> 8) * (1.0f / 16777216.0f); }
  /// Uniform in [lo, hi).
  HF_HD float uniform(float lo, float hi) { return lo + (hi - lo) * uniform(); }
  /// Uniform integer in [0, n); n > 0. Multiply-shift (bias below 2^-32 * n).
  HF_HD std::uint32_t below(std::uint32_t n) {
    return std::uint32_t((std::uint64_t(nextU32()) * n) >> 32);
  }
  /// Uniform integer in [lo, hi].
  HF_HD int between(int lo, int hi) { return lo + int(below(std::uint32_t(hi - lo + 1))); }

 private:
  std::uint32_t key0_, key1_, index0_, index1_, stream_;
  std::uint32_t draw_ = 0;
  int lane_ = 4;
  Philox4x32 block_{{0, 0, 0, 0}};
};

}  // namespace hf
