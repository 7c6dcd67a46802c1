#pragma once
// Per-pixel maths of depth preprocessing, shared by the CPU and CUDA backends:
// depth clean-up, bilateral filter, 2x2 pyramid downsampling, vertex and normal maps,
// and the intensity pyramid of the photometric term. Depth is metres with 0 = none;
// vertices and normals are camera-frame Float3 with x = NaN where invalid; intensity is
// grey in [0, 1].

#include <cmath>

#include "fusion/KernelMath.h"
#include "hf/core/HostDevice.h"
#include "hf/core/PixelTypes.h"
#include "hf/fusion/Float3.h"

namespace hf::fusion::detail {

inline constexpr int kBilateralRadius = 2;  // 5x5 window

/// The depth a kernel may use: d when finite and in [minDepth, maxDepth], else 0.
HF_HD_INLINE float cleanDepth(float d, float minDepth, float maxDepth) {
  return (d >= minDepth && d <= maxDepth) ? d : 0.0f;  // NaN fails both comparisons
}

/// exp(-x) for x >= 0 as (1 - x / 16)^16 (0 beyond x = 16): within 0.035 of it
/// everywhere, smooth, and four multiplications on either backend (no division).
HF_HD_INLINE float gaussianFalloff(float x) {
  float a = maxf(0.0f, 1.0f - 0.0625f * x);
  a *= a;
  a *= a;
  a *= a;
  return a * a;
}

/// Bilateral filter of one pixel over a 5x5 window of cleaned depth; 0 stays 0. The
/// weight of a neighbour at offset (dx, dy) with depth difference dd is
/// gaussianFalloff((dx^2 + dy^2) invSpace2 + dd^2 invDepth2), with
/// invSpace2 = 1 / (2 sigma_space^2) (pixels) and invDepth2 = 1 / (2 sigma_depth^2) (metres).
HF_HD_INLINE float bilateralPixel(const float* depth,  // [h, w], cleaned
                                  int w, int h, int x, int y, float invSpace2, float invDepth2) {
  const float centre = depth[y * w + x];
  if (centre <= 0.0f) return 0.0f;
  float sum = 0.0f, weightSum = 0.0f;
  for (int dy = -kBilateralRadius; dy <= kBilateralRadius; ++dy) {
    const int yy = y + dy;
    if (yy < 0 || yy >= h) continue;
    for (int dx = -kBilateralRadius; dx <= kBilateralRadius; ++dx) {
      const int xx = x + dx;
      if (xx < 0 || xx >= w) continue;
      const float d = depth[yy * w + xx];
      if (d <= 0.0f) continue;
      const float diff = d - centre;
      const float wgt = gaussianFalloff(float(dx * dx + dy * dy) * invSpace2 + diff * diff * invDepth2);
      sum += wgt * d;
      weightSum += wgt;
    }
  }
  return sum / weightSum;  // the centre itself has weight 1
}

/// One pixel of the next pyramid level: the mean of the 2x2 block's depths within
/// 3 sigma_depth of the block's top-left depth (KinectFusion's edge-preserving pyrDown).
HF_HD_INLINE float downsamplePixel(const float* depth,  // [h, w] finer level
                                   int w, int x, int y, float sigmaDepth) {
  const float centre = depth[(2 * y) * w + 2 * x];
  if (centre <= 0.0f) return 0.0f;
  float sum = 0.0f;
  int count = 0;
  for (int dy = 0; dy < 2; ++dy)
    for (int dx = 0; dx < 2; ++dx) {
      const float d = depth[(2 * y + dy) * w + 2 * x + dx];
      if (d > 0.0f && fabsf(d - centre) < 3.0f * sigmaDepth) {
        sum += d;
        ++count;
      }
    }
  return sum / float(count);
}

/// The camera-frame point at pixel (x, y), or invalid without depth.
HF_HD_INLINE Float3 vertexPixel(float d, int x, int y, float fx, float fy, float cx, float cy) {
  if (d <= 0.0f) return Float3::invalid();
  return Float3{(float(x) - cx) * d / fx, (float(y) - cy) * d / fy, d};
}

/// The unit normal at pixel (x, y) from differences of the vertex map (central where
/// both neighbours have depth, else one-sided), facing the camera; invalid at the
/// border, without depth on either side along x or y, or across a depth jump larger
/// than depthJump * z^2 per pixel (metres; Kinect noise grows with z^2).
HF_HD_INLINE Float3 normalPixel(const Float3* vertices,  // [h, w]
                                int w, int h, int x, int y, float depthJump) {
  if (x < 1 || y < 1 || x >= w - 1 || y >= h - 1) return Float3::invalid();
  const Float3 c = vertices[y * w + x];
  if (!c.valid()) return Float3::invalid();
  Float3 l = vertices[y * w + x - 1], r = vertices[y * w + x + 1];
  Float3 u = vertices[(y - 1) * w + x], d = vertices[(y + 1) * w + x];
  float spanX = 2.0f, spanY = 2.0f;
  if (!l.valid()) l = c, spanX -= 1.0f;
  if (!r.valid()) r = c, spanX -= 1.0f;
  if (!u.valid()) u = c, spanY -= 1.0f;
  if (!d.valid()) d = c, spanY -= 1.0f;
  if (spanX < 1.0f || spanY < 1.0f) return Float3::invalid();
  const float jump = depthJump * c.z * c.z;
  if (fabsf(r.z - l.z) > spanX * jump || fabsf(d.z - u.z) > spanY * jump) return Float3::invalid();
  Float3 n = cross(r - l, d - u);
  const float len = norm(n);
  if (!(len > 0.0f)) return Float3::invalid();
  n = (1.0f / len) * n;
  if (dot(n, c) > 0.0f) n = -1.0f * n;
  return n;
}

/// Grey intensity in [0, 1] at pixel (x, y), smoothed by a 5x5 binomial (sigma 1 px,
/// clamped at the border). The photometric term interpolates and differentiates it
/// between pixel centres, which only holds for a band-limited image: on sharp or
/// aliased texture the cost favours whole-pixel alignment, i.e. the last pose, and a
/// moving camera's tracked motion lags (measured: docs/fusion.md).
HF_HD_INLINE float intensityPixel(const Rgb8* color,  // [h, w]
                                  int w, int h, int x, int y) {
  const float kernel[5] = {1.0f / 16, 4.0f / 16, 6.0f / 16, 4.0f / 16, 1.0f / 16};
  float sum = 0.0f;
  for (int dy = -2; dy <= 2; ++dy) {
    const int yy = y + dy < 0 ? 0 : (y + dy >= h ? h - 1 : y + dy);
    float row = 0.0f;
    for (int dx = -2; dx <= 2; ++dx) {
      const int xx = x + dx < 0 ? 0 : (x + dx >= w ? w - 1 : x + dx);
      const Rgb8 c = color[yy * w + xx];
      row += kernel[dx + 2] * (0.299f * float(c.r) + 0.587f * float(c.g) + 0.114f * float(c.b));
    }
    sum += kernel[dy + 2] * row;
  }
  return sum * (1.0f / 255.0f);
}

/// One pixel of the next intensity level: a 4x4 binomial (1 3 3 1) / 8 per axis about
/// the 2x2 block's centre (clamped at the border), so the centre moves as
/// Intrinsics::pyramidLevel's does and the level is low-passed before it is decimated.
HF_HD_INLINE float downsampleIntensityPixel(const float* intensity,  // [h, w] finer level
                                            int w, int h, int x, int y) {
  const float kernel[4] = {0.125f, 0.375f, 0.375f, 0.125f};
  float sum = 0.0f;
  for (int dy = 0; dy < 4; ++dy) {
    const int yy = 2 * y - 1 + dy < 0 ? 0 : (2 * y - 1 + dy >= h ? h - 1 : 2 * y - 1 + dy);
    float row = 0.0f;
    for (int dx = 0; dx < 4; ++dx) {
      const int xx = 2 * x - 1 + dx < 0 ? 0 : (2 * x - 1 + dx >= w ? w - 1 : 2 * x - 1 + dx);
      row += kernel[dx] * intensity[yy * w + xx];
    }
    sum += kernel[dy] * row;
  }
  return sum;
}

}  // namespace hf::fusion::detail
