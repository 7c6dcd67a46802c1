#include "hf/detect/Overlay.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "hf/core/Error.h"
#include "hf/eval/Raster.h"

namespace hf::detect {

Rgb8 classColour(int classId) {
  static constexpr Rgb8 kColours[] = {{200, 200, 200}, {255, 60, 60},  {60, 220, 60}, {70, 130, 255},
                                      {255, 200, 40},  {220, 80, 220}, {40, 220, 220}};
  return kColours[std::size_t(std::max(classId, 0)) % std::size(kColours)];
}

std::vector<Eigen::Vector3f> boxCorners(const Detection& detection) {
  const Eigen::Matrix3f rotation = detection.orientation.normalized().toRotationMatrix();
  std::vector<Eigen::Vector3f> corners;
  for (int k = 0; k < 8; ++k) {
    const Eigen::Vector3f local((k & 1) ? 0.5f : -0.5f, (k & 2) ? 0.5f : -0.5f, (k & 4) ? 0.5f : -0.5f);
    corners.push_back(detection.centre + rotation * local.cwiseProduct(detection.size));
  }
  return corners;
}

Image<Rgb8> renderDetectionOverlay(const Image<Rgb8>& colour, const std::vector<Detection>& detections,
                                   const Intrinsics& camera) {
  Image<Rgb8> image = colour;
  constexpr float kNear = 0.05f;
  for (const Detection& d : detections) {
    const Rgb8 c = classColour(d.classId);
    const std::vector<Eigen::Vector3f> corners = boxCorners(d);
    for (int a = 0; a < 8; ++a)
      for (int bit = 0; bit < 3; ++bit) {
        const int b = a | (1 << bit);
        if (b == a) continue;
        if (corners[a].z() < kNear || corners[b].z() < kNear) continue;
        float ua, va, ub, vb;
        camera.project(corners[a].x(), corners[a].y(), corners[a].z(), ua, va);
        camera.project(corners[b].x(), corners[b].y(), corners[b].z(), ub, vb);
        eval::drawLine(image, ua, va, ub, vb, c, 2);
      }
    if (d.centre.z() > kNear) {
      float u, v;
      camera.project(d.centre.x(), d.centre.y(), d.centre.z(), u, v);
      eval::fillRect(image, int(u) - 2, int(v) - 2, 5, 5, c);
      char label[48];
      std::snprintf(label, sizeof(label), "C%d %.2f", d.classId, double(d.score));
      eval::drawText(image, int(u) + 5, int(v) - 10, label, c);
    }
  }
  return image;
}

namespace {

/// `sum` ([h, w]) as a heat map normalised to its maximum, `scale` pixels per value.
Image<Rgb8> heatMap(const std::vector<double>& sum, int w, int h, int scale) {
  HF_REQUIRE(scale >= 1, "Hough projection: the scale must be >= 1");
  const double peak = sum.empty() ? 0.0 : *std::max_element(sum.begin(), sum.end());
  Image<Rgb8> image(w * scale, h * scale);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const double t = peak > 0.0 ? std::sqrt(sum[std::size_t(y) * w + x] / peak) : 0.0;
      // black → red → yellow → white
      const auto ramp = [t](double from) { return std::uint8_t(std::clamp(3.0 * t - from, 0.0, 1.0) * 255.0); };
      eval::fillRect(image, x * scale, y * scale, scale, scale, Rgb8{ramp(0.0), ramp(1.0), ramp(2.0)});
    }
  return image;
}

/// The space's cell masses summed along one axis, in double.
std::vector<double> projectedSums(const HoughSpace& space, HoughView view) {
  const HoughGeometry& g = space.geometry;
  HF_REQUIRE(std::int64_t(space.mass.size()) == g.cellCount(), "Hough projection: the space has the wrong size");
  const bool alongZ = view == HoughView::AlongZ;
  const int w = g.nx, h = alongZ ? g.ny : g.nz;
  std::vector<double> sum(std::size_t(w) * h, 0.0);
  for (int iz = 0; iz < g.nz; ++iz)
    for (int iy = 0; iy < g.ny; ++iy)
      for (int ix = 0; ix < g.nx; ++ix)
        sum[std::size_t(alongZ ? iy : iz) * w + ix] += space.mass[std::size_t(cellIndex(g, ix, iy, iz))];
  return sum;
}

}  // namespace

HoughProjection projectHoughSpace(const HoughSpace& space, HoughView view) {
  const std::vector<double> sum = projectedSums(space, view);
  HoughProjection projection;
  projection.view = view;
  projection.geometry = space.geometry;
  projection.width = space.geometry.nx;
  projection.height = view == HoughView::AlongZ ? space.geometry.ny : space.geometry.nz;
  projection.totalVotes = space.totalVotes;
  projection.mass.assign(sum.begin(), sum.end());
  return projection;
}

Image<Rgb8> renderHoughProjection(const HoughSpace& space, int scale, HoughView view) {
  HF_REQUIRE(scale >= 1, "Hough projection: the scale must be >= 1");
  const bool alongZ = view == HoughView::AlongZ;
  return heatMap(projectedSums(space, view), space.geometry.nx, alongZ ? space.geometry.ny : space.geometry.nz, scale);
}

Image<Rgb8> renderHoughProjection(const HoughProjection& projection, int scale) {
  HF_REQUIRE(projection.width >= 0 && projection.height >= 0 &&
                 projection.mass.size() == std::size_t(projection.width) * std::size_t(projection.height),
             "Hough projection: " + std::to_string(projection.mass.size()) + " values for " +
                 std::to_string(projection.width) + "x" + std::to_string(projection.height) + " pixels");
  const std::vector<double> sum(projection.mass.begin(), projection.mass.end());
  return heatMap(sum, projection.width, projection.height, scale);
}

}  // namespace hf::detect
