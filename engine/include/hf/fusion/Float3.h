#pragma once
// Float3: the plain 3-vector that fusion images and kernels share (vertex and normal
// maps). 12 bytes, trivially copyable, usable in CUDA kernels; an invalid entry (no
// depth, no hit, unstable normal) has x = NaN. toEigen/fromEigen convert on the host.

#include <Eigen/Core>
#include <cmath>

#include "hf/core/HostDevice.h"

namespace hf::fusion {

struct Float3 {
  float x = 0.0f, y = 0.0f, z = 0.0f;

  HF_HD_INLINE static Float3 invalid() { return Float3{NAN, NAN, NAN}; }
  /// False for the NaN marker of an invalid pixel.
  HF_HD_INLINE bool valid() const { return x == x; }

  Eigen::Vector3f toEigen() const { return Eigen::Vector3f(x, y, z); }
  static Float3 fromEigen(const Eigen::Vector3f& v) { return Float3{v.x(), v.y(), v.z()}; }
};
static_assert(sizeof(Float3) == 12, "Float3 must be tightly packed");

HF_HD_INLINE Float3 operator+(Float3 a, Float3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
HF_HD_INLINE Float3 operator-(Float3 a, Float3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
HF_HD_INLINE Float3 operator*(float s, Float3 a) { return {s * a.x, s * a.y, s * a.z}; }
HF_HD_INLINE float dot(Float3 a, Float3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
HF_HD_INLINE Float3 cross(Float3 a, Float3 b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
HF_HD_INLINE float norm(Float3 a) { return sqrtf(dot(a, a)); }

}  // namespace hf::fusion
