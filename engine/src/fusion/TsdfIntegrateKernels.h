#pragma once
// Per-column maths of TSDF integration, shared by the CPU and CUDA backends. One call
// walks the z column of voxel (x, y): voxel centres move linearly in the camera frame
// along the column, so the stretch that lies in front of the camera, inside the image
// and within the depth range is found first (six linear inequalities) and only it is
// visited. Each visited voxel projects to its nearest pixel; with depth d there and
// camera depth z, sdf = d - z; voxels with sdf >= -truncation get the weighted running
// average of min(1, sdf / truncation), weights capped at maxWeight; voxels within the
// truncation band also average the pixel's colour.

#include <cmath>
#include <cstdint>

#include "fusion/VolumeTypes.h"
#include "hf/core/HostDevice.h"
#include "hf/core/PixelTypes.h"

namespace hf::fusion::detail {

struct IntegrateParams {
  VolumeParams volume;
  Rigid3f cameraFromVolume;  ///< T_camera_volume (metres)
  float fx, fy, cx, cy;
  int width, height;
  float minDepth, maxDepth;  ///< metres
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

/// The running average of one voxel with a new observation f in [-1, 1] of weight 1.
HF_HD_INLINE TsdfVoxel updateVoxel(TsdfVoxel v, float f, float maxWeight) {
  const float w = float(v.weight);
  const float t = (float(v.tsdf) * (1.0f / kTsdfScale) * w + f) / (w + 1.0f);
  TsdfVoxel out;
  out.tsdf = std::int16_t(floorf(fminf(fmaxf(t, -1.0f), 1.0f) * kTsdfScale + 0.5f));
  out.weight = std::uint16_t(fminf(w + 1.0f, maxWeight));
  return out;
}

HF_HD_INLINE ColorVoxel updateColor(ColorVoxel v, Rgb8 c, float maxWeight) {
  const float w = float(v.weight), inv = 1.0f / (w + 1.0f);
  ColorVoxel out;
  out.r = std::uint8_t(floorf((float(v.r) * w + float(c.r)) * inv + 0.5f));
  out.g = std::uint8_t(floorf((float(v.g) * w + float(c.g)) * inv + 0.5f));
  out.b = std::uint8_t(floorf((float(v.b) * w + float(c.b)) * inv + 0.5f));
  out.weight = std::uint8_t(fminf(w + 1.0f, fminf(maxWeight, 255.0f)));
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
  const float zNear = fmaxf(p.minDepth - trunc, 0.01f), zFar = p.maxDepth + trunc;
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
    tsdf[index] = updateVoxel(tsdf[index], fminf(1.0f, sdf * invTrunc), vol.maxWeight);
    if (colors && color && sdf < trunc) colors[index] = updateColor(colors[index], color[pixel], vol.maxWeight);
  }
}

}  // namespace hf::fusion::detail
