#pragma once
// Depth between memory (float metres, 0 = no depth) and disk (uint16 in some unit,
// 0 = no depth): millimetres for datasets and 7-Scenes, 1/5000 m for TUM.

#include <cmath>
#include <cstdint>

#include "hf/core/Image.h"

namespace hf::io {

/// TUM RGB-D depth PNGs hold depth in units of 1/5000 m.
inline constexpr double kTumMetresPerUnit = 1.0 / 5000.0;
inline constexpr double kMillimetre = 0.001;

/// Metres to the nearest unit of `metresPerUnit`; 0, negative, non-finite and values
/// beyond 65535 units give 0 (no depth).
inline std::uint16_t depthToUnits(float metres, double metresPerUnit) {
  if (!std::isfinite(metres) || !(metres > 0.0f)) return 0;
  const double units = std::round(double(metres) / metresPerUnit);
  return units > 65535.0 ? std::uint16_t(0) : std::uint16_t(units);
}
/// Units of `metresPerUnit` to metres; 0 stays 0 (no depth).
inline float depthFromUnits(std::uint16_t units, double metresPerUnit) {
  return float(double(units) * metresPerUnit);
}
/// Metres to millimetres, rounded to nearest; no depth or beyond 65.535 m gives 0.
inline std::uint16_t metresToMillimetres(float metres) { return depthToUnits(metres, kMillimetre); }
/// Millimetres to metres; 0 stays 0.
inline float millimetresToMetres(std::uint16_t millimetres) { return depthFromUnits(millimetres, kMillimetre); }

/// A float-metre depth image as units of `metresPerUnit` (see depthToUnits).
Image<std::uint16_t> depthImageToUnits(const Image<float>& metres, double metresPerUnit);
/// A depth image in units of `metresPerUnit` as metres; `invalidValue` (e.g. 65535 in
/// 7-Scenes), when not 0, also means no depth.
Image<float> depthImageFromUnits(const Image<std::uint16_t>& units, double metresPerUnit,
                                 std::uint16_t invalidValue = 0);
/// Float metres to uint16 millimetres.
inline Image<std::uint16_t> depthImageToMillimetres(const Image<float>& metres) {
  return depthImageToUnits(metres, kMillimetre);
}
/// Uint16 millimetres to float metres.
inline Image<float> depthImageFromMillimetres(const Image<std::uint16_t>& millimetres) {
  return depthImageFromUnits(millimetres, kMillimetre);
}

}  // namespace hf::io
