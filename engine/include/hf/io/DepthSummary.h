#pragma once
// Statistics of one depth image: the depth range and share of valid pixels that
// `hf info` and a window's source panel show for a source's first frame.

#include <cstdint>

#include "hf/core/Image.h"

namespace hf::io {

struct DepthSummary {
  std::int64_t validPixels = 0;  ///< finite depth > 0
  double validFraction = 0.0;    ///< of all pixels, in [0, 1]
  double minMetres = 0.0;        ///< 0 when no pixel is valid (likewise below)
  double medianMetres = 0.0;     ///< the lower median of the valid pixels
  double maxMetres = 0.0;
};

/// Min, median and max of the valid depths (metres) and the share of valid pixels.
DepthSummary summarizeDepth(const Image<float>& depth);

}  // namespace hf::io
