#pragma once
// The frustum-shaped Hough space of the thesis (§5.2): nx × ny × nz cells whose x and y
// follow the image (cell ix covers image columns [ix·W/nx, (ix+1)·W/nx)) and whose z
// runs from zNear in steps of zStep metres (default 160 × 140 × 180 cells, 0.5 m to 5 m
// in 2.5 cm steps), so cells are finer near the camera and none lie outside the view.
// Cells are stored x fastest: index = ix + nx·(iy + ny·iz). Continuous cell coordinates
// put cell ix's centre at ix + 0.5.

#include <cstdint>

#include "hf/core/HostDevice.h"
#include "hf/forest/ExactMath.h"

namespace hf::detect {

struct HoughGeometry {
  int nx = 160, ny = 140, nz = 180;
  float zNear = 0.5f;    ///< metres
  float zStep = 0.025f;  ///< metres
  // The camera (pixels); set from the frame's intrinsics.
  float fx = 525.0f, fy = 525.0f, cx = 319.5f, cy = 239.5f;
  int width = 640, height = 480;

  HF_HD_INLINE std::int64_t cellCount() const { return std::int64_t(nx) * ny * nz; }
  HF_HD_INLINE float zFar() const { return zNear + zStep * float(nz); }
};

/// The map from a camera-frame point to continuous cell coordinates, derived once from a
/// geometry: cx' = ax·(x/z) + bx, cy' = ay·(y/z) + by, cz' = (z − zNear)·rz, i.e. the
/// pixel u = fx·x/z + cx scaled by nx/width with the pixel centre at +0.5 (and likewise
/// y), folded into one multiply-add after the single division x·(1/z). Every vote goes
/// through it, so the constants are computed once (correctly rounded, no FMA) and
/// passed to the kernels: both backends map every point to the same cell.
struct CellMap {
  float ax = 0, bx = 0, ay = 0, by = 0;
  float zNear = 0, rz = 0;
  int nx = 0, ny = 0, nz = 0;
};

HF_HD_INLINE CellMap cellMapOf(const HoughGeometry& g) {
  namespace e = forest::exact;
  CellMap m;
  const float sx = e::div(float(g.nx), float(g.width)), sy = e::div(float(g.ny), float(g.height));
  m.ax = e::mul(g.fx, sx);
  m.bx = e::mul(e::add(g.cx, 0.5f), sx);
  m.ay = e::mul(g.fy, sy);
  m.by = e::mul(e::add(g.cy, 0.5f), sy);
  m.zNear = g.zNear;
  m.rz = e::div(1.0f, g.zStep);
  m.nx = g.nx;
  m.ny = g.ny;
  m.nz = g.nz;
  return m;
}

/// Continuous cell coordinates of a camera-frame point (metres); false when z <= 0.
HF_HD_INLINE bool cellCoordinates(const CellMap& m, float x, float y, float z, float& fx, float& fy, float& fz) {
  namespace e = forest::exact;
  if (!(z > 0.0f)) return false;
  const float inv = e::div(1.0f, z);
  fx = e::add(e::mul(m.ax, e::mul(x, inv)), m.bx);
  fy = e::add(e::mul(m.ay, e::mul(y, inv)), m.by);
  fz = e::mul(e::sub(z, m.zNear), m.rz);
  return true;
}

/// The linear index of the cell holding a camera-frame point, or -1 when it is outside
/// the space; branch-free, so a CPU loop over many points vectorises.
HF_HD_INLINE std::int32_t cellIndexOf(const CellMap& m, float x, float y, float z) {
  namespace e = forest::exact;
  const float inv = e::div(1.0f, z);
  const float fx = e::add(e::mul(m.ax, e::mul(x, inv)), m.bx);
  const float fy = e::add(e::mul(m.ay, e::mul(y, inv)), m.by);
  const float fz = e::mul(e::sub(z, m.zNear), m.rz);
  const bool inside = (z > 0.0f) & (fx >= 0.0f) & (fy >= 0.0f) & (fz >= 0.0f) & (fx < float(m.nx)) &
                      (fy < float(m.ny)) & (fz < float(m.nz));
  // Truncate clamped values, so points outside (or NaN) convert without overflow.
  const int ix = int(inside ? fx : 0.0f), iy = int(inside ? fy : 0.0f), iz = int(inside ? fz : 0.0f);
  return inside ? ix + m.nx * (iy + m.ny * iz) : -1;
}

/// The cell holding a camera-frame point; false when it is outside the space.
HF_HD_INLINE bool cellOf(const CellMap& m, float x, float y, float z, int& ix, int& iy, int& iz) {
  float fx, fy, fz;
  if (!cellCoordinates(m, x, y, z, fx, fy, fz)) return false;
  if (!(fx >= 0.0f && fy >= 0.0f && fz >= 0.0f && fx < float(m.nx) && fy < float(m.ny) && fz < float(m.nz)))
    return false;
  ix = int(fx);
  iy = int(fy);
  iz = int(fz);
  return true;
}
HF_HD_INLINE bool cellOf(const HoughGeometry& g, float x, float y, float z, int& ix, int& iy, int& iz) {
  return cellOf(cellMapOf(g), x, y, z, ix, iy, iz);
}

HF_HD_INLINE std::int64_t cellIndex(const HoughGeometry& g, int ix, int iy, int iz) {
  return std::int64_t(ix) + std::int64_t(g.nx) * (std::int64_t(iy) + std::int64_t(g.ny) * iz);
}

/// The camera-frame point (metres) at continuous cell coordinates (cell centre: i + 0.5).
HF_HD_INLINE void pointAt(const HoughGeometry& g, float fx, float fy, float fz, float& x, float& y, float& z) {
  z = g.zNear + fz * g.zStep;
  const float u = fx * float(g.width) / float(g.nx) - 0.5f;
  const float v = fy * float(g.height) / float(g.ny) - 0.5f;
  x = (u - g.cx) * z / g.fx;
  y = (v - g.cy) * z / g.fy;
}

}  // namespace hf::detect
