#pragma once
// Per-pixel maths of the Kinect noise model (KinectNoiseModel.h), pure functions that
// a CUDA driver could call as they are.

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "hf/core/HostDevice.h"
#include "hf/core/Random.h"

namespace hf::synth::kernels {

/// CounterRng streams, one per effect, so switching one effect never changes the
/// numbers another draws.
inline constexpr std::uint32_t kStreamDepth = 0xD0001u;
inline constexpr std::uint32_t kStreamColour = 0xC0001u;

/// Standard normal numbers from 16-bit uniforms by the inverse normal CDF, tabulated at
/// 4097 knots and interpolated linearly: two normals per 32-bit draw, no transcendental
/// functions per pixel. The tails are cut at 4.3 sigma (probability 2e-5), which no
/// sensor statistic here can see.
class GaussianTable {
 public:
  static constexpr int kKnots = 4096;

  GaussianTable() {
    for (int i = 0; i <= kKnots; ++i) {
      const double p = std::clamp(double(i) / kKnots, 1.0 / 131072.0, 1.0 - 1.0 / 131072.0);
      knots_[i] = float(inverseNormalCdf(p));
    }
  }
  /// The standard normal number of a 16-bit uniform.
  HF_HD float normal(std::uint32_t u16) const {
    const std::uint32_t i = u16 >> 4;
    const float f = float(u16 & 15u) * (1.0f / 16.0f) + (1.0f / 32.0f);
    return knots_[i] + f * (knots_[i + 1] - knots_[i]);
  }
  /// Two standard normal numbers from one 32-bit word.
  HF_HD void pair(std::uint32_t word, float& n0, float& n1) const {
    n0 = normal(word & 0xFFFFu);
    n1 = normal(word >> 16);
  }
  static const GaussianTable& instance() {
    static const GaussianTable table;
    return table;
  }

  /// Acklam's rational approximation of the inverse normal CDF (relative error 1e-9).
  static double inverseNormalCdf(double p) {
    constexpr double a[] = {-3.969683028665376e+01, 2.209460984245205e+02, -2.759285104469687e+02,
                            1.383577518672690e+02,  -3.066479806614716e+01, 2.506628277459239e+00};
    constexpr double b[] = {-5.447609879822406e+01, 1.615858368580409e+02, -1.556989798598866e+02,
                            6.680131188771972e+01,  -1.328068155288572e+01};
    constexpr double c[] = {-7.784894002430293e-03, -3.223964580411365e-01, -2.400758277161838e+00,
                            -2.549732539343734e+00, 4.374664141464968e+00,  2.938163982698783e+00};
    constexpr double d[] = {7.784695709041462e-03, 3.224671290700398e-01, 2.445134137142996e+00,
                            3.754408661907416e+00};
    if (p < 0.02425) {
      const double q = std::sqrt(-2.0 * std::log(p));
      return (((((c[0] * q + c[1]) * q + c[2]) * q + c[3]) * q + c[4]) * q + c[5]) /
             ((((d[0] * q + d[1]) * q + d[2]) * q + d[3]) * q + 1.0);
    }
    if (p > 1.0 - 0.02425) return -inverseNormalCdf(1.0 - p);
    const double q = p - 0.5, r = q * q;
    return (((((a[0] * r + a[1]) * r + a[2]) * r + a[3]) * r + a[4]) * r + a[5]) * q /
           (((((b[0] * r + b[1]) * r + b[2]) * r + b[3]) * r + b[4]) * r + 1.0);
  }

 private:
  float knots_[kKnots + 1];
};

/// Nearest integer, halves away from zero; inline (std::lround is a library call on
/// baseline x86-64) and the same on every backend.
HF_HD_INLINE int roundToInt(float x) { return int(x + (x >= 0.0f ? 0.5f : -0.5f)); }

/// sigma_z(z) = a + b (z - z0)^2, metres.
HF_HD_INLINE float axialSigma(float z, float a, float b, float z0) { return a + b * (z - z0) * (z - z0); }

/// Depth (metres) after rounding the disparity fb / z to 1 / steps pixel.
HF_HD_INLINE float quantiseDepth(float z, float focalBaseline, float steps) {
  const float disparity = focalBaseline / z;
  const float quantised = float(roundToInt(disparity * steps)) / steps;
  return quantised > 0.0f ? focalBaseline / quantised : 0.0f;
}

/// The depth step (metres) between neighbouring quantised disparities at z metres.
HF_HD_INLINE float quantisationStep(float z, float focalBaseline, float steps) {
  return z * z / (focalBaseline * steps);
}

/// Lateral noise sigma (pixels) at incidence angle theta (radians, clamped below pi/2).
HF_HD_INLINE float lateralSigma(float theta, float s0, float s1) {
  const float limit = 1.5f;  // ~86°: keeps the angle term finite
  theta = theta < limit ? theta : limit;
  return s0 + s1 * theta / (1.57079632679f - theta);
}

}  // namespace hf::synth::kernels
