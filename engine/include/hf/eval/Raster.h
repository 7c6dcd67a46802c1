#pragma once
// A small rasteriser for report plots and detection overlays: clipped lines, filled
// rectangles and text in a built-in 5x7 pixel font (digits, letters — lower case is
// drawn as upper case — and . , % : = - / ( ) #). Draws into an Image<Rgb8>; anything
// outside the image is clipped.

#include <string_view>

#include "hf/core/Image.h"
#include "hf/core/PixelTypes.h"

namespace hf::eval {

/// A line from (x0, y0) to (x1, y1) in pixel coordinates, `thickness` pixels wide.
void drawLine(Image<Rgb8>& image, float x0, float y0, float x1, float y1, Rgb8 colour, int thickness = 1);
/// The pixels [x, x + w) x [y, y + h).
void fillRect(Image<Rgb8>& image, int x, int y, int w, int h, Rgb8 colour);
/// Text with its top-left corner at (x, y), each font pixel `scale` x `scale`; unknown
/// characters are drawn as a hollow box.
void drawText(Image<Rgb8>& image, int x, int y, std::string_view text, Rgb8 colour, int scale = 1);
/// Width in pixels of `text` as drawText draws it.
int textWidth(std::string_view text, int scale = 1);
inline constexpr int kGlyphHeight = 7;

}  // namespace hf::eval
