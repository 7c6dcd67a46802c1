#include "hf/synth/Texture.h"

#include "hf/core/Error.h"

namespace hf::synth {

Texture::Texture(Image<Rgb8> srgb, std::string name)
    : texels_(std::move(srgb)), width_(texels_.width()), height_(texels_.height()), name_(std::move(name)) {
  HF_REQUIRE(!texels_.empty(), "texture " + name_ + " has no texels");
}

Eigen::Vector3f Texture::meanLinear() const {
  const SrgbTables& tables = SrgbTables::instance();
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (int y = 0; y < height_; ++y)
    for (const Rgb8* t = texels_.row(y); t != texels_.row(y) + width_; ++t)
      sum += Eigen::Vector3d(tables.decode(t->r), tables.decode(t->g), tables.decode(t->b));
  return (sum / double(texels_.pixelCount())).cast<float>();
}

}  // namespace hf::synth
