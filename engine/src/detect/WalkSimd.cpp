#include "detect/WalkSimd.h"

#include <cassert>
#include <cstddef>

#include "hf/core/Error.h"

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#include <immintrin.h>
#define HF_WALK_AVX2 1
#else
#define HF_WALK_AVX2 0
#endif

namespace hf::detect::detail {

#if HF_WALK_AVX2

namespace {

#define HF_AVX2 __attribute__((target("avx2")))

// WalkNode as 32-bit words: four words of two int16 each (the feature), then the
// threshold, left, statistics, and the word of depthFeature, plane1, plane2.
constexpr int kNodeWords = int(sizeof(kernels::WalkNode) / 4);
constexpr int kThresholdWord = int(offsetof(kernels::WalkNode, threshold) / 4);
constexpr int kLeftWord = int(offsetof(kernels::WalkNode, left) / 4);
constexpr int kTypeWord = int(offsetof(kernels::WalkNode, depthFeature) / 4);
static_assert(offsetof(kernels::WalkNode, offset1x) == 0 && offsetof(kernels::WalkNode, offset1y) == 2 &&
                  offsetof(kernels::WalkNode, region1x) == 4 && offsetof(kernels::WalkNode, region1y) == 6 &&
                  offsetof(kernels::WalkNode, offset2x) == 8 && offsetof(kernels::WalkNode, region2y) == 14,
              "the feature's eight int16 lead WalkNode");
static_assert(offsetof(kernels::WalkNode, plane1) == offsetof(kernels::WalkNode, depthFeature) + 1 &&
                  offsetof(kernels::WalkNode, plane2) == offsetof(kernels::WalkNode, depthFeature) + 2,
              "depthFeature, plane1, plane2 share one word");

// The two int16 of a word (little endian: first in the low half) as floats (exact).
struct Pair {
  __m256 first, second;
};
HF_AVX2 inline Pair gatherPair(const int* base, __m256i index, int word) {
  const __m256i v = _mm256_i32gather_epi32(base + word, index, 4);
  return {_mm256_cvtepi32_ps(_mm256_srai_epi32(_mm256_slli_epi32(v, 16), 16)),
          _mm256_cvtepi32_ps(_mm256_srai_epi32(v, 16))};
}

// float(v) of unsigned 32-bit lanes, correctly rounded as the scalar conversion: both
// halves convert exactly and their sum is rounded once.
HF_AVX2 inline __m256 unsignedToFloat(__m256i v) {
  const __m256 high = _mm256_mul_ps(_mm256_cvtepi32_ps(_mm256_srli_epi32(v, 16)), _mm256_set1_ps(65536.0f));
  const __m256 low = _mm256_cvtepi32_ps(_mm256_and_si256(v, _mm256_set1_epi32(0xffff)));
  return _mm256_add_ps(high, low);
}

struct Region {
  __m256i x0, y0, x1, y1;
  __m256i valid;
};

// forest::clippedRegion of the region centred at x + scaleByDepth(ox), y + scaleByDepth(oy)
// with half-extents scaleByDepth(rx), scaleByDepth(ry) (scaleByDepth(v) = int(v · inv)).
HF_AVX2 inline Region clipped(__m256i x, __m256i y, Pair offset, Pair extent, __m256 inv, __m256i width,
                              __m256i height) {
  const __m256i cx = _mm256_add_epi32(x, _mm256_cvttps_epi32(_mm256_mul_ps(offset.first, inv)));
  const __m256i cy = _mm256_add_epi32(y, _mm256_cvttps_epi32(_mm256_mul_ps(offset.second, inv)));
  const __m256i hx = _mm256_cvttps_epi32(_mm256_mul_ps(extent.first, inv));
  const __m256i hy = _mm256_cvttps_epi32(_mm256_mul_ps(extent.second, inv));
  const __m256i zero = _mm256_setzero_si256(), one = _mm256_set1_epi32(1);
  Region r;
  r.x0 = _mm256_max_epi32(_mm256_sub_epi32(cx, hx), zero);
  r.y0 = _mm256_max_epi32(_mm256_sub_epi32(cy, hy), zero);
  r.x1 = _mm256_min_epi32(_mm256_add_epi32(_mm256_add_epi32(cx, hx), one), width);
  r.y1 = _mm256_min_epi32(_mm256_add_epi32(_mm256_add_epi32(cy, hy), one), height);
  r.valid = _mm256_and_si256(_mm256_cmpgt_epi32(r.x1, r.x0), _mm256_cmpgt_epi32(r.y1, r.y0));
  return r;
}

// The 64 bits at plane p and p + 1 of corner index i (in 32-bit words) for 8 lanes, as
// two vectors of 4 lanes (0-3 and 4-7), each lane (plane p, plane p + 1).
struct Corner {
  __m256i low, high;
};
HF_AVX2 inline Corner gatherCorner(const long long* planes, __m256i index) {
  return {_mm256_i32gather_epi64(planes, _mm256_castsi256_si128(index), 4),
          _mm256_i32gather_epi64(planes, _mm256_extracti128_si256(index, 1), 4)};
}

// forest::regionSum (d − b − c + a, modulo 2^32) of plane p (the sum) and p + 1 (for a
// depth feature p = 0, so the valid count) over the region: both from one 64-bit read
// per corner. The planes' buffer holds one word past the last corner for plane 4's read.
HF_AVX2 inline void regionSums(const long long* planes, const Region& r, __m256i plane, __m256i rowStride, __m256i& sum,
                               __m256i& next) {
  const __m256i five = _mm256_set1_epi32(forest::kFeaturePlaneCount);
  const __m256i row0 = _mm256_mullo_epi32(r.y0, rowStride), row1 = _mm256_mullo_epi32(r.y1, rowStride);
  const __m256i col0 = _mm256_add_epi32(_mm256_mullo_epi32(r.x0, five), plane);
  const __m256i col1 = _mm256_add_epi32(_mm256_mullo_epi32(r.x1, five), plane);
  const Corner a = gatherCorner(planes, _mm256_add_epi32(row0, col0));
  const Corner b = gatherCorner(planes, _mm256_add_epi32(row0, col1));
  const Corner c = gatherCorner(planes, _mm256_add_epi32(row1, col0));
  const Corner d = gatherCorner(planes, _mm256_add_epi32(row1, col1));
  const __m256i low = _mm256_add_epi32(_mm256_sub_epi32(_mm256_sub_epi32(d.low, b.low), c.low), a.low);
  const __m256i high = _mm256_add_epi32(_mm256_sub_epi32(_mm256_sub_epi32(d.high, b.high), c.high), a.high);
  // (p, p+1) pairs of lanes 0-3 and 4-7 → the p words of lanes 0-7, and the p+1 words.
  const __m256 l = _mm256_castsi256_ps(low), h = _mm256_castsi256_ps(high);
  sum = _mm256_permute4x64_epi64(_mm256_castps_si256(_mm256_shuffle_ps(l, h, _MM_SHUFFLE(2, 0, 2, 0))),
                                 _MM_SHUFFLE(3, 1, 2, 0));
  next = _mm256_permute4x64_epi64(_mm256_castps_si256(_mm256_shuffle_ps(l, h, _MM_SHUFFLE(3, 1, 3, 1))),
                                  _MM_SHUFFLE(3, 1, 2, 0));
}

// kernels::walkRegionMean on 8 lanes (coordinates already zeroed where invalid).
HF_AVX2 inline __m256 regionMean(const long long* planes, const Region& r, __m256i plane, __m256 isDepth,
                                 __m256i rowStride) {
  __m256i sum, count;
  regionSums(planes, r, plane, rowStride, sum, count);
  const __m256i area = _mm256_mullo_epi32(_mm256_sub_epi32(r.x1, r.x0), _mm256_sub_epi32(r.y1, r.y0));
  const __m256 numerator = _mm256_blendv_ps(_mm256_cvtepi32_ps(sum), unsignedToFloat(sum), isDepth);
  const __m256 denominator = _mm256_blendv_ps(_mm256_cvtepi32_ps(area), unsignedToFloat(count), isDepth);
  return _mm256_div_ps(numerator, denominator);
}

// One group of 8 lanes: their pixels and where their walks are.
struct Walk {
  __m256i x, node, walking;
  __m256 inv;
};

// The frame-wide constants of the walk.
struct Frame {
  const int* nodes;         // the nodes as 32-bit words
  const long long* planes;  // the feature planes, read 64 bits at a time
  __m256i y, width, height, rowStride;
  __m256 colourScale;
};

HF_AVX2 inline Walk startWalk(const int* xs, const float* depth) {
  const __m256 d = _mm256_loadu_ps(depth);
  const __m256 one = _mm256_set1_ps(1.0f);
  const __m256 hasDepth = _mm256_cmp_ps(d, _mm256_setzero_ps(), _CMP_GT_OQ);
  Walk w;
  w.x = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(xs));
  w.node = _mm256_setzero_si256();
  w.walking = _mm256_castps_si256(hasDepth);
  // Lanes without depth walk with depth 1 (in-bounds reads) and keep node 0.
  w.inv = _mm256_div_ps(one, _mm256_blendv_ps(one, d, hasDepth));
  return w;
}

// kernels::walkStep on the lanes still walking; false when none is left.
HF_AVX2 inline bool stepWalk(Walk& w, const Frame& f) {
  const __m256i minusOne = _mm256_set1_epi32(-1), byte = _mm256_set1_epi32(0xff), zero = _mm256_setzero_si256();
  const __m256i index = _mm256_mullo_epi32(w.node, _mm256_set1_epi32(kNodeWords));
  const __m256i left = _mm256_i32gather_epi32(f.nodes + kLeftWord, index, 4);
  w.walking = _mm256_and_si256(w.walking, _mm256_cmpgt_epi32(left, minusOne));
  if (_mm256_testz_si256(w.walking, w.walking)) return false;
  const Region a =
      clipped(w.x, f.y, gatherPair(f.nodes, index, 0), gatherPair(f.nodes, index, 1), w.inv, f.width, f.height);
  Region b = clipped(w.x, f.y, gatherPair(f.nodes, index, 2), gatherPair(f.nodes, index, 3), w.inv, f.width, f.height);
  const __m256i valid = _mm256_and_si256(a.valid, b.valid);
  // Where a region is empty, read the origin (as walkResponse); θ becomes NaN below.
  Region ra = a;
  for (__m256i* v : {&ra.x0, &ra.y0, &ra.x1, &ra.y1, &b.x0, &b.y0, &b.x1, &b.y1}) *v = _mm256_and_si256(*v, valid);
  const __m256i type = _mm256_i32gather_epi32(f.nodes + kTypeWord, index, 4);
  const __m256 isDepth = _mm256_castsi256_ps(_mm256_cmpgt_epi32(_mm256_and_si256(type, byte), zero));
  const __m256i plane1 = _mm256_and_si256(_mm256_srli_epi32(type, 8), byte);
  const __m256i plane2 = _mm256_and_si256(_mm256_srli_epi32(type, 16), byte);
  const __m256 meanA = regionMean(f.planes, ra, plane1, isDepth, f.rowStride);
  const __m256 meanB = regionMean(f.planes, b, plane2, isDepth, f.rowStride);
  const __m256 scale = _mm256_blendv_ps(f.colourScale, _mm256_set1_ps(0.001f), isDepth);
  __m256 theta = _mm256_mul_ps(_mm256_sub_ps(meanA, meanB), scale);
  theta = _mm256_blendv_ps(_mm256_set1_ps(forest::invalidResponse()), theta, _mm256_castsi256_ps(valid));
  const __m256 threshold = _mm256_i32gather_ps(reinterpret_cast<const float*>(f.nodes + kThresholdWord), index, 4);
  // goesLeft: θ <= τ (false for NaN); the child is left + 1 unless it goes left.
  const __m256i goesLeft = _mm256_castps_si256(_mm256_cmp_ps(theta, threshold, _CMP_LE_OQ));
  const __m256i child = _mm256_add_epi32(_mm256_sub_epi32(left, minusOne), goesLeft);
  w.node = _mm256_blendv_epi8(w.node, child, w.walking);
  return true;
}

}  // namespace

bool cpuHasSimdWalk() { return __builtin_cpu_supports("avx2"); }

HF_AVX2 void walkLanesSimd(const kernels::WalkNode* nodes, const forest::FeatureImagesView& images, const int* xs,
                           int y, const float* depth, int* out) {
  Frame f;
  assert(images.layout.isInterleaved());  // the gathers below index the interleaved planes
  f.nodes = reinterpret_cast<const int*>(nodes);
  f.planes = reinterpret_cast<const long long*>(images.planes);
  f.y = _mm256_set1_epi32(y);
  f.width = _mm256_set1_epi32(images.width);
  f.height = _mm256_set1_epi32(images.height);
  f.rowStride = _mm256_set1_epi32((images.width + 1) * forest::kFeaturePlaneCount);
  f.colourScale = _mm256_set1_ps(images.colourScale);
  // Two groups of 8 side by side: one group's step is a chain of gathers, divisions and
  // a compare; the other's fills the time the first waits.
  Walk a = startWalk(xs, depth), b = startWalk(xs + 8, depth + 8);
  bool walkingA = true, walkingB = true;
  while (walkingA | walkingB) {
    if (walkingA) walkingA = stepWalk(a, f);
    if (walkingB) walkingB = stepWalk(b, f);
  }
  _mm256_storeu_si256(reinterpret_cast<__m256i*>(out), a.node);
  _mm256_storeu_si256(reinterpret_cast<__m256i*>(out + 8), b.node);
}

#else

bool cpuHasSimdWalk() { return false; }

void walkLanesSimd(const kernels::WalkNode*, const forest::FeatureImagesView&, const int*, int, const float*, int*) {
  throw Error("walkLanesSimd: this build has no AVX2 walk");
}

#endif

}  // namespace hf::detect::detail
