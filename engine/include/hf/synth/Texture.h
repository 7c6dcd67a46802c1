#pragma once
// A diffuse texture: 8-bit sRGB texels with a mipmap chain, sampled bilinearly in
// linear RGB with wrap-around addressing. The renderer picks the level from each
// pixel's footprint, which keeps far floors free of moire and the texels it reads in
// cache. Texture coordinates follow Assimp/OpenGL: (0, 0) is the
// bottom-left corner of the image, (1, 1) the top-right.

#include <Eigen/Core>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include "hf/core/Image.h"
#include "hf/core/PixelTypes.h"
#include "hf/synth/ColourSpace.h"

namespace hf::synth {

class Texture {
 public:
  /// Takes sRGB texels and builds the mipmap chain (2x2 box filter in linear light);
  /// throws hf::Error naming `name` for an empty image.
  Texture(Image<Rgb8> srgb, std::string name);

  /// Linear RGB at texture coordinates (u, v) from mipmap `level` (0 = full size,
  /// clamped to the smallest), bilinear, wrapping outside [0, 1).
  Eigen::Vector3f sample(float u, float v, int level = 0) const {
    const Level& l = levels_[std::size_t(level < 0 ? 0 : (level >= int(levels_.size()) ? int(levels_.size()) - 1 : level))];
    const SrgbTables& tables = SrgbTables::instance();
    const float x = u * float(l.width) - 0.5f;
    const float y = (1.0f - v) * float(l.height) - 0.5f;
    const float fx = std::floor(x), fy = std::floor(y);
    const float ax = x - fx, ay = y - fy;
    const int x0 = wrap(int(fx), l.width), y0 = wrap(int(fy), l.height);
    const int x1 = x0 + 1 == l.width ? 0 : x0 + 1;
    const int y1 = y0 + 1 == l.height ? 0 : y0 + 1;
    const Rgb8* row0 = l.texels.row(y0);
    const Rgb8* row1 = l.texels.row(y1);
    auto linear = [&](const Rgb8& t) {
      return Eigen::Vector3f(tables.decode(t.r), tables.decode(t.g), tables.decode(t.b));
    };
    const Eigen::Vector3f top = (1.0f - ax) * linear(row0[x0]) + ax * linear(row0[x1]);
    const Eigen::Vector3f bottom = (1.0f - ax) * linear(row1[x0]) + ax * linear(row1[x1]);
    return (1.0f - ay) * top + ay * bottom;
  }

  /// The mipmap level whose texels best match `texelsPerPixel` texels of level 0 per
  /// image pixel (log2, rounded; 0 when magnified).
  static int levelFor(float texelsPerPixel) {
    if (!(texelsPerPixel > 1.41421356f)) return 0;
    // Exponent of texelsPerPixel / sqrt(2): log2 rounded to nearest, without a libm call.
    const float scaled = texelsPerPixel * 0.70710678f;
    std::uint32_t bits;
    std::memcpy(&bits, &scaled, sizeof bits);
    return int((bits >> 23) & 0xFFu) - 127 + 1;
  }

  /// Mean linear RGB of all texels (the colour of the texture seen from afar).
  Eigen::Vector3f meanLinear() const;

  int width() const { return levels_[0].width; }
  int height() const { return levels_[0].height; }
  int levelCount() const { return int(levels_.size()); }
  const Image<Rgb8>& texels(int level = 0) const { return levels_[std::size_t(level)].texels; }
  const std::string& name() const { return name_; }

 private:
  struct Level {
    Image<Rgb8> texels;
    int width = 0, height = 0;
  };
  static int wrap(int i, int n) {
    i %= n;
    return i < 0 ? i + n : i;
  }

  std::vector<Level> levels_;
  std::string name_;
};

}  // namespace hf::synth
