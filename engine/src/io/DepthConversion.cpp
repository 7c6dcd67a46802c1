#include "hf/io/DepthConversion.h"

namespace hf::io {

Image<std::uint16_t> depthImageToUnits(const Image<float>& metres, double metresPerUnit) {
  Image<std::uint16_t> units(metres.width(), metres.height());
  const float* in = metres.data();
  std::uint16_t* out = units.data();
  const std::int64_t n = metres.pixelCount();
  for (std::int64_t i = 0; i < n; ++i) out[i] = depthToUnits(in[i], metresPerUnit);
  return units;
}

Image<float> depthImageFromUnits(const Image<std::uint16_t>& units, double metresPerUnit,
                                 std::uint16_t invalidValue) {
  Image<float> metres(units.width(), units.height());
  const std::uint16_t* in = units.data();
  float* out = metres.data();
  const std::int64_t n = units.pixelCount();
  for (std::int64_t i = 0; i < n; ++i)
    out[i] = (invalidValue != 0 && in[i] == invalidValue) ? 0.0f : depthFromUnits(in[i], metresPerUnit);
  return metres;
}

}  // namespace hf::io
