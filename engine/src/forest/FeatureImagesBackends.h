#pragma once
// Backend entry points of the feature planes; pointers in the backend's memory.

#include <cstdint>

#include "hf/core/Image.h"
#include "hf/core/PixelTypes.h"

namespace hf::forest::detail {

/// The CPU writes the interleaved layout, CUDA the planar one (PlaneLayout).
void featurePlanesCpu(const Rgb8* color, const float* depthIn, float* depthOut, std::uint32_t* planes,
                      const float* linear, int w, int h, bool lab, bool fill);
/// pixelColour ([3, h, w], or null): also the colour planes' per-pixel values
/// (FeatureImagesView::pixelColour).
void featurePlanesCuda(const Rgb8* color, const float* depthIn, float* depthOut, std::uint32_t* planes,
                       const float* linear, int w, int h, bool lab, bool fill, std::int16_t* pixelColour = nullptr);
/// The 256-entry sRGB → linear table the CIELab conversion uses (host memory).
const float* srgbLinearTable();
/// depthMetresFromMillimetres into `out` (resized; its memory is reused when the size matches).
void depthMetresInto(const Image<std::uint16_t>& depthMm, double metresPerUnit, Image<float>& out);

}  // namespace hf::forest::detail
