#pragma once
// The per-pixel maths of the object mask (thesis §3.5, Listing 3.2), compiled once for
// the CPU (MaskCPU.cpp) and once for CUDA (MaskCUDA.cu).
//
// Two passes over chunks of pixels. Pass one (maskChunk): every pixel's ray (camera
// frame (xn, yn, 1), so a ray parameter t is camera z) is clipped against each box (slab
// test in the object frame) and its model hit (the raycast surface point) tested
// against the box's six faces (half-space tests), as are its live point's where asked.
// With the live-depth checks (MaskParams::liveSupportRadius, liveBehindMargin) the
// sensor's own depth vetoes the model where the two disagree: a model hit with the live
// surface well behind it is not the object (the model is wider than the object, or the
// pose is off), and a model hit where the frame has no depth needs a live point of the
// same box next to it (the TSDF widens silhouettes into the projector's shadow and into
// out-of-range background, where no measurement ever carved it; docs/annotate.md).
// Pass two (gapChunk): a pixel with no evidence at all (no model hit and no live depth;
// with gapsOverModel, no live depth and no model hit in front of the box) takes the id of
// a box its ray passes through when at least gapNeighbours of its 8 neighbours carry it
// after pass one: the sensor drops depth at silhouettes and the fused surface is eroded
// there by about a pixel (docs/annotate.md, "Masks"). Per box
// and chunk three integers are counted: pixels labelled with the box (pass two),
// pixels whose ray passes through the box (its silhouette inside the image), and of
// those the pixels where a surface lies in front of the box (occluded) (pass one).

#include <cmath>
#include <cstdint>

#include "hf/core/HostDevice.h"
#include "hf/core/Intrinsics.h"
#include "hf/core/Pose.h"
#include "hf/fusion/Float3.h"

namespace hf::annotate::detail {

/// One box as the kernel sees it.
struct MaskBox {
  Rigid3f objectFromCamera;  ///< T_object_camera of this frame
  float halfX = 0, halfY = 0;  ///< half edge lengths, metres
  float height = 0;          ///< edge length along the object's z (the box spans z in [0, height])
  float floorMargin = 0;     ///< hits below this height (metres) are the supporting surface, not the object
  int u0 = 0, v0 = 0, u1 = -1, v1 = -1;  ///< pixel rectangle (inclusive) holding the box's projection
  std::uint16_t id = 0;
};

struct MaskParams {
  Intrinsics intrinsics;
  Rigid3f cameraFromWorld;  ///< T_camera_world of this frame
  float depthTolerance = 0;   ///< metres; > 0: a live depth must agree with the model hit
  float occlusionMargin = 0;  ///< metres: a surface this far in front of a box's entry hides it
  bool fillFromLiveDepth = false;  ///< pixels without a model hit use the live depth's point
  bool labelLivePoints = false;    ///< a live point inside a box labels its pixel too
  bool fillGaps = false;           ///< pass two labels pixels without evidence from their neighbours
  int gapNeighbours = 3;  ///< labelled neighbours (of 8) that fill a gap (MaskOptions::gapNeighbours)
  /// Pixels (Chebyshev radius; 0: off): a model hit where the frame has no depth labels the
  /// pixel only when a live point within this radius lies inside the same box.
  int liveSupportRadius = 0;
  /// +1: the depth projector lies along the camera's +x axis, so its shadow falls left of
  /// objects, and a pixel without depth whose only live points of the box lie to its right
  /// is taken for shadow (those do not support it); -1 mirrored; 0: every side supports.
  int projectorSide = 0;
  /// Metres (0: off): a model hit with the live depth more than this behind it is not
  /// tested (the live point still is, with labelLivePoints).
  float liveBehindMargin = 0;
  /// Pass two also fills pixels without live depth whose model hit was not taken (outside
  /// the box, or vetoed), unless that hit lies in front of the box (an occluder).
  bool gapsOverModel = false;
  int boxCount = 0;
  std::int64_t pixelCount = 0;
};

inline constexpr int kMaskCounters = 3;
inline constexpr int kCountMask = 0;        ///< pixels labelled with the box
inline constexpr int kCountSilhouette = 1;  ///< pixels whose ray passes through the box
inline constexpr int kCountOccluded = 2;    ///< silhouette pixels hidden by a surface in front of the box
inline constexpr std::int64_t kMaskChunk = 64;  ///< pixels per counting chunk

HF_HD_INLINE std::int64_t maskChunkCount(std::int64_t pixels) { return (pixels + kMaskChunk - 1) / kMaskChunk; }

/// The interval [tIn, tOut] of camera-frame ray parameters (camera z) inside the box,
/// for the ray from `o` along `d` (both in the object frame); false when it misses.
HF_HD_INLINE bool rayBoxInterval(const MaskBox& box, const float o[3], const float d[3], float& tIn, float& tOut) {
  const float lo[3] = {-box.halfX, -box.halfY, 0.0f};
  const float hi[3] = {box.halfX, box.halfY, box.height};
  tIn = -3.0e38f;
  tOut = 3.0e38f;
  for (int k = 0; k < 3; ++k) {
    if (fabsf(d[k]) < 1e-12f) {
      if (o[k] < lo[k] || o[k] > hi[k]) return false;
      continue;
    }
    const float inv = 1.0f / d[k];
    float t1 = (lo[k] - o[k]) * inv, t2 = (hi[k] - o[k]) * inv;
    if (t1 > t2) {
      const float s = t1;
      t1 = t2;
      t2 = s;
    }
    tIn = t1 > tIn ? t1 : tIn;
    tOut = t2 < tOut ? t2 : tOut;
  }
  return tOut > (tIn > 0.0f ? tIn : 0.0f);
}

/// The six half-space tests of Listing 3.2 on an object-frame point, with the bottom
/// face raised by the floor margin.
HF_HD_INLINE bool insideBox(const MaskBox& box, float x, float y, float z) {
  return x >= -box.halfX && x <= box.halfX && y >= -box.halfY && y <= box.halfY && z >= box.floorMargin &&
         z <= box.height;
}

/// True when the live depth `z` (metres) is a measurement (0 = none).
HF_HD_INLINE bool liveDepthSeen(float z) { return z > 0.0f && z < 1.0e30f; }

/// Whether the ray of normalised image point (xn, yn) passes through the box, and where.
HF_HD_INLINE bool rayThroughBox(const MaskBox& box, float xn, float yn, float& tIn, float& tOut) {
  const float o[3] = {box.objectFromCamera.t[0], box.objectFromCamera.t[1], box.objectFromCamera.t[2]};
  float d[3];
  box.objectFromCamera.rotate(xn, yn, 1.0f, d[0], d[1], d[2]);
  return rayBoxInterval(box, o, d, tIn, tOut);
}

/// The model's surface seen by pixel i, in the camera frame, from whichever map is given:
/// the world-frame vertex map, or the model depth (camera z, its point on the pixel's ray).
HF_HD_INLINE bool modelHit(const MaskParams& p,
                           const fusion::Float3* vertices,  // [H, W] world frame, x = NaN: no hit; or null
                           const float* modelDepth,         // [H, W] metres, 0 = no hit; or null
                           std::int64_t i, float xn, float yn, float& hx, float& hy, float& hz) {
  if (modelDepth) {
    const float z = modelDepth[i];
    if (!(z > 0.0f && z < 1.0e30f)) return false;
    hx = xn * z, hy = yn * z, hz = z;
    return true;
  }
  const fusion::Float3 vertex = vertices[i];
  if (!vertex.valid()) return false;
  p.cameraFromWorld.apply(vertex.x, vertex.y, vertex.z, hx, hy, hz);
  return true;
}

HF_HD_INLINE bool inBoxRectangle(const MaskBox& box, int u, int v) {
  return u >= box.u0 && u <= box.u1 && v >= box.v0 && v <= box.v1;
}

/// Whether a live point within `radius` pixels of (u, v) (the pixel itself excluded, and
/// the columns on the projector's side, see MaskParams::projectorSide) lies inside the
/// box: the sensor saw the object next to a pixel it has no depth for.
HF_HD_INLINE bool liveSupport(const MaskParams& p, const MaskBox& box, const float* liveDepth, int u, int v,
                              int radius) {
  const int width = p.intrinsics.width, height = p.intrinsics.height;
  for (int dv = -radius; dv <= radius; ++dv)
    for (int du = -radius; du <= radius; ++du) {
      const int nu = u + du, nv = v + dv;
      if ((du == 0 && dv == 0) || du * p.projectorSide > 0 || nu < 0 || nv < 0 || nu >= width || nv >= height)
        continue;
      const float z = liveDepth[std::int64_t(nv) * width + nu];
      if (!liveDepthSeen(z)) continue;
      const float xn = (float(nu) - p.intrinsics.cx) / p.intrinsics.fx;
      const float yn = (float(nv) - p.intrinsics.cy) / p.intrinsics.fy;
      float lx = 0, ly = 0, lz = 0;
      box.objectFromCamera.apply(xn * z, yn * z, z, lx, ly, lz);
      if (insideBox(box, lx, ly, lz)) return true;
    }
  return false;
}

/// Pass one: labels the pixels of one chunk from their own evidence into `labels` and
/// counts each box's silhouette and occluded pixels into `counts` (mask counts: 0).
HF_HD_INLINE void maskChunk(std::int64_t chunk, const MaskParams& p,
                            const MaskBox* boxes,              // [boxCount]
                            const fusion::Float3* vertices,    // [H, W] world frame, x = NaN: no hit; or null
                            const float* modelDepth,           // [H, W] metres, 0 = no hit; or null (one of the two)
                            const float* liveDepth,            // [H, W] metres, 0 = none; may be null
                            std::uint16_t* labels,             // [H, W] out: box id, 0 = background
                            std::int32_t* counts) {            // [chunks, boxCount, kMaskCounters] out
  std::int32_t* chunkCounts = counts + chunk * p.boxCount * kMaskCounters;
  for (int b = 0; b < p.boxCount * kMaskCounters; ++b) chunkCounts[b] = 0;
  const std::int64_t begin = chunk * kMaskChunk;
  const std::int64_t end = begin + kMaskChunk < p.pixelCount ? begin + kMaskChunk : p.pixelCount;
  const int width = p.intrinsics.width;
  for (std::int64_t i = begin; i < end; ++i) {
    const int u = int(i % width), v = int(i / width);
    const float xn = (float(u) - p.intrinsics.cx) / p.intrinsics.fx;
    const float yn = (float(v) - p.intrinsics.cy) / p.intrinsics.fy;
    const float live = liveDepth ? liveDepth[i] : 0.0f;
    const bool liveSeen = liveDepthSeen(live);
    float hx = 0, hy = 0, hz = 0;
    bool hit = modelHit(p, vertices, modelDepth, i, xn, yn, hx, hy, hz);
    // The live-depth checks on the model's hit (see the top of this file); a pixel
    // without depth is checked only when the frame has depth at all.
    const bool modelSurface = hit;
    const bool liveBehind = modelSurface && liveSeen && p.liveBehindMargin > 0.0f && live > hz + p.liveBehindMargin;
    const bool needSupport = modelSurface && !liveSeen && liveDepth && p.liveSupportRadius > 0;
    if (!hit && p.fillFromLiveDepth && liveSeen) {  // no model surface: the live point stands in
      hit = true;
      hx = xn * live, hy = yn * live, hz = live;
    }
    const bool liveValid = p.depthTolerance > 0.0f && liveSeen;
    // The nearest surface seen along the ray: the model, and the live depth when it is checked.
    float nearest = hit ? hz : 3.0e38f;
    if (liveValid && live < nearest) nearest = live;
    const bool agrees = !liveValid || (hit && fabsf(live - hz) <= p.depthTolerance);
    std::uint16_t label = 0;
    for (int b = 0; b < p.boxCount; ++b) {
      const MaskBox& box = boxes[b];
      if (!inBoxRectangle(box, u, v)) continue;
      float tIn = 0, tOut = 0;
      if (!rayThroughBox(box, xn, yn, tIn, tOut)) continue;
      std::int32_t* c = chunkCounts + b * kMaskCounters;
      ++c[kCountSilhouette];
      const float entry = tIn > 0.0f ? tIn : 0.0f;
      if (nearest < entry - p.occlusionMargin) {
        ++c[kCountOccluded];
        continue;
      }
      if (label != 0) continue;
      float lx = 0, ly = 0, lz = 0;
      bool inside = false;
      if (hit && agrees && !liveBehind) {
        box.objectFromCamera.apply(hx, hy, hz, lx, ly, lz);
        inside = insideBox(box, lx, ly, lz);
        if (inside && needSupport) inside = liveSupport(p, box, liveDepth, u, v, p.liveSupportRadius);
      }
      if (!inside && p.labelLivePoints && liveSeen) {  // the live point, where the model lost a thin part
        box.objectFromCamera.apply(xn * live, yn * live, live, lx, ly, lz);
        inside = insideBox(box, lx, ly, lz);
      }
      if (inside) label = box.id;
    }
    labels[i] = label;
  }
}

/// Pass two: the final mask of one chunk from pass one's `labels` (gaps without evidence
/// filled from their neighbours when asked), and each box's mask pixels into `counts`.
HF_HD_INLINE void gapChunk(std::int64_t chunk, const MaskParams& p,
                           const MaskBox* boxes,            // [boxCount]
                           const fusion::Float3* vertices,  // [H, W] world frame, x = NaN: no hit; or null
                           const float* modelDepth,         // [H, W] metres, 0 = no hit; or null
                           const float* liveDepth,          // [H, W] metres, 0 = none; may be null
                           const std::uint16_t* labels,     // [H, W] pass one's labels
                           std::uint16_t* mask,             // [H, W] out: box id, 0 = background
                           std::int32_t* counts) {          // [chunks, boxCount, kMaskCounters] in/out
  std::int32_t* chunkCounts = counts + chunk * p.boxCount * kMaskCounters;
  const std::int64_t begin = chunk * kMaskChunk;
  const std::int64_t end = begin + kMaskChunk < p.pixelCount ? begin + kMaskChunk : p.pixelCount;
  const int width = p.intrinsics.width, height = p.intrinsics.height;
  for (std::int64_t i = begin; i < end; ++i) {
    std::uint16_t label = labels[i];
    const int u = int(i % width), v = int(i / width);
    const float xn = (float(u) - p.intrinsics.cx) / p.intrinsics.fx;
    const float yn = (float(v) - p.intrinsics.cy) / p.intrinsics.fy;
    float hx = 0, hy = 0, hz = 0;
    const bool hit = label == 0 && p.fillGaps && modelHit(p, vertices, modelDepth, i, xn, yn, hx, hy, hz);
    // Without a live depth image a model hit stays evidence (nothing could veto it).
    if (label == 0 && p.fillGaps && !(liveDepth && liveDepthSeen(liveDepth[i])) &&
        (!hit || (p.gapsOverModel && liveDepth))) {
      for (int b = 0; b < p.boxCount && label == 0; ++b) {  // the first box in list order wins
        const MaskBox& box = boxes[b];
        if (!inBoxRectangle(box, u, v)) continue;
        int same = 0;
        for (int dv = -1; dv <= 1; ++dv)
          for (int du = -1; du <= 1; ++du) {
            const int nu = u + du, nv = v + dv;
            if ((du != 0 || dv != 0) && nu >= 0 && nv >= 0 && nu < width && nv < height &&
                labels[std::int64_t(nv) * width + nu] == box.id)
              ++same;
          }
        float tIn = 0, tOut = 0;
        if (same < p.gapNeighbours || !rayThroughBox(box, xn, yn, tIn, tOut)) continue;
        if (hit && hz < (tIn > 0.0f ? tIn : 0.0f) - p.occlusionMargin) continue;  // an occluder's surface
        label = box.id;
      }
    }
    mask[i] = label;
    if (label != 0)
      for (int b = 0; b < p.boxCount; ++b)
        if (boxes[b].id == label) {
          ++chunkCounts[b * kMaskCounters + kCountMask];
          break;
        }
  }
}

/// Sums counter `k` (box * kMaskCounters + counter) over all chunks, in chunk order.
HF_HD_INLINE std::int64_t sumMaskCounter(int k, std::int64_t chunks, int boxCount,
                                         const std::int32_t* counts) {  // [chunks, boxCount, kMaskCounters]
  std::int64_t total = 0;
  for (std::int64_t c = 0; c < chunks; ++c) total += counts[c * boxCount * kMaskCounters + k];
  return total;
}

}  // namespace hf::annotate::detail
