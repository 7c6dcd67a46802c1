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

/// Continuous cell coordinates of a camera-frame point (metres); false when z <= 0.
HF_HD_INLINE bool cellCoordinates(const HoughGeometry& g, float x, float y, float z, float& fx, float& fy, float& fz) {
  namespace e = forest::exact;
  if (!(z > 0.0f)) return false;
  const float u = e::add(e::div(e::mul(g.fx, x), z), g.cx);
  const float v = e::add(e::div(e::mul(g.fy, y), z), g.cy);
  fx = e::div(e::mul(e::add(u, 0.5f), float(g.nx)), float(g.width));
  fy = e::div(e::mul(e::add(v, 0.5f), float(g.ny)), float(g.height));
  fz = e::div(e::sub(z, g.zNear), g.zStep);
  return true;
}

/// The cell holding a camera-frame point; false when it is outside the space.
HF_HD_INLINE bool cellOf(const HoughGeometry& g, float x, float y, float z, int& ix, int& iy, int& iz) {
  float fx, fy, fz;
  if (!cellCoordinates(g, x, y, z, fx, fy, fz)) return false;
  if (!(fx >= 0.0f && fy >= 0.0f && fz >= 0.0f && fx < float(g.nx) && fy < float(g.ny) && fz < float(g.nz)))
    return false;
  ix = int(fx);
  iy = int(fy);
  iz = int(fz);
  return true;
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
