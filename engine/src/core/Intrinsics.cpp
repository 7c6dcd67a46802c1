#include "hf/core/Intrinsics.h"

#include <cmath>
#include <cstdio>

#include "hf/core/Error.h"

namespace hf {

Intrinsics Intrinsics::pyramidLevel(int level) const {
  Intrinsics result = *this;
  for (int i = 0; i < level; ++i) {
    // Averaging 2x2 blocks moves pixel centres: c' = (c + 0.5) / 2 - 0.5.
    result.fx *= 0.5f;
    result.fy *= 0.5f;
    result.cx = (result.cx + 0.5f) * 0.5f - 0.5f;
    result.cy = (result.cy + 0.5f) * 0.5f - 0.5f;
    result.width /= 2;
    result.height /= 2;
  }
  return result;
}

Intrinsics Intrinsics::resized(int newWidth, int newHeight) const {
  HF_REQUIRE(newWidth > 0 && newHeight > 0, "Intrinsics::resized: size must be positive");
  const float sx = float(newWidth) / float(width), sy = float(newHeight) / float(height);
  Intrinsics result = *this;
  result.fx *= sx;
  result.fy *= sy;
  result.cx = (cx + 0.5f) * sx - 0.5f;
  result.cy = (cy + 0.5f) * sy - 0.5f;
  result.width = newWidth;
  result.height = newHeight;
  return result;
}

void Intrinsics::validate(const std::string& context) const {
  const bool finite = std::isfinite(fx) && std::isfinite(fy) && std::isfinite(cx) && std::isfinite(cy);
  if (!finite) throw Error(context + ": intrinsics are not finite (" + toString() + ")");
  if (!(fx > 0 && fy > 0)) throw Error(context + ": focal lengths must be positive (" + toString() + ")");
  if (width <= 0 || height <= 0 || width > 16384 || height > 16384)
    throw Error(context + ": image size must be between 1 and 16384 pixels (" + toString() + ")");
}

std::string Intrinsics::toString() const {
  char text[160];
  std::snprintf(text, sizeof text, "%dx%d fx=%.3f fy=%.3f cx=%.3f cy=%.3f", width, height, double(fx),
                double(fy), double(cx), double(cy));
  return text;
}

}  // namespace hf
