#include "ui/views/ImageConversion.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>

namespace hf::ui {

QImage toQImage(const Image<Rgb8>& image) {
  QImage result(image.width(), image.height(), QImage::Format_RGB888);
  for (int y = 0; y < image.height(); ++y)
    std::memcpy(result.scanLine(y), image.row(y), std::size_t(image.width()) * sizeof(Rgb8));
  return result;
}

QColor depthColour(float t) {
  // Piecewise-linear "turbo"-like ramp: red (near) through yellow, green, cyan to blue.
  static const std::array<std::array<float, 3>, 6> stops{{{0.70f, 0.02f, 0.02f},
                                                          {0.98f, 0.55f, 0.10f},
                                                          {0.85f, 0.90f, 0.20f},
                                                          {0.25f, 0.85f, 0.45f},
                                                          {0.15f, 0.60f, 0.90f},
                                                          {0.20f, 0.20f, 0.60f}}};
  t = std::clamp(t, 0.0f, 1.0f) * float(stops.size() - 1);
  const int i = std::min(int(t), int(stops.size()) - 2);
  const float f = t - float(i);
  auto mix = [&](int c) { return int(std::lround(255.0f * (stops[i][c] * (1 - f) + stops[i + 1][c] * f))); };
  return QColor(mix(0), mix(1), mix(2));
}

QImage depthToQImage(const Image<float>& depth, float nearMetres, float farMetres) {
  QImage result(depth.width(), depth.height(), QImage::Format_RGB888);
  const float span = std::max(farMetres - nearMetres, 1e-3f);
  for (int y = 0; y < depth.height(); ++y) {
    uchar* out = result.scanLine(y);
    for (int x = 0; x < depth.width(); ++x) {
      const float z = depth(x, y);
      QColor c = Qt::black;
      if (z > 0.0f && std::isfinite(z)) c = depthColour((z - nearMetres) / span);
      out[3 * x] = uchar(c.red());
      out[3 * x + 1] = uchar(c.green());
      out[3 * x + 2] = uchar(c.blue());
    }
  }
  return result;
}

QColor objectColour(int id) {
  if (id <= 0) return Qt::black;
  // Golden-angle hues: neighbouring ids differ strongly.
  const int hue = int(std::lround(std::fmod(double(id) * 137.508, 360.0)));
  return QColor::fromHsv(hue, 220, 255);
}

QImage maskOverlay(const Image<Rgb8>& color, const Image<std::uint16_t>& mask, float opacity) {
  const bool withColour = color.sameSize(mask);
  QImage result(mask.width(), mask.height(), QImage::Format_RGB888);
  const float a = std::clamp(opacity, 0.0f, 1.0f);
  for (int y = 0; y < mask.height(); ++y) {
    uchar* out = result.scanLine(y);
    for (int x = 0; x < mask.width(); ++x) {
      const Rgb8 base = withColour ? color(x, y) : Rgb8{};
      float r = base.r, g = base.g, b = base.b;
      if (const int id = mask(x, y)) {
        const QColor c = objectColour(id);
        r = r * (1 - a) + float(c.red()) * a;
        g = g * (1 - a) + float(c.green()) * a;
        b = b * (1 - a) + float(c.blue()) * a;
      }
      out[3 * x] = uchar(std::lround(r));
      out[3 * x + 1] = uchar(std::lround(g));
      out[3 * x + 2] = uchar(std::lround(b));
    }
  }
  return result;
}

}  // namespace hf::ui
