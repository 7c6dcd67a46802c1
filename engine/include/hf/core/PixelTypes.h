#pragma once
// Plain pixel types shared by images, files and kernels.

#include <cstdint>

namespace hf {

/// An 8-bit RGB pixel, laid out as in PNG and JPEG files.
struct Rgb8 {
  std::uint8_t r = 0, g = 0, b = 0;
  friend bool operator==(const Rgb8&, const Rgb8&) = default;
};
static_assert(sizeof(Rgb8) == 3, "Rgb8 must be tightly packed");

}  // namespace hf
