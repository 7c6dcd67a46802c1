#include "hf/synth/Texture.h"

#include <algorithm>

#include "hf/core/Error.h"

namespace hf::synth {

Texture::Texture(Image<Rgb8> srgb, std::string name) : name_(std::move(name)) {
  HF_REQUIRE(!srgb.empty(), "texture " + name_ + " has no texels");
  const int width = srgb.width(), height = srgb.height();
  levels_.push_back(Level{std::move(srgb), width, height});
  const SrgbTables& tables = SrgbTables::instance();
  while (levels_.back().width > 1 || levels_.back().height > 1) {
    const Level& fine = levels_.back();
    const int w = std::max(1, fine.width / 2), h = std::max(1, fine.height / 2);
    Image<Rgb8> coarse(w, h);
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        Eigen::Vector3f sum = Eigen::Vector3f::Zero();
        for (int dy = 0; dy < 2; ++dy)
          for (int dx = 0; dx < 2; ++dx) {
            const Rgb8& t = fine.texels(std::min(2 * x + dx, fine.width - 1), std::min(2 * y + dy, fine.height - 1));
            sum += Eigen::Vector3f(tables.decode(t.r), tables.decode(t.g), tables.decode(t.b));
          }
        sum *= 0.25f;
        coarse(x, y) = Rgb8{tables.encode(sum.x()), tables.encode(sum.y()), tables.encode(sum.z())};
      }
    levels_.push_back(Level{std::move(coarse), w, h});
  }
}

Eigen::Vector3f Texture::meanLinear() const {
  const SrgbTables& tables = SrgbTables::instance();
  const Image<Rgb8>& texels = levels_[0].texels;
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (int y = 0; y < texels.height(); ++y)
    for (const Rgb8* t = texels.row(y); t != texels.row(y) + texels.width(); ++t)
      sum += Eigen::Vector3d(tables.decode(t->r), tables.decode(t->g), tables.decode(t->b));
  return (sum / double(texels.pixelCount())).cast<float>();
}

}  // namespace hf::synth
