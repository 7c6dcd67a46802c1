#pragma once
// A precision-recall plot for people: one curve per tested depth, axes 0..1 with ticks,
// a legend with each depth's average precision.

#include <vector>

#include "hf/core/Image.h"
#include "hf/core/PixelTypes.h"
#include "hf/eval/Report.h"

namespace hf::eval {

/// A white `width` x `height` plot (recall on x, precision on y).
Image<Rgb8> renderPrecisionRecallPlot(const std::vector<DepthEvaluation>& results, int width = 640, int height = 480);

}  // namespace hf::eval
