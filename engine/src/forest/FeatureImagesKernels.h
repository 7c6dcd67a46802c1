#pragma once
// Per-pixel maths of the feature planes (hf/forest/Feature.h), compiled for the CPU
// (FeatureImagesCPU.cpp) and CUDA (FeatureImagesCUDA.cu): CIELab conversion with
// correctly rounded operations only, so both backends give identical planes.

#include <cmath>
#include <cstdint>

#include "hf/core/HostDevice.h"
#include "hf/core/PixelTypes.h"
#include "hf/forest/ExactMath.h"
#include "hf/forest/Feature.h"

namespace hf::forest::detail {

/// Cube root of t in (0, 2] by Newton's method with correctly rounded steps.
HF_HD_INLINE float exactCbrt(float t) {
  float y = exact::add(0.5f, exact::mul(0.5f, t));  // above the root for t in (0, 2]
  for (int i = 0; i < 10; ++i) {
    const float y2 = exact::mul(y, y);
    y = exact::div(exact::add(exact::add(y, y), exact::div(t, y2)), 3.0f);
  }
  return y;
}

/// CIE f(t) of the Lab conversion.
HF_HD_INLINE float labF(float t) {
  constexpr float kEpsilon = 216.0f / 24389.0f, kKappa = 24389.0f / 27.0f;
  return t > kEpsilon ? exactCbrt(t) : exact::div(exact::add(exact::mul(kKappa, t), 16.0f), 116.0f);
}

HF_HD_INLINE float dot3(float a0, float a1, float a2, float b0, float b1, float b2) {
  return exact::add(exact::add(exact::mul(a0, b0), exact::mul(a1, b1)), exact::mul(a2, b2));
}

HF_HD_INLINE std::int32_t roundToInt(float v) { return std::int32_t(floorf(exact::add(v, 0.5f))); }

/// L*, a*, b* (D65) of an sRGB pixel, as round(16 · value); `linear` is the 256-entry
/// sRGB decoding table.
HF_HD_INLINE void labFixedPoint(Rgb8 c, const float* linear,  // [256]
                                std::int32_t out[3]) {
  const float r = linear[c.r], g = linear[c.g], b = linear[c.b];
  const float x = exact::div(dot3(0.4124564f, 0.3575761f, 0.1804375f, r, g, b), 0.95047f);
  const float y = dot3(0.2126729f, 0.7151522f, 0.0721750f, r, g, b);
  const float z = exact::div(dot3(0.0193339f, 0.1191920f, 0.9503041f, r, g, b), 1.08883f);
  const float fx = labF(x), fy = labF(y), fz = labF(z);
  const float l = exact::sub(exact::mul(116.0f, fy), 16.0f);
  const float a = exact::mul(500.0f, exact::sub(fx, fy));
  const float bb = exact::mul(200.0f, exact::sub(fy, fz));
  const float s = float(kLabFixedPointScale);
  out[0] = roundToInt(exact::mul(l, s));
  out[1] = roundToInt(exact::mul(a, s));
  out[2] = roundToInt(exact::mul(bb, s));
}

/// Depth filling (optional): a pixel without depth takes the depth of the nearest valid
/// pixel within `radius` on its row (the farther one on a tie: holes are mostly at
/// occlusion edges, behind the foreground).
HF_HD_INLINE float filledDepth(const float* depth,  // [height, width] metres
                               int width, int x, int y, int radius) {
  const float* row = depth + std::int64_t(y) * width;
  if (row[x] > 0.0f) return row[x];
  for (int r = 1; r <= radius; ++r) {
    const float left = x - r >= 0 ? row[x - r] : 0.0f;
    const float right = x + r < width ? row[x + r] : 0.0f;
    if (left > 0.0f || right > 0.0f) return left > right ? left : right;
  }
  return 0.0f;
}

inline constexpr int kDepthFillRadius = 8;

/// The depth a pixel's feature planes use: filled when `fill`, else the input with
/// missing or negative depth as 0.
HF_HD_INLINE float planeDepth(const float* depth,  // [height, width] metres
                              int width, int x, int y, bool fill) {
  const float d = depth[std::int64_t(y) * width + x];
  return fill ? filledDepth(depth, width, x, y, kDepthFillRadius) : (d > 0.0f ? d : 0.0f);
}

/// The kFeaturePlaneCount plane values of one pixel (before summation): depth in
/// millimetres, valid flag, three colour channels (RGB, or CIELab in fixed point).
HF_HD_INLINE void pixelPlaneValues(Rgb8 c, float depthMetres, const float* linear,  // [256]
                                   bool lab, std::uint32_t out[kFeaturePlaneCount]) {
  const std::uint32_t mm = depthMillimetres(depthMetres);
  out[kDepthPlane] = mm;
  out[kValidPlane] = mm > 0 ? 1u : 0u;
  if (lab) {
    std::int32_t v[3];
    labFixedPoint(c, linear, v);
    for (int k = 0; k < 3; ++k) out[kColourPlane0 + k] = std::uint32_t(v[k]);
  } else {
    out[kColourPlane0 + 0] = c.r;
    out[kColourPlane0 + 1] = c.g;
    out[kColourPlane0 + 2] = c.b;
  }
}

}  // namespace hf::forest::detail
