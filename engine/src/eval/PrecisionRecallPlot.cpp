#include "hf/eval/PrecisionRecallPlot.h"

#include <algorithm>
#include <cstdio>
#include <string>

#include "hf/core/Error.h"
#include "hf/eval/Raster.h"

namespace hf::eval {
namespace {

constexpr Rgb8 kWhite{255, 255, 255};
constexpr Rgb8 kBlack{0, 0, 0};
constexpr Rgb8 kGrid{225, 225, 225};
constexpr Rgb8 kPalette[] = {{31, 119, 180}, {214, 39, 40}, {44, 160, 44}, {255, 127, 14},
                             {148, 103, 189}, {140, 86, 75}, {227, 119, 194}, {127, 127, 127}};

}  // namespace

Image<Rgb8> renderPrecisionRecallPlot(const std::vector<DepthEvaluation>& results, int width, int height) {
  HF_REQUIRE(width >= 160 && height >= 120, "precision-recall plot: size must be at least 160x120");
  Image<Rgb8> image(width, height, kWhite);
  const int left = 60, right = width - 20, top = 30, bottom = height - 45;
  const auto px = [&](double recall) { return float(left + recall * (right - left)); };
  const auto py = [&](double precision) { return float(bottom - precision * (bottom - top)); };

  for (int i = 0; i <= 5; ++i) {
    const double v = i * 0.2;
    drawLine(image, px(v), py(0), px(v), py(1), kGrid);
    drawLine(image, px(0), py(v), px(1), py(v), kGrid);
    char label[8];
    std::snprintf(label, sizeof(label), "%.1f", v);
    drawText(image, int(px(v)) - textWidth(label) / 2, bottom + 6, label, kBlack);
    drawText(image, left - 6 - textWidth(label), int(py(v)) - kGlyphHeight / 2, label, kBlack);
  }
  drawLine(image, px(0), py(0), px(1), py(0), kBlack, 2);
  drawLine(image, px(0), py(0), px(0), py(1), kBlack, 2);
  drawText(image, (left + right) / 2 - textWidth("RECALL", 2) / 2, bottom + 20, "RECALL", kBlack, 2);
  drawText(image, 8, 8, "PRECISION", kBlack, 2);

  for (std::size_t k = 0; k < results.size(); ++k) {
    const Rgb8 colour = kPalette[k % std::size(kPalette)];
    const std::vector<PrecisionRecallPoint>& points = results[k].curve.points;
    for (std::size_t i = 0; i + 1 < points.size(); ++i)
      drawLine(image, px(points[i].recall), py(points[i].precision), px(points[i + 1].recall),
               py(points[i + 1].precision), colour, 2);
    if (points.size() == 1)
      fillRect(image, int(px(points[0].recall)) - 2, int(py(points[0].precision)) - 2, 5, 5, colour);
    char legend[64];
    std::snprintf(legend, sizeof(legend), "DEPTH %d  AP %.1f%%", results[k].depth,
                  100.0 * results[k].curve.averagePrecision);
    const int ly = top + 8 + int(k) * 12;
    if (ly + kGlyphHeight >= bottom) continue;
    fillRect(image, right - 150, ly, 14, 6, colour);
    drawText(image, right - 130, ly, legend, kBlack);
  }
  return image;
}

}  // namespace hf::eval
