#pragma once
// Per-pixel maths of raycasting the TSDF, shared by the CPU and CUDA backends, and the
// trilinear TSDF lookups that mesh extraction also uses. Grid coordinates g put voxel
// centres at integers (g = p / voxelSize - 0.5, p in the volume frame, metres).
//
// A ray starts where it enters the volume (or, with a depth hint, searches from two
// truncation distances before to two after the hinted depth, falling back to the entry
// when that finds nothing), strides through unknown and free space by the nearest voxel's value (at
// most 0.8 truncation), walks the truncation band with
// trilinear samples (from the observed voxels of each cell, interpolateObserved), and
// stops at the first + to - zero crossing, refined linearly.
// A - to + crossing (a back face) or leaving the volume is no hit. The normal is the
// normalised central-difference gradient of the trilinear TSDF (tsdfGradient), or
// next to unobserved voxels the gradient of the hit's cell (trilinearTsdfGradient).

#include <cmath>
#include <cstdint>

#include "fusion/VolumeTypes.h"
#include "fusion/KernelMath.h"
#include "hf/core/HostDevice.h"
#include "hf/core/PixelTypes.h"
#include "hf/fusion/Float3.h"

namespace hf::fusion::detail {

/// The cell of grid point g: its eight voxels' stored TSDF values (units of
/// 1 / kTsdfScale) as v[4 dz + 2 dy + dx] for the voxel at (x + dx, y + dy, z + dz),
/// (x, y, z) = floor(g), and g's position (ax, ay, az) in [0, 1)^3 within the cell.
struct TsdfCell {
  float v[8];
  float ax, ay, az;
  unsigned observed = 0;  ///< bit i: v[i]'s voxel was observed
};

/// The eight voxels of the cell whose lowest corner is `corner` into v (layout of
/// TsdfCell::v); returns the mask of those observed (bit i for v[i]; 0xff: all of them).
/// No bounds checks.
HF_HD_INLINE unsigned loadCellVoxels(const TsdfVoxel* corner, std::int64_t dy, std::int64_t dz, float v[8]) {
  const std::int64_t offsets[8] = {0, 1, dy, dy + 1, dz, dz + 1, dz + dy, dz + dy + 1};
  unsigned observed = 0;
  for (int i = 0; i < 8; ++i) {
    const TsdfVoxel voxel = corner[offsets[i]];
    observed |= voxel.weight != 0 ? 1u << i : 0u;
    v[i] = float(voxel.tsdf);
  }
  return observed;
}

/// Loads the cell of g (the one loader of both trilinear lookups); false outside
/// [0, n-1)^3 or when any of the 8 voxels was never observed.
HF_HD_INLINE bool loadTsdfCell(const TsdfVoxel* tsdf,  // [n, n, n]
                               int n, float gx, float gy, float gz, TsdfCell& cell) {
  if (!(gx >= 0.0f && gy >= 0.0f && gz >= 0.0f)) return false;
  const int x = int(gx), y = int(gy), z = int(gz);
  if (x >= n - 1 || y >= n - 1 || z >= n - 1) return false;
  cell.ax = gx - float(x);
  cell.ay = gy - float(y);
  cell.az = gz - float(z);
  cell.observed = loadCellVoxels(tsdf + (std::int64_t(z) * n + y) * n + x, n, std::int64_t(n) * n, cell.v);
  return cell.observed == 0xffu;
}

/// Trilinear interpolation of a cell's values at (ax, ay, az), in TSDF units.
HF_HD_INLINE float interpolateCell(const float v[8], float ax, float ay, float az) {
  const float c00 = v[0] + ax * (v[1] - v[0]);
  const float c10 = v[2] + ax * (v[3] - v[2]);
  const float c01 = v[4] + ax * (v[5] - v[4]);
  const float c11 = v[6] + ax * (v[7] - v[6]);
  const float c0 = c00 + ay * (c10 - c00), c1 = c01 + ay * (c11 - c01);
  return (c0 + az * (c1 - c0)) * (1.0f / kTsdfScale);
}

/// The TSDF at (ax, ay, az) from a cell's observed voxels: trilinear interpolation
/// when all are observed, else the trilinear weights renormalised over the observed
/// ones, so a surface is found up to the edge of what was seen (at image borders, next
/// to depth holes, along thin parts) instead of a voxel short of it. False when the
/// observed voxels carry less than half the weight (g lies nearer unobserved space).
HF_HD_INLINE bool interpolateObserved(const float v[8], unsigned observed, float ax, float ay, float az, float& f) {
  if (observed == 0xffu) {
    f = interpolateCell(v, ax, ay, az);
    return true;
  }
  float sum = 0.0f, weight = 0.0f;
  for (int i = 0; i < 8; ++i) {
    if (!(observed & (1u << i))) continue;
    const float w = ((i & 1) ? ax : 1.0f - ax) * ((i & 2) ? ay : 1.0f - ay) * ((i & 4) ? az : 1.0f - az);
    sum += w * v[i];
    weight += w;
  }
  if (!(weight >= 0.5f)) return false;
  f = sum / weight * (1.0f / kTsdfScale);
  return true;
}

/// The TSDF at g from the observed voxels of its cell (interpolateObserved); false
/// outside [0, n-1)^3 or where too little of the cell was observed.
HF_HD_INLINE bool observedTsdf(const TsdfVoxel* tsdf,  // [n, n, n]
                               int n, float gx, float gy, float gz, float& f) {
  TsdfCell c;
  loadTsdfCell(tsdf, n, gx, gy, gz, c);
  return c.observed != 0u && interpolateObserved(c.v, c.observed, c.ax, c.ay, c.az, f);
}

/// The TSDF at grid point g by trilinear interpolation; false as loadTsdfCell.
HF_HD_INLINE bool trilinearTsdf(const TsdfVoxel* tsdf,  // [n, n, n]
                                int n, float gx, float gy, float gz, float& f) {
  TsdfCell c;
  if (!loadTsdfCell(tsdf, n, gx, gy, gz, c)) return false;
  f = interpolateCell(c.v, c.ax, c.ay, c.az);
  return true;
}

/// The TSDF at g and its gradient there: the analytic gradient of the trilinear
/// interpolant of g's cell (exact for a planar TSDF; needs no more voxels than the
/// value), in TSDF units per voxel. False as loadTsdfCell.
HF_HD_INLINE bool trilinearTsdfGradient(const TsdfVoxel* tsdf,  // [n, n, n]
                                        int n, float gx, float gy, float gz, float& f, Float3& gradient) {
  TsdfCell c;
  if (!loadTsdfCell(tsdf, n, gx, gy, gz, c)) return false;
  const float s = 1.0f / kTsdfScale;
  const float f000 = c.v[0] * s, f100 = c.v[1] * s, f010 = c.v[2] * s, f110 = c.v[3] * s, f001 = c.v[4] * s,
              f101 = c.v[5] * s, f011 = c.v[6] * s, f111 = c.v[7] * s;
  const float ax = c.ax, ay = c.ay, az = c.az;
  const float bx = 1.0f - ax, by = 1.0f - ay, bz = 1.0f - az;
  // Differences along x, y, z, each bilinearly weighted over the other two axes.
  gradient.x = bz * (by * (f100 - f000) + ay * (f110 - f010)) + az * (by * (f101 - f001) + ay * (f111 - f011));
  gradient.y = bz * (bx * (f010 - f000) + ax * (f110 - f100)) + az * (bx * (f011 - f001) + ax * (f111 - f101));
  gradient.z = by * (bx * (f001 - f000) + ax * (f101 - f100)) + ay * (bx * (f011 - f010) + ax * (f111 - f110));
  const float c00 = bx * f000 + ax * f100, c10 = bx * f010 + ax * f110;
  const float c01 = bx * f001 + ax * f101, c11 = bx * f011 + ax * f111;
  f = bz * (by * c00 + ay * c10) + az * (by * c01 + ay * c11);
  return true;
}

/// The unit central-difference gradient of the trilinear TSDF at g (volume frame):
/// T(g + e_a) - T(g - e_a) along each axis a (samples from observed voxels,
/// interpolateObserved), normalised; invalid where a sample's cell leaves the volume or
/// holds too few observed voxels. The six samples sit at
/// g's position within their cells, so one bounds check and one base address serve all.
HF_HD_INLINE Float3 tsdfGradient(const TsdfVoxel* tsdf,  // [n, n, n]
                                 int n, float gx, float gy, float gz, int span) {
  if (!(gx >= float(span) && gy >= float(span) && gz >= float(span))) return Float3::invalid();
  const int x = int(gx), y = int(gy), z = int(gz);
  if (x > n - 2 - span || y > n - 2 - span || z > n - 2 - span) return Float3::invalid();
  const float ax = gx - float(x), ay = gy - float(y), az = gz - float(z);
  const std::int64_t dy = n, dz = std::int64_t(n) * n;
  const TsdfVoxel* corner = tsdf + (std::int64_t(z) * n + y) * n + x;
  float v[8];
  float d[3];
  const std::int64_t step[3] = {span, span * dy, span * dz};
  for (int axis = 0; axis < 3; ++axis) {
    float plus, minus;
    if (!interpolateObserved(v, loadCellVoxels(corner + step[axis], dy, dz, v), ax, ay, az, plus) ||
        !interpolateObserved(v, loadCellVoxels(corner - step[axis], dy, dz, v), ax, ay, az, minus))
      return Float3::invalid();
    d[axis] = plus - minus;
  }
  const Float3 g{d[0], d[1], d[2]};
  const float len = norm(g);
  if (!(len > 0.0f)) return Float3::invalid();
  return (1.0f / len) * g;
}

struct RaycastParams {
  VolumeParams volume;
  Rigid3f volumeFromCamera;  ///< T_volume_camera (metres)
  Rigid3f cameraFromWorld;   ///< T_camera_world, for the depth output
  float fx, fy, cx, cy;
  int width, height;
  float minDepth;    ///< metres along z: nothing nearer is hit
  float stepFactor;  ///< free-space stride as a fraction of the truncation distance
  /// Brick flags of the volume (TsdfIntegrateKernels.h, markBricks), or null: rays skip
  /// unmarked bricks in one step.
  const std::uint8_t* bricks = nullptr;
  int normalSpan = 2;  ///< normals: central differences over +-normalSpan voxels (tsdfGradient)
};

struct RayHit {
  bool hit = false;
  Float3 vertex;  ///< world frame
  Float3 normal;  ///< world frame
  float depth = 0.0f;  ///< camera z, metres
};

/// Casts the ray of pixel (u, v). hintDepth > 0 (metres, camera z) is where the surface
/// probably is: the search starts shortly before it. `carved`: the hint is the depth of
/// the frame just integrated, so the space in front of it was just observed free.
HF_HD_INLINE RayHit raycastPixel(const RaycastParams& p, const TsdfVoxel* tsdf,  // [n, n, n]
                                 int u, int v, float hintDepth, bool carved = true) {
  RayHit result;
  const VolumeParams& vol = p.volume;
  const int n = vol.n;
  const float s = vol.voxelSize, invS = 1.0f / vol.voxelSize, trunc = vol.truncation;
  // Unit ray in the camera frame, then in the volume frame.
  float rx = (float(u) - p.cx) / p.fx, ry = (float(v) - p.cy) / p.fy, rz = 1.0f;
  const float invLen = 1.0f / sqrtf(rx * rx + ry * ry + 1.0f);
  rx *= invLen;
  ry *= invLen;
  rz *= invLen;
  float dx, dy, dz;
  p.volumeFromCamera.rotate(rx, ry, rz, dx, dy, dz);
  // Origin in grid coordinates; t below is metres along the ray.
  const float ox = p.volumeFromCamera.t[0] * invS - 0.5f, oy = p.volumeFromCamera.t[1] * invS - 0.5f,
              oz = p.volumeFromCamera.t[2] * invS - 0.5f;
  const float gdx = dx * invS, gdy = dy * invS, gdz = dz * invS;  // grid units per metre
  // Slab intersection with [0, n - 1.001]^3.
  float tNear = p.minDepth / rz, tFar = 1e30f;
  const float hiBound = float(n) - 1.001f;
  const float o[3] = {ox, oy, oz}, d[3] = {gdx, gdy, gdz};
  for (int a = 0; a < 3; ++a) {
    if (fabsf(d[a]) < 1e-12f) {
      if (o[a] < 0.0f || o[a] > hiBound) return result;
      continue;
    }
    float t0 = (0.0f - o[a]) / d[a], t1 = (hiBound - o[a]) / d[a];
    if (t0 > t1) {
      const float tmp = t0;
      t0 = t1;
      t1 = tmp;
    }
    tNear = maxf(tNear, t0);
    tFar = minf(tFar, t1);
  }
  if (!(tNear < tFar)) return result;
  const float invD[3] = {d[0] != 0.0f ? 1.0f / d[0] : 0.0f, d[1] != 0.0f ? 1.0f / d[1] : 0.0f,
                         d[2] != 0.0f ? 1.0f / d[2] : 0.0f};

  const float freeStep = trunc * p.stepFactor, halfVoxel = 0.5f * s;
  const int maxSteps = 8 * n;
  bool found = false;
  float t = tNear;
  // With a hint, first search from two truncation distances before the hinted depth to
  // two after it; when that finds nothing, search from the volume's entry. After a
  // carved hint that second search can stop where the first began (beyond, the frame's
  // own surface occludes the model), and is skipped when the first started in observed
  // free space: this frame has just carved it, so there is no surface in front.
  const float tHinted = maxf(tNear, (hintDepth - 1.25f * trunc) / rz);
  bool startedFree = false;
  for (int attempt = hintDepth > 0.0f ? 0 : 1; attempt < 2 && !found; ++attempt) {
    if (attempt == 1 && carved && startedFree) break;
    bool hinted = attempt == 0;
    t = hinted ? tHinted : tNear;
    const float tEnd = hinted ? minf(tFar, (hintDepth + 2.0f * trunc) / rz)
                              : (hintDepth > 0.0f && carved ? minf(tFar, tHinted + trunc) : tFar);
    // prevKind: 0 none, 1 a nearest-voxel sample >= 0.5, 2 a trilinear sample.
    int prevKind = 0;
    float tPrev = 0.0f, fPrev = 0.0f;
    for (int step = 0; step < maxSteps && t <= tEnd; ++step) {
      const float gx = ox + t * gdx, gy = oy + t * gdy, gz = oz + t * gdz;
      const int ix = int(gx + 0.5f), iy = int(gy + 0.5f), iz = int(gz + 0.5f);
      const TsdfVoxel nearest = tsdf[(std::int64_t(iz) * n + iy) * n + ix];
      const float fn = float(nearest.tsdf) * (1.0f / kTsdfScale);
      if (step == 0 && hinted) startedFree = nearest.weight != 0 && fn >= 0.5f;
      if ((nearest.weight == 0 || fn >= 0.5f) && p.bricks &&
          !p.bricks[vol.brickIndex(ix >> kBrickShift, iy >> kBrickShift, iz >> kBrickShift)]) {
        // An unmarked brick holds no surface, nor do the cells reaching one voxel out of
        // it: continue just past its exit, as from free space.
        const float lo[3] = {float((ix >> kBrickShift) << kBrickShift) - 0.5f,
                             float((iy >> kBrickShift) << kBrickShift) - 0.5f,
                             float((iz >> kBrickShift) << kBrickShift) - 0.5f};
        float tExit = tFar;
        for (int a = 0; a < 3; ++a) {
          if (d[a] == 0.0f) continue;
          const float face = d[a] > 0.0f ? lo[a] + float(1 << kBrickShift) : lo[a];
          tExit = minf(tExit, (face - o[a]) * invD[a]);
        }
        prevKind = 1;
        hinted = false;
        tPrev = maxf(t, tExit);
        fPrev = 1.0f;
        t = tPrev + 0.01f * s;
        continue;
      }
      if (nearest.weight == 0) {
        prevKind = 0;
        hinted = false;
        t += freeStep;
        continue;
      }
      if (fn >= 0.5f) {
        prevKind = 1;
        hinted = false;
        tPrev = t;
        fPrev = fn;
        t += maxf(s, minf(freeStep, (fn - 0.25f) * trunc));
        continue;
      }
      float f;
      if (!observedTsdf(tsdf, n, gx, gy, gz, f)) {
        prevKind = 0;
        t += halfVoxel;
        continue;
      }
      if (f <= 0.0f && prevKind == 1) {
        // Stepped from free space into or past the surface: back up and walk finely.
        float fBack;
        if (observedTsdf(tsdf, n, ox + tPrev * gdx, oy + tPrev * gdy, oz + tPrev * gdz, fBack) && fBack > 0.0f) {
          prevKind = 2;
          fPrev = fBack;
          t = tPrev + halfVoxel;
          continue;
        }
      }
      if (prevKind == 2 && fPrev > 0.0f && f <= 0.0f) {
        t = tPrev + (t - tPrev) * fPrev / (fPrev - f);
        found = true;
        break;
      }
      if (f < 0.0f && hinted) break;  // the hint put us behind a surface
      if (prevKind == 2 && fPrev < 0.0f && f > 0.0f) break;  // left a surface from behind: a back face
      hinted = false;
      prevKind = 2;
      tPrev = t;
      fPrev = f;
      t += maxf(halfVoxel, 0.8f * f * trunc);
    }
  }
  if (!found) return result;

  const float gx = ox + t * gdx, gy = oy + t * gdy, gz = oz + t * gdz;
  Float3 gradient = tsdfGradient(tsdf, n, gx, gy, gz, p.normalSpan);
  if (!gradient.valid()) {  // next to unobserved voxels: the gradient of the hit's own cell
    float fHit;
    if (!trilinearTsdfGradient(tsdf, n, gx, gy, gz, fHit, gradient)) return result;
    const float length = norm(gradient);
    if (!(length > 0.0f)) return result;
    gradient = (1.0f / length) * gradient;
  }
  float wx, wy, wz, nx, ny, nz;
  vol.worldFromVolume.apply((gx + 0.5f) * s, (gy + 0.5f) * s, (gz + 0.5f) * s, wx, wy, wz);
  vol.worldFromVolume.rotate(gradient.x, gradient.y, gradient.z, nx, ny, nz);
  result.hit = true;
  result.vertex = Float3{wx, wy, wz};
  result.normal = Float3{nx, ny, nz};
  result.depth = t * rz;
  return result;
}

/// Grey Lambertian shading with the light at the camera: 0.15 ambient + 0.85 diffuse.
HF_HD_INLINE Rgb8 shadePixel(const RayHit& hit, const Rigid3f& cameraFromWorld) {
  if (!hit.hit) return Rgb8{};
  float nx, ny, nz, px, py, pz;
  cameraFromWorld.rotate(hit.normal.x, hit.normal.y, hit.normal.z, nx, ny, nz);
  cameraFromWorld.apply(hit.vertex.x, hit.vertex.y, hit.vertex.z, px, py, pz);
  const float len = sqrtf(px * px + py * py + pz * pz);
  const float lambert = maxf(0.0f, -(nx * px + ny * py + nz * pz) / len);
  const std::uint8_t g = std::uint8_t(minf(255.0f, 255.0f * (0.15f + 0.85f * lambert)));
  return Rgb8{g, g, g};
}

/// The colour volume's colour nearest to a world-frame hit; black where unobserved.
HF_HD_INLINE Rgb8 colorAt(const VolumeParams& vol, const ColorVoxel* colors,  // [n, n, n]
                          const Float3& worldPoint) {
  float x, y, z;
  vol.volumeFromWorld.apply(worldPoint.x, worldPoint.y, worldPoint.z, x, y, z);
  const int ix = int(floorf(x / vol.voxelSize)), iy = int(floorf(y / vol.voxelSize)), iz = int(floorf(z / vol.voxelSize));
  if (ix < 0 || iy < 0 || iz < 0 || ix >= vol.n || iy >= vol.n || iz >= vol.n) return Rgb8{};
  const ColorVoxel c = colors[vol.index(ix, iy, iz)];
  if (c.weight == 0) return Rgb8{};
  return Rgb8{c.r, c.g, c.b};
}

}  // namespace hf::fusion::detail
