#pragma once
// The forest's split features (thesis §2.3, §4.1) and their per-pixel response, the
// one source of truth for training (CPU and CUDA) and detection.
//
// A feature compares two rectangular regions around a query pixel q of depth d(q):
//
//     θ(q) = φ1(q + o1 / d(q)) − φ2(q + o2 / d(q))
//
// where φk is the mean of channel ck over a rectangle centred at q + ok/d(q) with
// half-extents rk/d(q). Offsets ok and half-extents rk are integers in pixel·metres
// (a pixel offset at 1 m depth), so the feature covers the same metric patch at any
// distance. Pixel offsets are truncated towards zero: dx = int(o.x · (1/d)) with 1/d
// rounded to float once; half-extents likewise, so a region is
// (2·int(r.x/d)+1) × (2·int(r.y/d)+1) pixels.
//
//   * Depth features compare mean depth with mean depth; only valid pixels (depth > 0)
//     count; θ is in metres.
//   * Colour features compare any colour channel with any other (RGB, 0..255, or
//     CIELab L*, a*, b*); θ is in the channel's units.
//
// A region is clipped to the image; when nothing is left (fully outside), or a depth
// region holds no valid pixel, θ is NaN. The split test is `θ <= τ` → left child,
// otherwise right, so NaN responses always go right.
//
// Region sums come from integral images (thesis Figure 4.1): FeatureImagesView points
// at (H+1) × (W+1) pixels of 5 uint32 planes, I(x, y, p) = sum of channel p over
// [0, x) × [0, y), accumulated modulo 2^32. Two layouts (PlaneLayout): interleaved
// (pixel-major, so the planes of one corner share a cache line; the CPU's SIMD code
// gathers from it) and, on the GPU, planar: the depth and valid-count planes as one
// pair plane (a depth region's corner is one 8-byte load), then each colour plane on
// its own, so a small region's two corners of a row usually share a 32-byte sector (the
// GPU's histogram kernel was bound by the L2 sectors it fetches). A region sum is
// d − c − b + a (also modulo 2^32), which is exact as long as the true region sum fits in
// 32 bits, and identical on every backend and for any summation order.
//
//   plane 0  depth in millimetres (0 where invalid)             — unsigned sums
//   plane 1  valid-depth count (1 where depth > 0)              — unsigned sums
//   plane 2..4 colour channel 0..2: R, G, B as 0..255, or CIELab as round(16·L*),
//            round(16·a*), round(16·b*)                          — signed sums
//              (two's complement; `colourScale` converts back: 1 or 1/16)

#include <cmath>
#include <cstdint>
#include <limits>

#include "hf/core/HostDevice.h"
#include "hf/forest/ExactMath.h"

namespace hf::forest {

enum class FeatureType : std::uint8_t { Depth = 0, Colour = 1 };

/// Number of integral planes in FeatureImagesView.
inline constexpr int kFeaturePlaneCount = 5;
inline constexpr int kDepthPlane = 0;
inline constexpr int kValidPlane = 1;
inline constexpr int kColourPlane0 = 2;
/// Fixed-point scale of CIELab channels in the colour planes (value = round(16 · L*)).
inline constexpr int kLabFixedPointScale = 16;

/// One split feature; 20 bytes, trivially copyable (kernels take it by value).
struct Feature {
  FeatureType type = FeatureType::Depth;
  std::uint8_t channel1 = 0;  ///< colour channel (0..2) of region 1; 0 for depth
  std::uint8_t channel2 = 0;  ///< colour channel (0..2) of region 2; 0 for depth
  std::uint8_t reserved = 0;
  std::int16_t offset1x = 0, offset1y = 0;  ///< pixel·metres
  std::int16_t region1x = 0, region1y = 0;  ///< half-extents, pixel·metres (>= 0)
  std::int16_t offset2x = 0, offset2y = 0;
  std::int16_t region2x = 0, region2y = 0;

  friend bool operator==(const Feature&, const Feature&) = default;
};
static_assert(sizeof(Feature) == 20, "Feature must stay 20 bytes (it is in kernels and files)");

/// Where plane p of integral pixel i = y · (width+1) + x is: element
/// i · pairStride + p of the depth pair (p = 0, 1), element colourBase + c · colourPlaneStride
/// + i · colourStride of colour plane c = p − 2.
struct PlaneLayout {
  std::int32_t pairStride = kFeaturePlaneCount;
  std::int32_t colourStride = kFeaturePlaneCount;
  std::int64_t colourBase = kColourPlane0;
  std::int64_t colourPlaneStride = 1;

  /// Pixel-major: the 5 planes of a pixel side by side (FeatureImages, the CPU).
  static constexpr PlaneLayout interleaved() { return PlaneLayout{}; }
  /// The depth pair plane, then colour planes 0, 1, 2 (DeviceFeatureImages, the GPU).
  static constexpr PlaneLayout planar(int width, int height) {
    const std::int64_t pixels = std::int64_t(width + 1) * std::int64_t(height + 1);
    return PlaneLayout{2, 1, 2 * pixels, pixels};
  }
  HF_HD_INLINE bool isInterleaved() const { return pairStride == kFeaturePlaneCount; }
  /// Element of plane `plane` at integral pixel `pixel`.
  HF_HD_INLINE std::int64_t index(int plane, std::int64_t pixel) const {
    return plane < kColourPlane0 ? pixel * pairStride + plane
                                 : colourBase + (plane - kColourPlane0) * colourPlaneStride + pixel * colourStride;
  }
};

/// Plain, pointer-based view of one image's feature planes; the pointers are in the
/// memory of the backend that reads them (host for the CPU, device for CUDA).
struct FeatureImagesView {
  const std::uint32_t* planes = nullptr;  ///< [(height+1) · (width+1) · kFeaturePlaneCount] integral images
  const float* depth = nullptr;           ///< [height, width] metres, 0 = no depth (after filling, if any)
  int width = 0;
  int height = 0;
  float colourScale = 1.0f;  ///< colour plane units → channel units (1 for RGB, 1/16 for CIELab)
  PlaneLayout layout;        ///< where each plane's elements are
  /// Optional (the GPU's): [3, height, width] the colour planes' per-pixel values (RGB
  /// 0..255, or CIELab's round(16·L*), round(16·a*), round(16·b*): |v| < 2^11). With
  /// them a 1×1 region reads one value (a 1×1 depth region reads `depth`) instead of 4
  /// integral corners: the same sum, from a quarter of the loads.
  const std::int16_t* pixelColour = nullptr;

  /// I(x, y, plane) for x in [0, width], y in [0, height].
  HF_HD_INLINE std::uint32_t integral(int plane, int x, int y) const {
    return planes[layout.index(plane, std::int64_t(y) * (width + 1) + x)];
  }
  /// I(x, y) of the depth plane (sum) and of the valid-count plane (count), in one
  /// 8-byte load where the layout keeps the pair aligned (planar, on the GPU).
  HF_HD_INLINE void depthPair(int x, int y, std::uint32_t& sum, std::uint32_t& count) const {
    const std::int64_t e = (std::int64_t(y) * (width + 1) + x) * layout.pairStride;
#ifdef __CUDA_ARCH__
    if (layout.pairStride == 2) {
      const uint2 v = *reinterpret_cast<const uint2*>(planes + e);
      sum = v.x;
      count = v.y;
      return;
    }
#endif
    sum = planes[e + kDepthPlane];
    count = planes[e + kValidPlane];
  }
  /// Depth (metres) of pixel (x, y); 0 = none. No bounds check.
  HF_HD_INLINE float depthAt(int x, int y) const { return depth[std::int64_t(y) * width + x]; }
  /// Colour plane `channel`'s value at pixel (x, y); needs pixelColour.
  HF_HD_INLINE std::int32_t colourAt(int channel, int x, int y) const {
    return pixelColour[(std::int64_t(channel) * height + y) * width + x];
  }
};

/// The NaN that marks an undefined response.
HF_HD_INLINE float invalidResponse() { return std::numeric_limits<float>::quiet_NaN(); }

/// Integer millimetres of a depth in metres (0 for none or negative): the depth plane's
/// per-pixel value.
HF_HD_INLINE std::uint32_t depthMillimetres(float metres) {
  return metres > 0.0f ? std::uint32_t(floorf(exact::add(exact::mul(metres, 1000.0f), 0.5f))) : 0u;
}

/// Pixel offset of a pixel·metre offset for 1/depth `inverseDepth` (1/metres): truncated towards zero.
HF_HD_INLINE int scaleByDepth(int pixelMetres, float inverseDepth) {
  return int(exact::mul(float(pixelMetres), inverseDepth));
}

/// The rectangle [x0, x1) × [y0, y1) of a region centred at (cx, cy) with pixel
/// half-extents (hx, hy), clipped to the image; false when nothing is left.
HF_HD_INLINE bool clippedRegion(int cx, int cy, int hx, int hy, int width, int height, int& x0, int& y0,
                                int& x1, int& y1) {
  x0 = cx - hx;
  y0 = cy - hy;
  x1 = cx + hx + 1;
  y1 = cy + hy + 1;
  x0 = x0 < 0 ? 0 : x0;
  y0 = y0 < 0 ? 0 : y0;
  x1 = x1 > width ? width : x1;
  y1 = y1 > height ? height : y1;
  return x0 < x1 && y0 < y1;
}

/// Sum of plane `plane` over [x0, x1) × [y0, y1), modulo 2^32 (d − c − b + a).
HF_HD_INLINE std::uint32_t regionSum(const FeatureImagesView& images, int plane, int x0, int y0, int x1, int y1) {
  return images.integral(plane, x1, y1) - images.integral(plane, x1, y0) - images.integral(plane, x0, y1) +
         images.integral(plane, x0, y0);
}

/// Mean depth (millimetres) of the valid pixels of a region, NaN when it has none.
HF_HD_INLINE float regionMeanDepthMm(const FeatureImagesView& images, int x0, int y0, int x1, int y1) {
  std::uint32_t sa, ca, sb, cb, sc, cc, sd, cd;
  images.depthPair(x0, y0, sa, ca);
  images.depthPair(x1, y0, sb, cb);
  images.depthPair(x0, y1, sc, cc);
  images.depthPair(x1, y1, sd, cd);
  const std::uint32_t count = cd - cb - cc + ca;
  if (count == 0) return invalidResponse();
  return exact::div(float(sd - sb - sc + sa), float(count));
}

/// regionMeanDepthMm of the 1×1 region at (x, y), from the query depth itself.
HF_HD_INLINE float pixelDepthMm(const FeatureImagesView& images, int x, int y) {
  const std::uint32_t mm = depthMillimetres(images.depthAt(x, y));
  return mm == 0 ? invalidResponse() : exact::div(float(mm), 1.0f);
}

/// Mean of colour plane `channel` over a region (plane units).
HF_HD_INLINE float regionMeanColour(const FeatureImagesView& images, int channel, int x0, int y0, int x1, int y1) {
  const std::int32_t sum = std::int32_t(regionSum(images, kColourPlane0 + channel, x0, y0, x1, y1));
  return exact::div(float(sum), float((x1 - x0) * (y1 - y0)));
}

/// θ(q) from the feature's offsets and half-extents in pixels, already divided by the
/// depth (scaleByDepth of each field): the part of featureResponse after the scaling, for
/// callers that scale many features at one pixel through a table of scaleByDepth values.
HF_HD_INLINE float featureResponsePixels(const FeatureImagesView& images, const Feature& feature, int x, int y,
                                         int o1x, int o1y, int r1x, int r1y, int o2x, int o2y, int r2x, int r2y) {
  int ax0, ay0, ax1, ay1, bx0, by0, bx1, by1;
  const bool a = clippedRegion(x + o1x, y + o1y, r1x, r1y, images.width, images.height, ax0, ay0, ax1, ay1);
  const bool b = clippedRegion(x + o2x, y + o2y, r2x, r2y, images.width, images.height, bx0, by0, bx1, by1);
  if (!a || !b) return invalidResponse();
  // A 1×1 region (both half-extents 0 after the scaling) from its pixel's value where
  // the view has them: sum / 1 over the same integers, so the same bits.
  const bool pixels = images.pixelColour != nullptr;
  const bool pixelA = pixels && (r1x | r1y) == 0, pixelB = pixels && (r2x | r2y) == 0;
  if (feature.type == FeatureType::Depth) {
    const float meanA = pixelA ? pixelDepthMm(images, ax0, ay0) : regionMeanDepthMm(images, ax0, ay0, ax1, ay1);
    const float meanB = pixelB ? pixelDepthMm(images, bx0, by0) : regionMeanDepthMm(images, bx0, by0, bx1, by1);
    return exact::mul(exact::sub(meanA, meanB), 0.001f);
  }
  const float meanA = pixelA ? exact::div(float(images.colourAt(feature.channel1, ax0, ay0)), 1.0f)
                             : regionMeanColour(images, feature.channel1, ax0, ay0, ax1, ay1);
  const float meanB = pixelB ? exact::div(float(images.colourAt(feature.channel2, bx0, by0)), 1.0f)
                             : regionMeanColour(images, feature.channel2, bx0, by0, bx1, by1);
  return exact::mul(exact::sub(meanA, meanB), images.colourScale);
}

/// θ(q) as featureResponse, given inv = exact::div(1, depth) (computed once per query
/// pixel by callers that evaluate many features there; the same arithmetic, so the same bits).
HF_HD_INLINE float featureResponseInverseDepth(const FeatureImagesView& images, const Feature& feature, int x, int y,
                                               float inv) {
  return featureResponsePixels(images, feature, x, y, scaleByDepth(feature.offset1x, inv),
                               scaleByDepth(feature.offset1y, inv), scaleByDepth(feature.region1x, inv),
                               scaleByDepth(feature.region1y, inv), scaleByDepth(feature.offset2x, inv),
                               scaleByDepth(feature.offset2y, inv), scaleByDepth(feature.region2x, inv),
                               scaleByDepth(feature.region2y, inv));
}

/// θ(q) of `feature` at pixel (x, y) whose depth is `depth` metres (> 0): metres for
/// depth features, channel units for colour features; NaN when undefined (see above).
HF_HD_INLINE float featureResponse(const FeatureImagesView& images, const Feature& feature, int x, int y,
                                   float depth) {
  return featureResponseInverseDepth(images, feature, x, y, exact::div(1.0f, depth));
}

/// The split test: true → left child. NaN responses go right.
HF_HD_INLINE bool goesLeft(float response, float threshold) { return response <= threshold; }

}  // namespace hf::forest
