#pragma once
// Per-column maths of TSDF integration, shared by the CPU and CUDA backends. One call
// walks the z column of voxel (x, y): voxel centres move linearly in the camera frame
// along the column, so the stretch that lies in front of the camera, inside the image
// and within the depth range is found first (six linear inequalities) and only it is
// visited. Each visited voxel projects to its nearest pixel; with depth d there and
// camera depth z, sdf = d - z; voxels with sdf >= -truncation get the weighted running
// average of min(1, sdf / truncation), the pixel weighing observationWeight (more when
// near), weights capped at maxWeight; voxels within the
// truncation band also average the pixel's colour.

#include <cmath>
#include <cstdint>

#include "fusion/VolumeTypes.h"
#include "fusion/KernelMath.h"
#include "hf/core/HostDevice.h"
#include "hf/core/PixelTypes.h"

namespace hf::fusion::detail {

struct IntegrateParams {
  VolumeParams volume;
  Rigid3f cameraFromVolume;  ///< T_camera_volume (metres)
  float fx, fy, cx, cy;
  int width, height;
  float minDepth, maxDepth;  ///< metres
  /// Brick flags to mark (VolumeParams::brickIndex), or null: every brick within one
  /// voxel of a voxel below +1 gets 1, so an unmarked brick holds no surface.
  std::uint8_t* bricks = nullptr;
  /// Metres: a pixel of depth d < nearWeightDepth adds round((nearWeightDepth / d)^2)
  /// to a voxel's weight, others 1 (observationWeight); 0: every pixel adds 1.
  float nearWeightDepth = 0.0f;
};

/// Narrows [lo, hi] to the k with a + b k >= 0 (widened by one step for rounding;
/// the loop checks each voxel exactly).
HF_HD_INLINE void clipLinear(float a, float b, int& lo, int& hi) {
  if (fabsf(b) < 1e-12f) {
    if (a < 0.0f) hi = lo - 1;
    return;
  }
  const float k = -a / b;
  if (b > 0.0f) {
    const float kl = floorf(k) - 1.0f;
    if (kl > float(lo)) lo = kl > float(hi) ? hi + 1 : int(kl);
  } else {
    const float kh = ceilf(k) + 1.0f;
    if (kh < float(hi)) hi = kh < float(lo) ? lo - 1 : int(kh);
  }
}

/// The running average of one voxel with a new observation f in [-1, 1] of weight wn
/// (a whole number >= 1).
HF_HD_INLINE TsdfVoxel updateVoxel(TsdfVoxel v, float f, float maxWeight, float wn = 1.0f) {
  const float w = float(v.weight);
  const float t = (float(v.tsdf) * (1.0f / kTsdfScale) * w + f * wn) / (w + wn);
  TsdfVoxel out;
  out.tsdf = std::int16_t(floorf(minf(maxf(t, -1.0f), 1.0f) * kTsdfScale + 0.5f));
  out.weight = std::uint16_t(minf(w + wn, maxWeight));
  return out;
}

/// Marks every brick that holds voxel (x, y, z) or one of its neighbours (at most 8),
/// so that the cells around a surface never reach into an unmarked brick. Threads that
/// mark the same brick all write 1 (a relaxed atomic store on the host, where
/// neighbouring columns run on other threads).
HF_HD_INLINE void markBricks(const VolumeParams& vol, std::uint8_t* bricks, int x, int y, int z) {
  const int last = vol.n - 1;
  const int x0 = (x > 0 ? x - 1 : 0) >> kBrickShift, x1 = (x < last ? x + 1 : last) >> kBrickShift;
  const int y0 = (y > 0 ? y - 1 : 0) >> kBrickShift, y1 = (y < last ? y + 1 : last) >> kBrickShift;
  const int z0 = (z > 0 ? z - 1 : 0) >> kBrickShift, z1 = (z < last ? z + 1 : last) >> kBrickShift;
  for (int bz = z0; bz <= z1; ++bz)
    for (int by = y0; by <= y1; ++by)
      for (int bx = x0; bx <= x1; ++bx) {
        std::uint8_t& flag = bricks[vol.brickIndex(bx, by, bz)];
#ifdef __CUDA_ARCH__
        if (!flag) flag = 1;
#else
        if (!__atomic_load_n(&flag, __ATOMIC_RELAXED)) __atomic_store_n(&flag, std::uint8_t(1), __ATOMIC_RELAXED);
#endif
      }
}

/// The weight a pixel of depth d (metres) adds: round((nearDepth / d)^2), at least 1
/// (1 when nearDepth is 0). Kinect depth noise grows with d^2, so near views of a
/// surface should outweigh far ones; whole numbers keep the weights exact counts.
HF_HD_INLINE float observationWeight(float nearDepth, float d) {
  const float r = nearDepth / d;
  return maxf(1.0f, floorf(r * r + 0.5f));
}

HF_HD_INLINE ColorVoxel updateColor(ColorVoxel v, Rgb8 c, float maxWeight) {
  const float w = float(v.weight), inv = 1.0f / (w + 1.0f);
  ColorVoxel out;
  out.r = std::uint8_t(floorf((float(v.r) * w + float(c.r)) * inv + 0.5f));
  out.g = std::uint8_t(floorf((float(v.g) * w + float(c.g)) * inv + 0.5f));
  out.b = std::uint8_t(floorf((float(v.b) * w + float(c.b)) * inv + 0.5f));
  out.weight = std::uint8_t(minf(w + 1.0f, minf(maxWeight, 255.0f)));
  return out;
}

/// Integrates one depth frame (and colour, when both pointers are set) into the z
/// column of voxel (x, y).
HF_HD_INLINE void integrateColumn(int x, int y, const IntegrateParams& p,
                                  const float* depth,   // [height, width] metres, 0 = none
                                  const Rgb8* color,    // [height, width] or null
                                  TsdfVoxel* tsdf,      // [n, n, n]
                                  ColorVoxel* colors) { // [n, n, n] or null
  const VolumeParams& vol = p.volume;
  const Rigid3f& T = p.cameraFromVolume;
  const float s = vol.voxelSize, trunc = vol.truncation;
  float bx, by, bz;
  T.apply((float(x) + 0.5f) * s, (float(y) + 0.5f) * s, 0.5f * s, bx, by, bz);
  const float sx = T.r[2] * s, sy = T.r[5] * s, sz = T.r[8] * s;  // camera-frame step per voxel in z

  int lo = 0, hi = vol.n - 1;
  const float zNear = maxf(p.minDepth - trunc, 0.01f), zFar = p.maxDepth + trunc;
  clipLinear(bz - zNear, sz, lo, hi);
  clipLinear(zFar - bz, -sz, lo, hi);
  clipLinear(p.fx * bx + (p.cx + 0.5f) * bz, p.fx * sx + (p.cx + 0.5f) * sz, lo, hi);
  clipLinear((float(p.width) - 0.5f - p.cx) * bz - p.fx * bx, (float(p.width) - 0.5f - p.cx) * sz - p.fx * sx, lo, hi);
  clipLinear(p.fy * by + (p.cy + 0.5f) * bz, p.fy * sy + (p.cy + 0.5f) * sz, lo, hi);
  clipLinear((float(p.height) - 0.5f - p.cy) * bz - p.fy * by, (float(p.height) - 0.5f - p.cy) * sz - p.fy * sy, lo, hi);
  if (lo < 0) lo = 0;
  if (hi > vol.n - 1) hi = vol.n - 1;

  const float invTrunc = 1.0f / trunc;
  const std::int64_t slice = std::int64_t(vol.n) * vol.n;
  std::int64_t index = vol.index(x, y, lo);
  for (int k = lo; k <= hi; ++k, index += slice) {
    const float pz = bz + float(k) * sz;
    if (pz < zNear || pz > zFar) continue;
    const float px = bx + float(k) * sx, py = by + float(k) * sy;
    const float invZ = 1.0f / pz;
    const int u = int(floorf(p.fx * px * invZ + p.cx + 0.5f));
    const int v = int(floorf(p.fy * py * invZ + p.cy + 0.5f));
    if (u < 0 || v < 0 || u >= p.width || v >= p.height) continue;
    const int pixel = v * p.width + u;
    const float d = depth[pixel];
    if (d <= 0.0f) continue;
    const float sdf = d - pz;
    if (sdf < -trunc) continue;
    const TsdfVoxel updated =
        updateVoxel(tsdf[index], minf(1.0f, sdf * invTrunc), vol.maxWeight, observationWeight(p.nearWeightDepth, d));
    tsdf[index] = updated;
    if (p.bricks && updated.tsdf < std::int16_t(32767)) markBricks(vol, p.bricks, x, y, k);
    if (colors && color && sdf < trunc) colors[index] = updateColor(colors[index], color[pixel], vol.maxWeight);
  }
}

}  // namespace hf::fusion::detail
