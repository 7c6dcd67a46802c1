#pragma once
// Procedural diffuse textures for rooms and procedural models: wood grain, floor
// planks, plaster, carpet, tiles, fabric, checker. Each is tileable (wraps seamlessly)
// and a pure function of (kind, base colour, seed, size), drawn with CounterRng.

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "hf/synth/Texture.h"

namespace hf::synth {

/// Names accepted by makeProceduralTexture, in documentation order.
const std::vector<std::string>& proceduralTextureNames();
/// True when `name` is one of proceduralTextureNames().
bool isProceduralTexture(const std::string& name);

/// A square tileable texture of `size` texels around `baseColour` (sRGB in [0, 1]);
/// throws hf::Error for an unknown kind, listing the known ones.
std::shared_ptr<const Texture> makeProceduralTexture(const std::string& kind, const Eigen::Vector3f& baseColour,
                                                     std::uint64_t seed, int size = 256);

}  // namespace hf::synth
