#pragma once
// Engine images as QImages for painting: colour as is, depth through a colour map over a
// metric range, masks as a colour per object blended over the frame.

#include <QColor>
#include <QImage>
#include <cstdint>

#include "hf/core/Image.h"
#include "hf/core/PixelTypes.h"

namespace hf::ui {

/// A deep copy of an RGB image (QImage::Format_RGB888).
QImage toQImage(const Image<Rgb8>& image);
/// Depth (metres, 0 = none) mapped from `nearMetres` (warm) to `farMetres` (cold); no
/// depth is black.
QImage depthToQImage(const Image<float>& depth, float nearMetres, float farMetres);
/// The colour of one value in [0, 1] of the depth colour map (a perceptual rainbow).
QColor depthColour(float t);
/// A distinct colour per object id (id 0: none), the same in every view.
QColor objectColour(int id);
/// `color` with each labelled pixel of `mask` blended towards its object's colour by
/// `opacity` in [0, 1]; an empty colour image gives the mask on black.
QImage maskOverlay(const Image<Rgb8>& color, const Image<std::uint16_t>& mask, float opacity);

}  // namespace hf::ui
