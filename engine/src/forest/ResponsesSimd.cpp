#include "forest/ResponsesSimd.h"

#include <algorithm>
#include <cassert>
#include <cstring>

#include "hf/core/Error.h"

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#include <immintrin.h>
#define HF_RESPONSES_AVX2 1
#else
#define HF_RESPONSES_AVX2 0
#endif

namespace hf::forest::detail {

FeatureLanes makeFeatureLanes(const std::vector<Feature>& features) {
  FeatureLanes l;
  l.count = int(features.size());
  l.padded = (l.count + 7) / 8 * 8;
  const std::size_t n = std::size_t(l.padded);
  for (std::vector<float>* v : {&l.o1x, &l.o1y, &l.r1x, &l.r1y, &l.o2x, &l.o2y, &l.r2x, &l.r2y}) v->assign(n, 0.0f);
  l.plane1.assign(n, kDepthPlane);
  l.plane2.assign(n, kDepthPlane);
  l.depth.assign(n, -1);
  // Padding lanes repeat the last feature (computed, never stored), so they keep its group's kind.
  for (int f = 0; f < l.padded && l.count > 0; ++f) {
    const Feature& ft = features[std::size_t(f < l.count ? f : l.count - 1)];
    l.o1x[f] = ft.offset1x, l.o1y[f] = ft.offset1y, l.r1x[f] = ft.region1x, l.r1y[f] = ft.region1y;
    l.o2x[f] = ft.offset2x, l.o2y[f] = ft.offset2y, l.r2x[f] = ft.region2x, l.r2y[f] = ft.region2y;
    const bool depth = ft.type == FeatureType::Depth;
    l.plane1[f] = depth ? kDepthPlane : kColourPlane0 + ft.channel1;
    l.plane2[f] = depth ? kDepthPlane : kColourPlane0 + ft.channel2;
    l.depth[f] = depth ? -1 : 0;
  }
  l.groupKind.resize(n / 8);
  for (std::size_t g = 0; g < n / 8; ++g) {
    int depthLanes = 0;
    for (std::size_t k = 0; k < 8; ++k) depthLanes += l.depth[g * 8 + k] != 0 ? 1 : 0;
    l.groupKind[g] = std::uint8_t(depthLanes == 8 ? 0 : depthLanes == 0 ? 1 : 2);
  }
  l.scalarLoads = cpuPrefersScalarLoads();
  l.wide = cpuHasWideResponses();
  return l;
}

#if HF_RESPONSES_AVX2

namespace {

#define HF_AVX2 __attribute__((target("avx2")))

constexpr int kDepthGroup = 0, kColourGroup = 1, kMixedGroup = 2;

// The sample and its image, broadcast to 8 lanes.
struct Query {
  const int* planes;
  __m256i x, y, width, height, rowStride;
  __m256 inv, colourScale;
};

// float(v) of unsigned 32-bit lanes, correctly rounded as the scalar conversion: both
// 16-bit halves convert exactly, the high one scales exactly, and their sum is rounded once.
HF_AVX2 inline __m256 unsignedToFloat(__m256i v) {
  const __m256 high = _mm256_mul_ps(_mm256_cvtepi32_ps(_mm256_srli_epi32(v, 16)), _mm256_set1_ps(65536.0f));
  const __m256 low = _mm256_cvtepi32_ps(_mm256_and_si256(v, _mm256_set1_epi32(0xffff)));
  return _mm256_add_ps(high, low);
}

// scaleByDepth: int(float(v) · inv), truncated.
HF_AVX2 inline __m256i scaled(const float* field, int f, __m256 inv) {
  return _mm256_cvttps_epi32(_mm256_mul_ps(_mm256_loadu_ps(field + f), inv));
}

struct Region {
  __m256i x0, y0, x1, y1, valid;
};

// clippedRegion of the region centred at q + o·inv with half-extents r·inv.
HF_AVX2 inline Region clipped(const Query& q, const float* ox, const float* oy, const float* rx, const float* ry,
                              int f) {
  const __m256i cx = _mm256_add_epi32(q.x, scaled(ox, f, q.inv));
  const __m256i cy = _mm256_add_epi32(q.y, scaled(oy, f, q.inv));
  const __m256i hx = scaled(rx, f, q.inv), hy = scaled(ry, f, q.inv);
  const __m256i zero = _mm256_setzero_si256(), one = _mm256_set1_epi32(1);
  Region r;
  r.x0 = _mm256_max_epi32(_mm256_sub_epi32(cx, hx), zero);
  r.y0 = _mm256_max_epi32(_mm256_sub_epi32(cy, hy), zero);
  r.x1 = _mm256_min_epi32(_mm256_add_epi32(_mm256_add_epi32(cx, hx), one), q.width);
  r.y1 = _mm256_min_epi32(_mm256_add_epi32(_mm256_add_epi32(cy, hy), one), q.height);
  r.valid = _mm256_and_si256(_mm256_cmpgt_epi32(r.x1, r.x0), _mm256_cmpgt_epi32(r.y1, r.y0));
  return r;
}

// The four corners' element indices (plane 0) of a region: a (x0, y0), b (x1, y0), c (x0, y1), d (x1, y1).
struct Corners {
  __m256i a, b, c, d;
};
HF_AVX2 inline Corners corners(const Query& q, const Region& r) {
  const __m256i row0 = _mm256_mullo_epi32(r.y0, q.rowStride), row1 = _mm256_mullo_epi32(r.y1, q.rowStride);
  const __m256i col0 = _mm256_add_epi32(_mm256_slli_epi32(r.x0, 2), r.x0);  // x · kFeaturePlaneCount
  const __m256i col1 = _mm256_add_epi32(_mm256_slli_epi32(r.x1, 2), r.x1);
  return {_mm256_add_epi32(row0, col0), _mm256_add_epi32(row0, col1), _mm256_add_epi32(row1, col0),
          _mm256_add_epi32(row1, col1)};
}
static_assert(kFeaturePlaneCount == 5, "corners() multiplies by 5 as a shift and an add");

// Gathers by scalar loads and inserts (FeatureLanes::scalarLoads): on AMD Zen the vpgather
// instructions are microcoded and, with corners missing L1, slower (BM_ForestPhase1).
__attribute__((target("avx2"), always_inline)) inline __m256i gather32(const int* base, __m256i index) {
  alignas(32) int i[8];
  _mm256_store_si256(reinterpret_cast<__m256i*>(i), index);
  __m128i lo = _mm_cvtsi32_si128(base[i[0]]);
  __m128i hi = _mm_cvtsi32_si128(base[i[4]]);
  lo = _mm_insert_epi32(lo, base[i[1]], 1);
  hi = _mm_insert_epi32(hi, base[i[5]], 1);
  lo = _mm_insert_epi32(lo, base[i[2]], 2);
  hi = _mm_insert_epi32(hi, base[i[6]], 2);
  lo = _mm_insert_epi32(lo, base[i[3]], 3);
  hi = _mm_insert_epi32(hi, base[i[7]], 3);
  return _mm256_inserti128_si256(_mm256_castsi128_si256(lo), hi, 1);
}
// 4 unaligned 64-bit words at int offsets index[0..3].
__attribute__((target("avx2"), always_inline)) inline __m256i gather64(const int* base, __m128i index) {
  alignas(16) int i[4];
  _mm_store_si128(reinterpret_cast<__m128i*>(i), index);
  long long w[4];
  for (int k = 0; k < 4; ++k) std::memcpy(&w[k], base + i[k], 8);
  const __m128i lo = _mm_insert_epi64(_mm_cvtsi64_si128(w[0]), w[1], 1);
  const __m128i hi = _mm_insert_epi64(_mm_cvtsi64_si128(w[2]), w[3], 1);
  return _mm256_inserti128_si256(_mm256_castsi128_si256(lo), hi, 1);
}

// planes[index] of every lane.
template <bool ScalarLoads>
HF_AVX2 inline __m256i dwords(const int* planes, __m256i index) {
  if (ScalarLoads) return gather32(planes, index);
  return _mm256_i32gather_epi32(planes, index, 4);
}

// regionSum (d − b − c + a, modulo 2^32) of the plane `plane` of every lane.
template <bool ScalarLoads>
HF_AVX2 inline __m256i regionSum(const int* planes, const Corners& k, __m256i plane) {
  const __m256i a = dwords<ScalarLoads>(planes, _mm256_add_epi32(k.a, plane));
  const __m256i b = dwords<ScalarLoads>(planes, _mm256_add_epi32(k.b, plane));
  const __m256i c = dwords<ScalarLoads>(planes, _mm256_add_epi32(k.c, plane));
  const __m256i d = dwords<ScalarLoads>(planes, _mm256_add_epi32(k.d, plane));
  return _mm256_add_epi32(_mm256_sub_epi32(_mm256_sub_epi32(d, b), c), a);
}

// regionSum of planes 0 and 1 (depth and valid count) of every lane, from one 64-bit read
// per corner: 8 gathers of 4 elements instead of 8 of 8 (the planes are interleaved).
// (depth, count) of 4 corners (64-bit lanes) at the 4 indices of `index`.
template <bool ScalarLoads>
HF_AVX2 inline __m256i pairs(const int* planes, __m128i index) {
  if (ScalarLoads) return gather64(planes, index);
  return _mm256_i32gather_epi64(reinterpret_cast<const long long*>(planes), index, 4);
}

// d − b − c + a of the (depth, count) pairs of 4 lanes: 32-bit arithmetic keeps the two apart.
template <bool ScalarLoads>
HF_AVX2 inline __m256i pairSums(const int* planes, __m128i a, __m128i b, __m128i c, __m128i d) {
  return _mm256_add_epi32(_mm256_sub_epi32(_mm256_sub_epi32(pairs<ScalarLoads>(planes, d), pairs<ScalarLoads>(planes, b)),
                                           pairs<ScalarLoads>(planes, c)),
                          pairs<ScalarLoads>(planes, a));
}

// regionSum of planes 0 and 1 (depth and valid count) of every lane, from one 64-bit read
// per corner: 8 gathers of 4 elements instead of 8 of 8 (the planes are interleaved).
template <bool ScalarLoads>
HF_AVX2 inline void depthSums(const int* planes, const Corners& k, __m256i& sum, __m256i& count) {
  const __m256 low = _mm256_castsi256_ps(pairSums<ScalarLoads>(planes, _mm256_castsi256_si128(k.a), _mm256_castsi256_si128(k.b),
                                                  _mm256_castsi256_si128(k.c), _mm256_castsi256_si128(k.d)));
  const __m256 high =
      _mm256_castsi256_ps(pairSums<ScalarLoads>(planes, _mm256_extracti128_si256(k.a, 1), _mm256_extracti128_si256(k.b, 1),
                                   _mm256_extracti128_si256(k.c, 1), _mm256_extracti128_si256(k.d, 1)));
  // (depth, count) pairs of lanes 0-3 and 4-7 → the depth words of lanes 0-7, and the counts.
  sum = _mm256_permute4x64_epi64(_mm256_castps_si256(_mm256_shuffle_ps(low, high, _MM_SHUFFLE(2, 0, 2, 0))),
                                 _MM_SHUFFLE(3, 1, 2, 0));
  count = _mm256_permute4x64_epi64(_mm256_castps_si256(_mm256_shuffle_ps(low, high, _MM_SHUFFLE(3, 1, 3, 1))),
                                   _MM_SHUFFLE(3, 1, 2, 0));
}
static_assert(kDepthPlane == 0 && kValidPlane == 1, "depthSums reads the depth and count planes as one 64-bit pair");

// The mean of one region per lane (regionMeanDepthMm or regionMeanColour, unscaled), and
// for depth lanes whether the region has no valid pixel.
template <int Kind, bool ScalarLoads>
HF_AVX2 inline __m256 regionMean(const Query& q, const Region& r, __m256i plane, __m256 isDepth, __m256& empty) {
  const Corners k = corners(q, r);
  __m256i sum, count;
  if (Kind == kDepthGroup) {
    depthSums<ScalarLoads>(q.planes, k, sum, count);
  } else {
    sum = regionSum<ScalarLoads>(q.planes, k, plane);
    if (Kind == kMixedGroup) count = regionSum<ScalarLoads>(q.planes, k, _mm256_set1_epi32(kValidPlane));
  }
  __m256 depthMean = _mm256_setzero_ps(), colourMean = _mm256_setzero_ps();
  if (Kind != kColourGroup) {
    empty = _mm256_castsi256_ps(_mm256_cmpeq_epi32(count, _mm256_setzero_si256()));
    depthMean = _mm256_div_ps(unsignedToFloat(sum), unsignedToFloat(count));
  }
  if (Kind != kDepthGroup) {
    const __m256i area = _mm256_mullo_epi32(_mm256_sub_epi32(r.x1, r.x0), _mm256_sub_epi32(r.y1, r.y0));
    colourMean = _mm256_div_ps(_mm256_cvtepi32_ps(sum), _mm256_cvtepi32_ps(area));
  }
  if (Kind == kDepthGroup) return depthMean;
  if (Kind == kColourGroup) return colourMean;
  empty = _mm256_and_ps(empty, isDepth);
  return _mm256_blendv_ps(colourMean, depthMean, isDepth);
}

// The responses of features f..f+7.
template <int Kind, bool ScalarLoads>
HF_AVX2 inline __m256 responses(const FeatureLanes& l, int f, const Query& q) {
  Region a = clipped(q, l.o1x.data(), l.o1y.data(), l.r1x.data(), l.r1y.data(), f);
  Region b = clipped(q, l.o2x.data(), l.o2y.data(), l.r2x.data(), l.r2y.data(), f);
  // Where a region is empty, read the origin; the response becomes NaN below.
  const __m256i valid = _mm256_and_si256(a.valid, b.valid);
  for (__m256i* v : {&a.x0, &a.y0, &a.x1, &a.y1, &b.x0, &b.y0, &b.x1, &b.y1}) *v = _mm256_and_si256(*v, valid);
  const __m256 isDepth = _mm256_castsi256_ps(_mm256_loadu_si256(reinterpret_cast<const __m256i*>(l.depth.data() + f)));
  const __m256i plane1 = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(l.plane1.data() + f));
  const __m256i plane2 = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(l.plane2.data() + f));
  __m256 emptyA = _mm256_setzero_ps(), emptyB = _mm256_setzero_ps();
  const __m256 meanA = regionMean<Kind, ScalarLoads>(q, a, plane1, isDepth, emptyA);
  const __m256 meanB = regionMean<Kind, ScalarLoads>(q, b, plane2, isDepth, emptyB);
  const __m256 depthScale = _mm256_set1_ps(0.001f);
  const __m256 scale = Kind == kDepthGroup    ? depthScale
                       : Kind == kColourGroup ? q.colourScale
                                              : _mm256_blendv_ps(q.colourScale, depthScale, isDepth);
  const __m256 theta = _mm256_mul_ps(_mm256_sub_ps(meanA, meanB), scale);
  // The scalar kernel's NaN (invalidResponse) for empty regions and depth regions without
  // a valid pixel (0/0 here would give x86's negative default NaN).
  const __m256 undefined =
      _mm256_or_ps(_mm256_xor_ps(_mm256_castsi256_ps(valid), _mm256_castsi256_ps(_mm256_set1_epi32(-1))),
                   _mm256_or_ps(emptyA, emptyB));
  return _mm256_blendv_ps(theta, _mm256_set1_ps(invalidResponse()), undefined);
}

// Query of the 8-wide kernel.
HF_AVX2 inline Query query8(const FeatureImagesView& images, int x, int y, float inverseDepth) {
  Query q;
  assert(images.layout.isInterleaved());  // the gathers below index the interleaved planes
  q.planes = reinterpret_cast<const int*>(images.planes);
  q.x = _mm256_set1_epi32(x);
  q.y = _mm256_set1_epi32(y);
  q.width = _mm256_set1_epi32(images.width);
  q.height = _mm256_set1_epi32(images.height);
  q.rowStride = _mm256_set1_epi32((images.width + 1) * kFeaturePlaneCount);
  q.inv = _mm256_set1_ps(inverseDepth);
  q.colourScale = _mm256_set1_ps(images.colourScale);
  return q;
}

// Responses f..f+7 into their places.
template <bool ScalarLoads>
HF_AVX2 inline void group8(const FeatureLanes& l, int f, const Query& q, float* out, int blockWidth,
                           std::int64_t blockStride) {
  const int kind = l.groupKind[std::size_t(f / 8)];
  const __m256 theta = kind == kDepthGroup    ? responses<kDepthGroup, ScalarLoads>(l, f, q)
                       : kind == kColourGroup ? responses<kColourGroup, ScalarLoads>(l, f, q)
                                              : responses<kMixedGroup, ScalarLoads>(l, f, q);
  float* to = out + std::int64_t(f / blockWidth) * blockStride + f % blockWidth;  // 8 | blockWidth: one block
  if (f + 8 <= l.count) {
    _mm256_storeu_ps(to, theta);
  } else {
    alignas(32) float tail[8];
    _mm256_store_ps(tail, theta);
    std::memcpy(to, tail, sizeof(float) * std::size_t(l.count - f));
  }
}

// One group of 8 from the 16-wide loop (mixed groups and unpaired ones).
template <bool ScalarLoads>
HF_AVX2 void sampleGroup8(const FeatureLanes& l, int f, const FeatureImagesView& images, int x, int y,
                          float inverseDepth, float* out, int blockWidth, std::int64_t blockStride) {
  group8<ScalarLoads>(l, f, query8(images, x, y, inverseDepth), out, blockWidth, blockStride);
}

template <bool ScalarLoads>
HF_AVX2 void sampleResponses(const FeatureLanes& l, const FeatureImagesView& images, int x, int y, float inverseDepth,
                             float* out, int blockWidth, std::int64_t blockStride) {
  const Query q = query8(images, x, y, inverseDepth);
  for (int f = 0; f < l.padded; f += 8) group8<ScalarLoads>(l, f, q, out, blockWidth, blockStride);
}

// ---- 16 features at a time (AVX-512F): the same operations on 16 lanes, for pairs of
// groups of 8 that are both all depth or both all colour (mixed groups run 8-wide).

#define HF_AVX512 __attribute__((target("avx512f")))
// Helpers of the 16-wide path must inline into it (GCC kept gather32 and pairs16 out of
// line there: ~20 % of a profile in calls).
#define HF_AVX512_INLINE __attribute__((target("avx512f"), always_inline)) inline
// GCC 12's AVX-512 headers start casts and extracts from _mm512_undefined_*(), which it
// then reports as uninitialised (a known false positive).
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wuninitialized"
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"

struct Query16 {
  const int* planes;
  __m512i x, y, width, height, rowStride;
  __m512 inv, colourScale;
};

HF_AVX512_INLINE __m512i scaled16(const float* field, int f, __m512 inv) {
  return _mm512_cvttps_epi32(_mm512_mul_ps(_mm512_loadu_ps(field + f), inv));
}

struct Region16 {
  __m512i x0, y0, x1, y1;
  __mmask16 valid;
};

HF_AVX512_INLINE Region16 clipped16(const Query16& q, const float* ox, const float* oy, const float* rx,
                                    const float* ry, int f) {
  const __m512i cx = _mm512_add_epi32(q.x, scaled16(ox, f, q.inv));
  const __m512i cy = _mm512_add_epi32(q.y, scaled16(oy, f, q.inv));
  const __m512i hx = scaled16(rx, f, q.inv), hy = scaled16(ry, f, q.inv);
  const __m512i zero = _mm512_setzero_si512(), one = _mm512_set1_epi32(1);
  Region16 r;
  r.x0 = _mm512_max_epi32(_mm512_sub_epi32(cx, hx), zero);
  r.y0 = _mm512_max_epi32(_mm512_sub_epi32(cy, hy), zero);
  r.x1 = _mm512_min_epi32(_mm512_add_epi32(_mm512_add_epi32(cx, hx), one), q.width);
  r.y1 = _mm512_min_epi32(_mm512_add_epi32(_mm512_add_epi32(cy, hy), one), q.height);
  r.valid = _mm512_cmpgt_epi32_mask(r.x1, r.x0) & _mm512_cmpgt_epi32_mask(r.y1, r.y0);
  return r;
}

struct Corners16 {
  __m512i a, b, c, d;
};
HF_AVX512_INLINE Corners16 corners16(const Query16& q, const Region16& r) {
  const __m512i row0 = _mm512_mullo_epi32(r.y0, q.rowStride), row1 = _mm512_mullo_epi32(r.y1, q.rowStride);
  const __m512i col0 = _mm512_add_epi32(_mm512_slli_epi32(r.x0, 2), r.x0);  // x · kFeaturePlaneCount
  const __m512i col1 = _mm512_add_epi32(_mm512_slli_epi32(r.x1, 2), r.x1);
  return {_mm512_add_epi32(row0, col0), _mm512_add_epi32(row0, col1), _mm512_add_epi32(row1, col0),
          _mm512_add_epi32(row1, col1)};
}

// planes[index] of 16 lanes.
template <bool ScalarLoads>
HF_AVX512_INLINE __m512i dwords16(const int* planes, __m512i index) {
  if (!ScalarLoads) return _mm512_i32gather_epi32(index, planes, 4);
  const __m256i lo = gather32(planes, _mm512_castsi512_si256(index));
  const __m256i hi = gather32(planes, _mm512_extracti64x4_epi64(index, 1));
  return _mm512_inserti64x4(_mm512_castsi256_si512(lo), hi, 1);
}

// The (depth, count) pairs of lanes 0-7 (half 0) or 8-15 (half 1) of `index`: 8 64-bit words.
template <bool ScalarLoads>
HF_AVX512_INLINE __m512i pairs16(const int* planes, __m512i index, int half) {
  const __m256i i = half == 0 ? _mm512_castsi512_si256(index) : _mm512_extracti64x4_epi64(index, 1);
  if (!ScalarLoads) return _mm512_i32gather_epi64(i, reinterpret_cast<const long long*>(planes), 4);
  const __m256i lo = gather64(planes, _mm256_castsi256_si128(i));
  const __m256i hi = gather64(planes, _mm256_extracti128_si256(i, 1));
  return _mm512_inserti64x4(_mm512_castsi256_si512(lo), hi, 1);
}

template <bool ScalarLoads>
HF_AVX512_INLINE __m512i pairSums16(const int* planes, const Corners16& k, int half) {
  return _mm512_add_epi32(_mm512_sub_epi32(_mm512_sub_epi32(pairs16<ScalarLoads>(planes, k.d, half),
                                                            pairs16<ScalarLoads>(planes, k.b, half)),
                                           pairs16<ScalarLoads>(planes, k.c, half)),
                          pairs16<ScalarLoads>(planes, k.a, half));
}

// The region mean of 16 depth lanes (empty: no valid pixel) or 16 colour lanes.
template <int Kind, bool ScalarLoads>
HF_AVX512_INLINE __m512 regionMean16(const Query16& q, const Region16& r, __m512i plane, __mmask16& empty) {
  static_assert(Kind != kMixedGroup, "mixed groups run 8-wide");
  const Corners16 k = corners16(q, r);
  if (Kind == kDepthGroup) {
    const __m512i low = pairSums16<ScalarLoads>(q.planes, k, 0), high = pairSums16<ScalarLoads>(q.planes, k, 1);
    // Even 32-bit words of low:high are the depth sums of lanes 0-15, odd ones the counts.
    const __m512i even = _mm512_setr_epi32(0, 2, 4, 6, 8, 10, 12, 14, 16, 18, 20, 22, 24, 26, 28, 30);
    const __m512i odd = _mm512_add_epi32(even, _mm512_set1_epi32(1));
    const __m512i sum = _mm512_permutex2var_epi32(low, even, high);
    const __m512i count = _mm512_permutex2var_epi32(low, odd, high);
    empty = _mm512_cmpeq_epi32_mask(count, _mm512_setzero_si512());
    // Correctly rounded unsigned conversions, as the scalar float(std::uint32_t).
    return _mm512_div_ps(_mm512_cvtepu32_ps(sum), _mm512_cvtepu32_ps(count));
  }
  const int* p = q.planes;
  const __m512i sum = _mm512_add_epi32(
      _mm512_sub_epi32(_mm512_sub_epi32(dwords16<ScalarLoads>(p, _mm512_add_epi32(k.d, plane)),
                                        dwords16<ScalarLoads>(p, _mm512_add_epi32(k.b, plane))),
                       dwords16<ScalarLoads>(p, _mm512_add_epi32(k.c, plane))),
      dwords16<ScalarLoads>(p, _mm512_add_epi32(k.a, plane)));
  empty = 0;
  const __m512i area = _mm512_mullo_epi32(_mm512_sub_epi32(r.x1, r.x0), _mm512_sub_epi32(r.y1, r.y0));
  return _mm512_div_ps(_mm512_cvtepi32_ps(sum), _mm512_cvtepi32_ps(area));
}

// The responses of features f..f+15, all of kind Kind.
template <int Kind, bool ScalarLoads>
HF_AVX512_INLINE __m512 responses16(const FeatureLanes& l, int f, const Query16& q) {
  Region16 a = clipped16(q, l.o1x.data(), l.o1y.data(), l.r1x.data(), l.r1y.data(), f);
  Region16 b = clipped16(q, l.o2x.data(), l.o2y.data(), l.r2x.data(), l.r2y.data(), f);
  // Where a region is empty, read the origin; the response becomes NaN below.
  const __mmask16 valid = a.valid & b.valid;
  for (__m512i* v : {&a.x0, &a.y0, &a.x1, &a.y1, &b.x0, &b.y0, &b.x1, &b.y1}) *v = _mm512_maskz_mov_epi32(valid, *v);
  const __m512i plane1 = _mm512_loadu_si512(l.plane1.data() + f);
  const __m512i plane2 = _mm512_loadu_si512(l.plane2.data() + f);
  __mmask16 emptyA = 0, emptyB = 0;
  const __m512 meanA = regionMean16<Kind, ScalarLoads>(q, a, plane1, emptyA);
  const __m512 meanB = regionMean16<Kind, ScalarLoads>(q, b, plane2, emptyB);
  const __m512 scale = Kind == kDepthGroup ? _mm512_set1_ps(0.001f) : q.colourScale;
  const __m512 theta = _mm512_mul_ps(_mm512_sub_ps(meanA, meanB), scale);
  const __mmask16 undefined = __mmask16(~valid) | emptyA | emptyB;
  return _mm512_mask_mov_ps(theta, undefined, _mm512_set1_ps(invalidResponse()));
}

// Stores responses f..f+15 (those below l.count) at their places (8 | blockWidth: each half is in one block).
HF_AVX512_INLINE void store16(const FeatureLanes& l, int f, __m512 theta, float* out, int blockWidth,
                              std::int64_t blockStride) {
  alignas(64) float v[16];
  _mm512_store_ps(v, theta);
  for (int h = 0; h < 2; ++h) {
    const int g = f + 8 * h;
    if (g >= l.count) break;
    float* to = out + std::int64_t(g / blockWidth) * blockStride + g % blockWidth;
    std::memcpy(to, v + 8 * h, sizeof(float) * std::size_t(std::min(8, l.count - g)));
  }
}

template <bool ScalarLoads>
HF_AVX512 void sampleResponses16(const FeatureLanes& l, const FeatureImagesView& images, int x, int y,
                                 float inverseDepth, float* out, int blockWidth, std::int64_t blockStride) {
  Query16 q;
  q.planes = reinterpret_cast<const int*>(images.planes);
  q.x = _mm512_set1_epi32(x);
  q.y = _mm512_set1_epi32(y);
  q.width = _mm512_set1_epi32(images.width);
  q.height = _mm512_set1_epi32(images.height);
  q.rowStride = _mm512_set1_epi32((images.width + 1) * kFeaturePlaneCount);
  q.inv = _mm512_set1_ps(inverseDepth);
  q.colourScale = _mm512_set1_ps(images.colourScale);
  for (int f = 0; f < l.padded;) {
    const int kind = l.groupKind[std::size_t(f / 8)];
    if (kind != kMixedGroup && f + 16 <= l.padded && l.groupKind[std::size_t(f / 8 + 1)] == kind) {
      const __m512 theta = kind == kDepthGroup ? responses16<kDepthGroup, ScalarLoads>(l, f, q)
                                               : responses16<kColourGroup, ScalarLoads>(l, f, q);
      store16(l, f, theta, out, blockWidth, blockStride);
      f += 16;
    } else {
      sampleGroup8<ScalarLoads>(l, f, images, x, y, inverseDepth, out, blockWidth, blockStride);
      f += 8;
    }
  }
}

#pragma GCC diagnostic pop

}  // namespace

bool cpuHasSimdResponses() { return __builtin_cpu_supports("avx2"); }

bool cpuPrefersScalarLoads() {
  __builtin_cpu_init();
  return __builtin_cpu_is("amd");
}

bool cpuHasWideResponses() { return __builtin_cpu_supports("avx512f"); }

void sampleResponsesSimd(const FeatureLanes& l, const FeatureImagesView& images, int x, int y, float inverseDepth,
                         float* out, int blockWidth, std::int64_t blockStride) {
  if (l.wide) {
    if (l.scalarLoads) sampleResponses16<true>(l, images, x, y, inverseDepth, out, blockWidth, blockStride);
    else sampleResponses16<false>(l, images, x, y, inverseDepth, out, blockWidth, blockStride);
    return;
  }
  if (l.scalarLoads) sampleResponses<true>(l, images, x, y, inverseDepth, out, blockWidth, blockStride);
  else sampleResponses<false>(l, images, x, y, inverseDepth, out, blockWidth, blockStride);
}

#else

bool cpuHasSimdResponses() { return false; }

bool cpuPrefersScalarLoads() { return false; }

bool cpuHasWideResponses() { return false; }

void sampleResponsesSimd(const FeatureLanes&, const FeatureImagesView&, int, int, float, float*, int, std::int64_t) {
  throw Error("sampleResponsesSimd: this build has no AVX2 responses");
}

#endif

}  // namespace hf::forest::detail
