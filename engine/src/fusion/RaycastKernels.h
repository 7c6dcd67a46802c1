#pragma once
// Per-pixel maths of raycasting the TSDF, shared by the CPU and CUDA backends, and the
// trilinear TSDF lookups that mesh extraction also uses. Grid coordinates g put voxel
// centres at integers (g = p / voxelSize - 0.5, p in the volume frame, metres).
//
// A ray starts where it enters the volume (or, with a depth hint, two truncation
// distances before the hinted depth, falling back to the entry when that finds
// nothing), strides through unknown and free space by the nearest voxel's value (at
// most 0.8 truncation), walks the truncation band with
// trilinear samples, and stops at the first + to - zero crossing, refined linearly.
// A - to + crossing (a back face) or leaving the volume is no hit. The normal is the
// normalised central-difference gradient of the trilinear TSDF (tsdfGradient), or
// next to unobserved voxels the gradient of the hit's cell (trilinearTsdfGradient).

#include <cmath>
#include <cstdint>

#include "fusion/VolumeTypes.h"
#include "hf/core/HostDevice.h"
#include "hf/core/PixelTypes.h"
#include "hf/fusion/Float3.h"

namespace hf::fusion::detail {

/// The TSDF at grid point g by trilinear interpolation; false outside [0, n-1)^3 or
/// when any of the 8 voxels was never observed.
HF_HD_INLINE bool trilinearTsdf(const TsdfVoxel* tsdf,  // [n, n, n]
                                int n, float gx, float gy, float gz, float& f) {
  if (!(gx >= 0.0f && gy >= 0.0f && gz >= 0.0f)) return false;
  const int x = int(gx), y = int(gy), z = int(gz);
  if (x >= n - 1 || y >= n - 1 || z >= n - 1) return false;
  const float ax = gx - float(x), ay = gy - float(y), az = gz - float(z);
  const std::int64_t i000 = (std::int64_t(z) * n + y) * n + x;
  const std::int64_t dy = n, dz = std::int64_t(n) * n;
  const TsdfVoxel v000 = tsdf[i000], v100 = tsdf[i000 + 1], v010 = tsdf[i000 + dy], v110 = tsdf[i000 + dy + 1];
  const TsdfVoxel v001 = tsdf[i000 + dz], v101 = tsdf[i000 + dz + 1], v011 = tsdf[i000 + dz + dy],
                  v111 = tsdf[i000 + dz + dy + 1];
  if (v000.weight == 0 || v100.weight == 0 || v010.weight == 0 || v110.weight == 0 || v001.weight == 0 ||
      v101.weight == 0 || v011.weight == 0 || v111.weight == 0)
    return false;
  const float c00 = float(v000.tsdf) + ax * float(v100.tsdf - v000.tsdf);
  const float c10 = float(v010.tsdf) + ax * float(v110.tsdf - v010.tsdf);
  const float c01 = float(v001.tsdf) + ax * float(v101.tsdf - v001.tsdf);
  const float c11 = float(v011.tsdf) + ax * float(v111.tsdf - v011.tsdf);
  const float c0 = c00 + ay * (c10 - c00), c1 = c01 + ay * (c11 - c01);
  f = (c0 + az * (c1 - c0)) * (1.0f / kTsdfScale);
  return true;
}

/// The TSDF at g and its gradient there: the analytic gradient of the trilinear
/// interpolant of g's cell (exact for a planar TSDF; needs no more voxels than the
/// value), in TSDF units per voxel. False as trilinearTsdf.
HF_HD_INLINE bool trilinearTsdfGradient(const TsdfVoxel* tsdf,  // [n, n, n]
                                        int n, float gx, float gy, float gz, float& f, Float3& gradient) {
  if (!(gx >= 0.0f && gy >= 0.0f && gz >= 0.0f)) return false;
  const int x = int(gx), y = int(gy), z = int(gz);
  if (x >= n - 1 || y >= n - 1 || z >= n - 1) return false;
  const float ax = gx - float(x), ay = gy - float(y), az = gz - float(z);
  const std::int64_t i000 = (std::int64_t(z) * n + y) * n + x;
  const std::int64_t dy = n, dz = std::int64_t(n) * n;
  const TsdfVoxel v000 = tsdf[i000], v100 = tsdf[i000 + 1], v010 = tsdf[i000 + dy], v110 = tsdf[i000 + dy + 1];
  const TsdfVoxel v001 = tsdf[i000 + dz], v101 = tsdf[i000 + dz + 1], v011 = tsdf[i000 + dz + dy],
                  v111 = tsdf[i000 + dz + dy + 1];
  if (v000.weight == 0 || v100.weight == 0 || v010.weight == 0 || v110.weight == 0 || v001.weight == 0 ||
      v101.weight == 0 || v011.weight == 0 || v111.weight == 0)
    return false;
  const float s = 1.0f / kTsdfScale;
  const float f000 = float(v000.tsdf) * s, f100 = float(v100.tsdf) * s, f010 = float(v010.tsdf) * s,
              f110 = float(v110.tsdf) * s, f001 = float(v001.tsdf) * s, f101 = float(v101.tsdf) * s,
              f011 = float(v011.tsdf) * s, f111 = float(v111.tsdf) * s;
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

/// The unit TSDF gradient at g (volume frame), or invalid where a sample is missing.
HF_HD_INLINE Float3 tsdfGradient(const TsdfVoxel* tsdf, int n, float gx, float gy, float gz) {
  float xp, xm, yp, ym, zp, zm;
  if (!trilinearTsdf(tsdf, n, gx + 1.0f, gy, gz, xp) || !trilinearTsdf(tsdf, n, gx - 1.0f, gy, gz, xm) ||
      !trilinearTsdf(tsdf, n, gx, gy + 1.0f, gz, yp) || !trilinearTsdf(tsdf, n, gx, gy - 1.0f, gz, ym) ||
      !trilinearTsdf(tsdf, n, gx, gy, gz + 1.0f, zp) || !trilinearTsdf(tsdf, n, gx, gy, gz - 1.0f, zm))
    return Float3::invalid();
  Float3 g{xp - xm, yp - ym, zp - zm};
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
};

struct RayHit {
  bool hit = false;
  Float3 vertex;  ///< world frame
  Float3 normal;  ///< world frame
  float depth = 0.0f;  ///< camera z, metres
};

/// Casts the ray of pixel (u, v). hintDepth > 0 (metres, camera z) starts the march
/// shortly before that depth; a ray that starts inside a surface then restarts at the
/// volume's entry.
HF_HD_INLINE RayHit raycastPixel(const RaycastParams& p, const TsdfVoxel* tsdf,  // [n, n, n]
                                 int u, int v, float hintDepth) {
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
    tNear = fmaxf(tNear, t0);
    tFar = fminf(tFar, t1);
  }
  if (!(tNear < tFar)) return result;

  const float freeStep = trunc * p.stepFactor, halfVoxel = 0.5f * s;
  const int maxSteps = 8 * n;
  bool found = false;
  float t = tNear;
  // With a hint, first march from just before the hinted depth; when that finds no
  // surface (or starts behind one), march again from the volume's entry.
  for (int attempt = hintDepth > 0.0f ? 0 : 1; attempt < 2 && !found; ++attempt) {
    bool hinted = attempt == 0;
    t = hinted ? fmaxf(tNear, (hintDepth - 2.0f * trunc) / rz) : tNear;
    // prevKind: 0 none, 1 a nearest-voxel sample >= 0.5, 2 a trilinear sample.
    int prevKind = 0;
    float tPrev = 0.0f, fPrev = 0.0f;
    for (int step = 0; step < maxSteps && t <= tFar; ++step) {
      const float gx = ox + t * gdx, gy = oy + t * gdy, gz = oz + t * gdz;
      const int ix = int(gx + 0.5f), iy = int(gy + 0.5f), iz = int(gz + 0.5f);
      const TsdfVoxel nearest = tsdf[(std::int64_t(iz) * n + iy) * n + ix];
      if (nearest.weight == 0) {
        prevKind = 0;
        hinted = false;
        t += freeStep;
        continue;
      }
      const float fn = float(nearest.tsdf) * (1.0f / kTsdfScale);
      if (fn >= 0.5f) {
        prevKind = 1;
        hinted = false;
        tPrev = t;
        fPrev = fn;
        t += fmaxf(s, fminf(freeStep, (fn - 0.25f) * trunc));
        continue;
      }
      float f;
      if (!trilinearTsdf(tsdf, n, gx, gy, gz, f)) {
        prevKind = 0;
        t += halfVoxel;
        continue;
      }
      if (f <= 0.0f && prevKind == 1) {
        // Stepped from free space into or past the surface: back up and walk finely.
        float fBack;
        if (trilinearTsdf(tsdf, n, ox + tPrev * gdx, oy + tPrev * gdy, oz + tPrev * gdz, fBack) && fBack > 0.0f) {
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
      t += fmaxf(halfVoxel, 0.5f * f * trunc);
    }
  }
  if (!found) return result;

  const float gx = ox + t * gdx, gy = oy + t * gdy, gz = oz + t * gdz;
  Float3 gradient = tsdfGradient(tsdf, n, gx, gy, gz);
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
  const float lambert = fmaxf(0.0f, -(nx * px + ny * py + nz * pz) / len);
  const std::uint8_t g = std::uint8_t(fminf(255.0f, 255.0f * (0.15f + 0.85f * lambert)));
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
