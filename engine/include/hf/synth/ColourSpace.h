#pragma once
// sRGB <-> linear RGB. Shading and sensor noise happen in linear light; textures and
// output images are 8-bit sRGB (IEC 61966-2-1 transfer curve).

#include <array>
#include <cmath>
#include <cstdint>

#include "hf/core/HostDevice.h"
#include "hf/core/PixelTypes.h"

namespace hf::synth {

/// Linear value in [0, 1] of an sRGB-encoded value in [0, 1].
HF_HD_INLINE float srgbToLinear(float encoded) {
  return encoded <= 0.04045f ? encoded / 12.92f : std::pow((encoded + 0.055f) / 1.055f, 2.4f);
}
/// sRGB-encoded value in [0, 1] of a linear value (clamped to [0, 1]).
HF_HD_INLINE float linearToSrgb(float linear) {
  linear = linear < 0.0f ? 0.0f : (linear > 1.0f ? 1.0f : linear);
  return linear <= 0.0031308f ? 12.92f * linear : 1.055f * std::pow(linear, 1.0f / 2.4f) - 0.055f;
}

/// Table-driven conversions for per-pixel loops: 8-bit sRGB to linear exactly, linear
/// to 8-bit sRGB through a 4096-entry table (error below half a code value).
class SrgbTables {
 public:
  static constexpr int kEncodeEntries = 4096;

  SrgbTables() {
    for (int i = 0; i < 256; ++i) decode_[std::size_t(i)] = srgbToLinear(float(i) / 255.0f);
    for (int i = 0; i < kEncodeEntries; ++i) {
      const float linear = (float(i) + 0.5f) / float(kEncodeEntries);
      encode_[std::size_t(i)] = std::uint8_t(std::lround(255.0f * linearToSrgb(linear)));
    }
  }
  /// Linear value of an 8-bit sRGB code.
  float decode(std::uint8_t code) const { return decode_[code]; }
  /// 8-bit sRGB code of a linear value (clamped to [0, 1]).
  std::uint8_t encode(float linear) const {
    const float scaled = linear * float(kEncodeEntries);
    const int index = scaled <= 0.0f ? 0 : (scaled >= float(kEncodeEntries - 1) ? kEncodeEntries - 1 : int(scaled));
    return encode_[std::size_t(index)];
  }

  /// The tables are pure functions of nothing: one shared, immutable instance.
  static const SrgbTables& instance() {
    static const SrgbTables tables;
    return tables;
  }

 private:
  std::array<float, 256> decode_{};
  std::array<std::uint8_t, kEncodeEntries> encode_{};
};

}  // namespace hf::synth
