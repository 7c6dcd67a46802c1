#pragma once
// The engine's images as the cv::Mat inputs cv::linemod expects: colour as 8-bit BGR
// (ColorGradient), depth as 16-bit millimetres (DepthNormal), object masks as 8-bit
// 0/255. Every function copies, so the Mats own their pixels.

#include <opencv2/core.hpp>

#include <cstdint>

#include "hf/core/Image.h"
#include "hf/core/PixelTypes.h"

namespace hf::peer {

/// CV_8UC3 in OpenCV's BGR channel order.
cv::Mat bgrMat(const Image<Rgb8>& colour);
/// CV_16UC1 millimetres, 0 = no depth. `metresPerUnit` is camera.json's depth_unit_m;
/// other units than millimetres are rescaled (rounded, clamped to 65535).
cv::Mat depthMillimetresMat(const Image<std::uint16_t>& depth, double metresPerUnit = 0.001);
/// CV_8UC1: 255 where `mask` equals `id`, 0 elsewhere.
cv::Mat objectMaskMat(const Image<std::uint16_t>& mask, int id);

}  // namespace hf::peer
