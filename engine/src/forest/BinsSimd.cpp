#include "forest/BinsSimd.h"

#include <limits>
#include <string>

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
  padded = (count + 15) / 16 * 16;
  T = thresholds;
  wide = cpuHasWideBins();
  values.assign(std::size_t(padded) * std::size_t(T), std::numeric_limits<float>::infinity());
  for (int j = 0; j < n; ++j)
    for (int t = 0; t < T; ++t) values[std::size_t(t) * std::size_t(padded) + std::size_t(j)] = sorted[j * T + t];
}

#if HF_BINS_AVX2

#define HF_AVX2 __attribute__((target("avx2")))

bool cpuHasSimdBins() { return __builtin_cpu_supports("avx2"); }

bool cpuHasWideBins() { return __builtin_cpu_supports("avx512f"); }

namespace {

// responseBinsSimd 16 features at a time: the same compares, counted by masked adds.
__attribute__((target("avx512f"))) void responseBinsWide(const TransposedThresholds& t, const float* theta,
                                                          int* bins) {
  const __m512i one = _mm512_set1_epi32(1), last = _mm512_set1_epi32(t.T);
  for (int j = 0; j < t.padded; j += 16) {
    // Lanes past n are not read (masked load: the row may end there).
    const int left = t.n - j;
    const __mmask16 inRow = left >= 16 ? __mmask16(0xffff) : left <= 0 ? __mmask16(0) : __mmask16((1u << left) - 1);
    const __m512 r = _mm512_maskz_loadu_ps(inRow, theta + j);
    __m512i below = _mm512_setzero_si512();
    const float* column = t.values.data() + j;
    for (int k = 0; k < t.T; ++k)
      below = _mm512_mask_add_epi32(
          below, _mm512_cmp_ps_mask(_mm512_loadu_ps(column + std::size_t(k) * std::size_t(t.padded)), r, _CMP_LT_OQ),
          below, one);
    const __mmask16 isNan = _mm512_cmp_ps_mask(r, r, _CMP_UNORD_Q);
    _mm512_storeu_si512(bins + j, _mm512_mask_mov_epi32(below, isNan, last));
  }
}

}  // namespace

HF_AVX2 void responseBinsSimd(const TransposedThresholds& t, const float* theta, int* bins) {
  if (t.wide) {
    responseBinsWide(t, theta, bins);
    return;
  }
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

#define HF_AVX512 __attribute__((target("avx512f")))

HF_AVX512 void addBinsWide(const std::int64_t* delta, int stride, std::int64_t* hist, std::int64_t featureStride,
                           const int* bins, int n) {
  HF_REQUIRE(stride >= 1 && stride <= kWideBinStride, "addBinsWide: bins of " + std::to_string(stride) + " entries");
  if (stride == kWideBinStride) {  // whole registers: stores forward to the next row's load of the same bin
    const __m512i d = _mm512_loadu_si512(delta);
    for (int j = 0; j < n; ++j) {
      std::int64_t* bin = hist + j * featureStride + std::int64_t(bins[j]) * kWideBinStride;
      _mm512_storeu_si512(bin, _mm512_add_epi64(_mm512_loadu_si512(bin), d));
    }
    return;
  }
  // Narrower bins: the lanes past `stride` belong to the next bin, maybe another task's.
  const __mmask8 m = __mmask8((1u << stride) - 1);
  const __m512i d = _mm512_maskz_loadu_epi64(m, delta);
  for (int j = 0; j < n; ++j) {
    std::int64_t* bin = hist + j * featureStride + std::int64_t(bins[j]) * stride;
    _mm512_mask_storeu_epi64(bin, m, _mm512_add_epi64(_mm512_maskz_loadu_epi64(m, bin), d));
  }
}

#else

void addBinsWide(const std::int64_t*, int, std::int64_t*, std::int64_t, const int*, int) {
  throw Error("addBinsWide: this build has no AVX-512 code");
}

bool cpuHasSimdBins() { return false; }

bool cpuHasWideBins() { return false; }

void responseBinsSimd(const TransposedThresholds&, const float*, int*) {
  throw Error("responseBinsSimd: this build has no AVX2 bins");
}

#endif

}  // namespace hf::forest::detail
