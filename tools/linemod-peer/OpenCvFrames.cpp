#include "OpenCvFrames.h"

#include <algorithm>
#include <cmath>

namespace hf::peer {

cv::Mat bgrMat(const Image<Rgb8>& colour) {
  cv::Mat bgr(colour.height(), colour.width(), CV_8UC3);
  for (int y = 0; y < colour.height(); ++y) {
    const Rgb8* in = colour.row(y);
    auto* out = bgr.ptr<cv::Vec3b>(y);
    for (int x = 0; x < colour.width(); ++x) out[x] = cv::Vec3b(in[x].b, in[x].g, in[x].r);
  }
  return bgr;
}

cv::Mat depthMillimetresMat(const Image<std::uint16_t>& depth, double metresPerUnit) {
  cv::Mat mm(depth.height(), depth.width(), CV_16UC1);
  // Millimetre files (the dataset format) are copied bit for bit.
  const bool millimetres = std::abs(metresPerUnit - 0.001) < 1e-12;
  const double scale = metresPerUnit * 1000.0;
  for (int y = 0; y < depth.height(); ++y) {
    const std::uint16_t* in = depth.row(y);
    auto* out = mm.ptr<std::uint16_t>(y);
    for (int x = 0; x < depth.width(); ++x)
      out[x] = millimetres ? in[x]
                           : std::uint16_t(std::min(65535.0, std::round(double(in[x]) * scale)));
  }
  return mm;
}

cv::Mat objectMaskMat(const Image<std::uint16_t>& mask, int id) {
  cv::Mat out(mask.height(), mask.width(), CV_8UC1);
  for (int y = 0; y < mask.height(); ++y) {
    const std::uint16_t* in = mask.row(y);
    auto* row = out.ptr<std::uint8_t>(y);
    for (int x = 0; x < mask.width(); ++x) row[x] = in[x] == id ? 255 : 0;
  }
  return out;
}

}  // namespace hf::peer
