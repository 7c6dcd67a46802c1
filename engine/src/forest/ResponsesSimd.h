#pragma once
// Every feature's response at one training sample, 8 features at a time in AVX2 (x86-64
// CPUs from 2013 on), for the CPU histogram pass (LevelCPU.cpp, phase 1). The per-element
// maths is featureResponse's (hf/forest/Feature.h) lane by lane: the same float multiply,
// truncating conversion, clipping, integer region sums modulo 2^32, correctly rounded
// int → float conversions, IEEE divide, subtract and multiply, and the same NaN, so the
// responses are bit-identical to the shared scalar kernel's (ResponsesSimdTest compares
// them) and the trees stay those of the scalar path and of CUDA. The corners of the 8
// regions come from the integral planes by gathers; callers without AVX2 (cpuHasSimdResponses()
// false) use the scalar kernel.

#include <cstdint>
#include <vector>

#include "hf/forest/Feature.h"

namespace hf::forest::detail {

/// A level's features in the layout the SIMD responses read: one array per field, as
/// floats (exact: the fields are int16), padded to a multiple of 8 lanes.
struct FeatureLanes {
  int count = 0;                                              ///< features
  int padded = 0;                                             ///< count rounded up to a multiple of 8
  std::vector<float> o1x, o1y, r1x, r1y, o2x, o2y, r2x, r2y;  ///< [padded] pixel·metres
  std::vector<std::int32_t> plane1, plane2;                   ///< [padded] integral plane of region 1 / 2's sum
  std::vector<std::int32_t> depth;                            ///< [padded] −1 for a depth feature, 0 for colour
  std::vector<std::uint8_t> groupKind;                        ///< [padded / 8] 0 all depth, 1 all colour, 2 mixed
  /// Corners by scalar loads and inserts instead of vpgather (cpuPrefersScalarLoads();
  /// the same values either way, tests set both).
  bool scalarLoads = false;
  /// Pairs of homogeneous groups 16 lanes at a time in AVX-512F (cpuHasWideResponses(); the same bits).
  bool wide = false;
};

FeatureLanes makeFeatureLanes(const std::vector<Feature>& features);

/// True when this build and CPU can run sampleResponsesSimd.
bool cpuHasSimdResponses();

/// True on CPUs whose vpgather is slower than scalar loads for phase 1's corners (AMD
/// Zen: microcoded gathers; BM_ForestPhase1 on the Zen 5 VM: 9.2–9.4 → 8.4 ns per response).
bool cpuPrefersScalarLoads();

/// True when sampleResponsesSimd can run 16 features at a time (AVX-512F).
bool cpuHasWideResponses();

/// featureResponseInverseDepth(images, feature f, x, y, inverseDepth) for every feature f
/// of `lanes` (bit for bit), into out[(f / blockWidth) · blockStride + f % blockWidth]
/// (blockWidth a multiple of 8; one row: blockWidth = blockStride ≥ count). Writes those
/// `count` floats only. Throws hf::Error in builds without AVX2 code.
void sampleResponsesSimd(const FeatureLanes& lanes, const FeatureImagesView& images, int x, int y, float inverseDepth,
                         float* out, int blockWidth, std::int64_t blockStride);

}  // namespace hf::forest::detail
