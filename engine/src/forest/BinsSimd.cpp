#include "forest/BinsSimd.h"

#include <limits>

#include "hf/core/Error.h"

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#include <immintrin.h>
#define HF_BINS_AVX2 1
#else
#define HF_BINS_AVX2 0
#endif

namespace hf::forest::detail {

void TransposedThresholds::assign(const float* sorted, int count, int thresholds) {
  n = count;
  padded = (count + 7) / 8 * 8;
  T = thresholds;
  values.assign(std::size_t(padded) * std::size_t(T), std::numeric_limits<float>::infinity());
  for (int j = 0; j < n; ++j)
    for (int t = 0; t < T; ++t) values[std::size_t(t) * std::size_t(padded) + std::size_t(j)] = sorted[j * T + t];
}

#if HF_BINS_AVX2

#define HF_AVX2 __attribute__((target("avx2")))

bool cpuHasSimdBins() { return __builtin_cpu_supports("avx2"); }

HF_AVX2 void responseBinsSimd(const TransposedThresholds& t, const float* theta, int* bins) {
  const __m256i lane = _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7);
  const __m256i last = _mm256_set1_epi32(t.T);
  for (int j = 0; j < t.padded; j += 8) {
    // Lanes past n are not read (masked load: the row may end there).
    const __m256i inRow = _mm256_cmpgt_epi32(_mm256_set1_epi32(t.n - j), lane);
    const __m256 r = _mm256_maskload_ps(theta + j, inRow);
    // Subtracting each compare mask (−1 where threshold < θ) counts the thresholds below θ.
    // A NaN θ or a NaN threshold compares false, exactly as responseBin's `sorted[t] < theta`.
    __m256i below = _mm256_setzero_si256();
    const float* column = t.values.data() + j;
    for (int k = 0; k < t.T; ++k)
      below = _mm256_sub_epi32(
          below, _mm256_castps_si256(
                     _mm256_cmp_ps(_mm256_loadu_ps(column + std::size_t(k) * std::size_t(t.padded)), r, _CMP_LT_OQ)));
    const __m256 isNan = _mm256_cmp_ps(r, r, _CMP_UNORD_Q);
    _mm256_storeu_si256(
        reinterpret_cast<__m256i*>(bins + j),
        _mm256_castps_si256(_mm256_blendv_ps(_mm256_castsi256_ps(below), _mm256_castsi256_ps(last), isNan)));
  }
}

#else

bool cpuHasSimdBins() { return false; }

void responseBinsSimd(const TransposedThresholds&, const float*, int*) {
  throw Error("responseBinsSimd: this build has no AVX2 bins");
}

#endif

}  // namespace hf::forest::detail
