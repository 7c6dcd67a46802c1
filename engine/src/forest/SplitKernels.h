#pragma once
// Split objectives (thesis Eq. 1–7, Algorithms 3–4) as pure functions shared by the CPU
// and CUDA trainers. Everything here is integer or correctly rounded double arithmetic
// in a fixed order, so both backends score every candidate split identically.
//
// Histogram of one (node, feature): numThresholds + 1 bins; a sample with response θ
// falls in bin b = #{thresholds τ < θ} (NaN → the last bin), so it goes left for the
// sorted thresholds t >= b. Each bin holds `stride` int64 entries:
//   [0, C)                 samples per class
//   C + 4g + {0, 1, 2}     Σ offset x, y, z of offset group g, fixed point (2^-16 m)
//   C + 4g + 3             Σ |offset|², fixed point squared (2^-32 m²)
// with one group of all object samples, or one per object class for the relaxed
// per-class uncertainty (Eq. 4). Integers make the accumulation exact and order-free
// (shared-memory atomics on the GPU); the offset moments of each bin are then combined
// over bins with Chan et al.'s formula (Eq. 10–11) in a fixed order.

#include <cmath>
#include <cstdint>

#include "hf/core/HostDevice.h"
#include "hf/forest/ExactMath.h"

namespace hf::forest::detail {

/// Offsets are stored as int32 in units of 2^-16 m (|offset| <= 8 m).
inline constexpr double kOffsetUnit = 1.0 / 65536.0;
inline constexpr double kOffsetUnitSquared = kOffsetUnit * kOffsetUnit;
inline constexpr int kMaxOffsetGroups = 32;
inline constexpr int kMaxClasses = 64;
inline constexpr int kMaxThresholds = 128;

__extension__ typedef __int128 Int128;

/// Natural logarithm of x > 0 with correctly rounded steps only (identical on both backends).
HF_HD_INLINE double exactLog(double x) {
  int e = 0;
  double m = frexp(x, &e);  // x = m · 2^e, m in [0.5, 1)
  if (m < 0.70710678118654752440) {
    m = exact::mul(m, 2.0);
    e -= 1;
  }
  const double s = exact::div(exact::sub(m, 1.0), exact::add(m, 1.0));
  const double s2 = exact::mul(s, s);
  double sum = 1.0 / 25.0;
  for (int k = 23; k >= 1; k -= 2) sum = exact::add(exact::mul(sum, s2), 1.0 / double(k));
  constexpr double kLn2 = 0.69314718055994530942;
  return exact::add(exact::mul(double(e), kLn2), exact::mul(exact::mul(2.0, s), sum));
}

/// n · ln(n) for integer n >= 0 (0 for n = 0); uses the table for n < tableSize.
HF_HD_INLINE double xlnx(std::int64_t n, const double* table, std::int64_t tableSize) {
  if (n < tableSize) return table[n];
  const double x = double(n);
  return exact::mul(x, exactLog(x));
}

/// n · H(S) of a class histogram: Shannon (Eq. 2) for lambda = 0, otherwise Razavi's
/// weighted entropy Ho + λ·Hbg (Eq. 5–7) with class 0 the background.
HF_HD_INLINE double entropyTimesCount(const std::int64_t* counts, int classCount, std::int64_t n, double lambda,
                                      const double* table, std::int64_t tableSize) {
  if (n == 0) return 0.0;
  double sumXlnx = 0.0;
  for (int c = (lambda > 0.0 ? 1 : 0); c < classCount; ++c) sumXlnx = exact::add(sumXlnx, xlnx(counts[c], table, tableSize));
  if (!(lambda > 0.0)) return exact::sub(xlnx(n, table, tableSize), sumXlnx);
  const std::int64_t background = counts[0], objects = n - background;
  // n·Ho = n_obj · ln n − Σ_{c≠0} n_c ln n_c
  const double lnN = exact::div(xlnx(n, table, tableSize), double(n));
  const double ho = exact::sub(exact::mul(double(objects), lnN), sumXlnx);
  // n·Hbg = n ln n − n_obj ln n_obj − n_bg ln n_bg
  const double hbg = exact::sub(exact::sub(xlnx(n, table, tableSize), xlnx(objects, table, tableSize)),
                                xlnx(background, table, tableSize));
  return exact::add(ho, exact::mul(lambda, hbg));
}

/// Count, totals T (metres) and summed squared distance from the mean S (m²) of a set
/// of offsets (Eq. 8–9).
struct OffsetMoments {
  double n = 0.0;
  double t[3] = {0.0, 0.0, 0.0};
  double s = 0.0;
};

/// Chan et al.'s combination of two sets (Eq. 10–11): S = S1 + S2 + j/(k(j+k))·|k/j·T1 − T2|².
HF_HD_INLINE OffsetMoments chanCombine(const OffsetMoments& a, const OffsetMoments& b) {
  if (a.n == 0.0) return b;
  if (b.n == 0.0) return a;
  const double j = a.n, k = b.n;
  const double ratio = exact::div(k, j);
  double d2 = 0.0;
  for (int i = 0; i < 3; ++i) {
    const double d = exact::sub(exact::mul(ratio, a.t[i]), b.t[i]);
    d2 = exact::add(d2, exact::mul(d, d));
  }
  OffsetMoments r;
  r.n = exact::add(j, k);
  for (int i = 0; i < 3; ++i) r.t[i] = exact::add(a.t[i], b.t[i]);
  const double factor = exact::div(j, exact::mul(k, r.n));
  r.s = exact::add(exact::add(a.s, b.s), exact::mul(factor, d2));
  return r;
}

/// Moments of one histogram bin from its exact integer sums: S = (n·Σ|o|² − |Σo|²) / n,
/// the numerator computed exactly in 128 bits.
HF_HD_INLINE OffsetMoments binMoments(std::int64_t n, const std::int64_t* sums /* x, y, z, squares */) {
  OffsetMoments m;
  if (n <= 0) return m;
  m.n = double(n);
  for (int i = 0; i < 3; ++i) m.t[i] = exact::mul(double(sums[i]), kOffsetUnit);
  Int128 numerator = Int128(n) * Int128(sums[3]);
  for (int i = 0; i < 3; ++i) numerator -= Int128(sums[i]) * Int128(sums[i]);
  if (numerator < 0) numerator = 0;
  const std::uint64_t lo = std::uint64_t(numerator);
  const std::int64_t hi = std::int64_t(numerator >> 64);
  const double value = exact::add(exact::mul(double(hi), 18446744073709551616.0), double(lo));
  m.s = exact::mul(exact::div(value, double(n)), kOffsetUnitSquared);
  return m;
}

/// Samples in offset group g of a bin (all object classes, or class g + 1 when relaxed).
HF_HD_INLINE std::int64_t groupCount(const std::int64_t* bin, int classCount, int g, bool relaxed) {
  if (relaxed) return bin[g + 1];
  std::int64_t n = 0;
  for (int c = 1; c < classCount; ++c) n += bin[c];
  return n;
}

/// What the score of a (node, feature) needs besides its histogram.
struct ScoreSettings {
  int classCount = 2;
  int thresholds = 20;
  int stride = 6;             ///< int64 entries per bin
  int offsetGroups = 1;
  bool relaxed = false;
  double backgroundWeight = 0.0;
  const double* xlnxTable = nullptr;  ///< [xlnxTableSize] n·ln n
  std::int64_t xlnxTableSize = 0;
};

/// The best threshold of one (node, feature): returns the index into the sorted
/// thresholds (or -1 when no threshold splits the samples into two non-empty sets) and
/// its score (higher is better: information gain, or minus the total offset
/// uncertainty O = D(left) + D(right), Eq. 3/4). Ties go to the lowest index.
/// `scratch` holds thresholds doubles.
HF_HD_INLINE int bestThreshold(const std::int64_t* hist,      // [thresholds + 1, stride]
                               const float* sortedThresholds,  // [thresholds]
                               bool offsetObjective, const ScoreSettings& s, double* scratch,  // [thresholds]
                               double& bestScore) {
  const int C = s.classCount, T = s.thresholds;
  std::int64_t total[kMaxClasses], left[kMaxClasses];
  std::int64_t n = 0;
  for (int c = 0; c < C; ++c) {
    total[c] = 0;
    left[c] = 0;
  }
  for (int b = 0; b <= T; ++b)
    for (int c = 0; c < C; ++c) total[c] += hist[b * s.stride + c];
  for (int c = 0; c < C; ++c) n += total[c];

  OffsetMoments groups[kMaxOffsetGroups];
  if (offsetObjective) {
    // Right sides, from the last bin down: scratch[t] = Σ_g S(right of threshold t).
    for (int g = 0; g < s.offsetGroups; ++g) groups[g] = OffsetMoments{};
    for (int t = T - 1; t >= 0; --t) {
      const std::int64_t* bin = hist + (t + 1) * s.stride;
      double d = 0.0;
      for (int g = 0; g < s.offsetGroups; ++g) {
        groups[g] = chanCombine(groups[g], binMoments(groupCount(bin, C, g, s.relaxed), bin + C + 4 * g));
        d = exact::add(d, groups[g].s);
      }
      scratch[t] = d;
    }
    for (int g = 0; g < s.offsetGroups; ++g) groups[g] = OffsetMoments{};
  }
  double parent = 0.0;
  if (!offsetObjective) parent = entropyTimesCount(total, C, n, s.backgroundWeight, s.xlnxTable, s.xlnxTableSize);

  int best = -1;
  bestScore = 0.0;
  std::int64_t nLeft = 0;
  for (int t = 0; t < T; ++t) {
    const std::int64_t* bin = hist + t * s.stride;
    for (int c = 0; c < C; ++c) {
      left[c] += bin[c];
      nLeft += bin[c];
    }
    double dLeft = 0.0;
    if (offsetObjective) {
      for (int g = 0; g < s.offsetGroups; ++g) {
        groups[g] = chanCombine(groups[g], binMoments(groupCount(bin, C, g, s.relaxed), bin + C + 4 * g));
        dLeft = exact::add(dLeft, groups[g].s);
      }
    }
    const float tau = sortedThresholds[t];
    if (tau != tau || nLeft == 0 || nLeft == n) continue;  // NaN threshold or an empty side
    double score;
    if (offsetObjective) {
      score = -exact::add(dLeft, scratch[t]);
    } else {
      std::int64_t right[kMaxClasses];
      for (int c = 0; c < C; ++c) right[c] = total[c] - left[c];
      const double hl = entropyTimesCount(left, C, nLeft, s.backgroundWeight, s.xlnxTable, s.xlnxTableSize);
      const double hr = entropyTimesCount(right, C, n - nLeft, s.backgroundWeight, s.xlnxTable, s.xlnxTableSize);
      score = exact::div(exact::sub(exact::sub(parent, hl), hr), double(n));
    }
    if (best < 0 || score > bestScore) {
      best = t;
      bestScore = score;
    }
  }
  return best;
}

/// Histogram bin of a response for sorted thresholds (NaN thresholds last): the number
/// of thresholds below θ; NaN responses go to the last bin (right of every threshold).
HF_HD_INLINE int responseBin(float theta, const float* sorted, int T) {
  if (theta != theta) return T;
  // The thresholds below θ are a prefix of the sorted list (NaN thresholds, sorted last,
  // never are), so counting them is the lower bound. One independent compare per
  // threshold: no branch, no chain of dependent loads; the CPU compiler vectorises it,
  // and the GPU threads of a block, which share one (node, feature), read each threshold
  // from shared memory as a broadcast.
  int below = 0;
  for (int t = 0; t < T; ++t) below += sorted[t] < theta ? 1 : 0;
  return below;
}

/// Sorts a few floats ascending with NaNs last (insertion sort; deterministic).
HF_HD_INLINE void sortThresholds(float* v, int n) {
  for (int i = 1; i < n; ++i) {
    const float x = v[i];
    int j = i - 1;
    auto greater = [](float a, float b) { return (a != a) ? (b == b) : (b == b && a > b); };
    while (j >= 0 && greater(v[j], x)) {
      v[j + 1] = v[j];
      --j;
    }
    v[j + 1] = x;
  }
}

}  // namespace hf::forest::detail
