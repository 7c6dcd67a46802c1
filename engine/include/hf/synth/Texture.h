#pragma once
// A diffuse texture: 8-bit sRGB texels sampled bilinearly in linear RGB with
// wrap-around addressing. Texture coordinates follow Assimp/OpenGL: (0, 0) is the
// bottom-left corner of the image, (1, 1) the top-right.

#include <Eigen/Core>
#include <cmath>
#include <string>

#include "hf/core/Image.h"
#include "hf/core/PixelTypes.h"
#include "hf/synth/ColourSpace.h"

namespace hf::synth {

class Texture {
 public:
  /// Takes sRGB texels; throws hf::Error naming `name` for an empty image.
  Texture(Image<Rgb8> srgb, std::string name);

  /// Linear RGB at texture coordinates (u, v), bilinear, wrapping outside [0, 1).
  Eigen::Vector3f sample(float u, float v) const {
    const SrgbTables& tables = SrgbTables::instance();
    const float x = u * float(width_) - 0.5f;
    const float y = (1.0f - v) * float(height_) - 0.5f;
    const float fx = std::floor(x), fy = std::floor(y);
    const float ax = x - fx, ay = y - fy;
    const int x0 = wrap(int(fx), width_), y0 = wrap(int(fy), height_);
    const int x1 = x0 + 1 == width_ ? 0 : x0 + 1;
    const int y1 = y0 + 1 == height_ ? 0 : y0 + 1;
    const Rgb8* row0 = texels_.row(y0);
    const Rgb8* row1 = texels_.row(y1);
    auto linear = [&](const Rgb8& t) {
      return Eigen::Vector3f(tables.decode(t.r), tables.decode(t.g), tables.decode(t.b));
    };
    const Eigen::Vector3f top = (1.0f - ax) * linear(row0[x0]) + ax * linear(row0[x1]);
    const Eigen::Vector3f bottom = (1.0f - ax) * linear(row1[x0]) + ax * linear(row1[x1]);
    return (1.0f - ay) * top + ay * bottom;
  }

  /// Mean linear RGB of all texels (the colour of the texture seen from afar).
  Eigen::Vector3f meanLinear() const;

  int width() const { return width_; }
  int height() const { return height_; }
  const Image<Rgb8>& texels() const { return texels_; }
  const std::string& name() const { return name_; }

 private:
  static int wrap(int i, int n) {
    i %= n;
    return i < 0 ? i + n : i;
  }

  Image<Rgb8> texels_;
  int width_ = 0, height_ = 0;
  std::string name_;
};

}  // namespace hf::synth
