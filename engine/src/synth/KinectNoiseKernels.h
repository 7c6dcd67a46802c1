#pragma once
// Per-pixel maths of the Kinect noise model (KinectNoiseModel.h), pure functions that
// a CUDA driver could call as they are.

#include <cmath>
#include <cstdint>

#include "hf/core/HostDevice.h"
#include "hf/core/Random.h"

namespace hf::synth::kernels {

/// CounterRng streams, one per effect, so switching one effect never changes the
/// numbers another draws.
inline constexpr std::uint32_t kStreamDepth = 0xD0001u;
inline constexpr std::uint32_t kStreamColour = 0xC0001u;

/// Two independent standard normal numbers (Box–Muller) from two 32-bit draws.
HF_HD_INLINE void gaussianPair(CounterRng& rng, float& n0, float& n1) {
  // (0, 1]: log never sees 0.
  const float u0 = float((rng.nextU32() >> 8) + 1u) * (1.0f / 16777216.0f);
  const float u1 = float(rng.nextU32() >> 8) * (1.0f / 16777216.0f);
  const float r = std::sqrt(-2.0f * std::log(u0));
  const float angle = 6.28318530718f * u1;
  n0 = r * std::cos(angle);
  n1 = r * std::sin(angle);
}

/// sigma_z(z) = a + b (z - z0)^2, metres.
HF_HD_INLINE float axialSigma(float z, float a, float b, float z0) { return a + b * (z - z0) * (z - z0); }

/// Depth (metres) after rounding the disparity fb / z to 1 / steps pixel.
HF_HD_INLINE float quantiseDepth(float z, float focalBaseline, float steps) {
  const float disparity = focalBaseline / z;
  const float quantised = std::round(disparity * steps) / steps;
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
