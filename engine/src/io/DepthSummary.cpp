#include "hf/io/DepthSummary.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace hf::io {

DepthSummary summarizeDepth(const Image<float>& depth) {
  std::vector<float> valid;
  valid.reserve(std::size_t(depth.pixelCount()));
  for (std::int64_t i = 0; i < depth.pixelCount(); ++i) {
    const float d = depth.data()[i];
    if (std::isfinite(d) && d > 0.0f) valid.push_back(d);
  }
  DepthSummary summary;
  summary.validPixels = std::int64_t(valid.size());
  if (depth.pixelCount() > 0) summary.validFraction = double(valid.size()) / double(depth.pixelCount());
  if (valid.empty()) return summary;
  const auto [lo, hi] = std::minmax_element(valid.begin(), valid.end());
  summary.minMetres = *lo;
  summary.maxMetres = *hi;
  const auto middle = valid.begin() + std::ptrdiff_t((valid.size() - 1) / 2);
  std::nth_element(valid.begin(), middle, valid.end());
  summary.medianMetres = *middle;
  return summary;
}

}  // namespace hf::io
