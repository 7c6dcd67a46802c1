#pragma once
// The threshold bins of one response row for a block of features, 8 features at a time
// in AVX2 (16 in AVX-512 where the CPU has it), for the CPU histogram pass (LevelCPU.cpp, phase 2): responseBin
// (SplitKernels.h) lane by lane — the number of thresholds below θ, T for a NaN θ — from
// the block's thresholds transposed so that threshold t of 8 consecutive features is one
// load. Bins are integers from the same compares, so the histograms are those of the
// scalar kernel (BinsSimdTest compares them); without AVX2 the caller uses responseBin.

#include <cstdint>
#include <vector>

namespace hf::forest::detail {

/// The thresholds of features [f0, f0 + n) of one node, transposed: [T, padded(n)],
/// padded(n) = n rounded up to a multiple of 16 (padding lanes +inf, never stored).
struct TransposedThresholds {
  int n = 0, padded = 0, T = 0;
  /// 16 features at a time in AVX-512 (cpuHasWideBins(), set by assign; tests set both).
  bool wide = false;
  std::vector<float> values;
  /// From sorted thresholds [n, T] (one row of T per feature).
  void assign(const float* sorted, int n, int T);
};

/// True when this build and CPU can run responseBinsSimd.
bool cpuHasSimdBins();

/// True when it can run it 16 features at a time (AVX-512F; the same bins).
bool cpuHasWideBins();

/// bins[j] = responseBin(theta[j], thresholds of feature j, T) for j < t.n. Reads
/// theta[0, t.n) only. Throws hf::Error in builds without AVX2 code.
void responseBinsSimd(const TransposedThresholds& t, const float* theta,  // [t.n]
                      int* bins);                                         // [t.padded]

/// The widest histogram bin addBinsWide handles (int64 entries: one AVX-512 register).
inline constexpr int kWideBinStride = 8;

/// Adds `delta` [stride] to bin bins[j] of n consecutive features' histograms:
/// hist[j · featureStride + bins[j] · stride + k] += delta[k], k < stride — the sums of
/// addToHistogram (a sample's class count and offset moments) as one 8-lane integer add
/// per feature instead of up to five scalar ones. Integer adds: the same histograms in
/// any order. AVX-512F only (cpuHasWideBins()), stride ≤ kWideBinStride; entries past
/// `stride` are neither read nor written. Throws hf::Error in builds without it.
void addBinsWide(const std::int64_t* delta, int stride, std::int64_t* hist, std::int64_t featureStride,
                 const int* bins, int n);

}  // namespace hf::forest::detail
