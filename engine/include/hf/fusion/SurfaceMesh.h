#pragma once
// SurfaceMesh: the zero level set of the TSDF as triangles (marching cubes), in world
// coordinates (metres), with per-vertex normals and colours; binary PLY export.

#include <array>
#include <cstdint>
#include <filesystem>
#include <vector>

#include "hf/core/PixelTypes.h"
#include "hf/fusion/Float3.h"

namespace hf::fusion {

struct SurfaceMesh {
  std::vector<Float3> positions;  ///< world frame, metres
  std::vector<Float3> normals;    ///< unit, pointing out of the surface (towards free space)
  std::vector<Rgb8> colors;       ///< grey (200) without a colour volume
  std::vector<std::array<std::uint32_t, 3>> triangles;  ///< counter-clockwise seen from outside
};

/// Writes a binary little-endian PLY (float x y z nx ny nz, uchar red green blue; int
/// vertex_indices) atomically; throws hf::Error naming the file.
void writePlyBinary(const std::filesystem::path& path, const SurfaceMesh& mesh);

}  // namespace hf::fusion
