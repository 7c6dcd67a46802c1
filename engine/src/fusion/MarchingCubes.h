#pragma once
// Mesh extraction from the TSDF (host memory).

#include "fusion/VolumeTypes.h"
#include "hf/core/Progress.h"
#include "hf/fusion/SurfaceMesh.h"

namespace hf::fusion::detail {

/// The zero level set of the TSDF as a shared-vertex triangle mesh in world coordinates.
/// Each cube of 8 observed voxels is split along its main diagonal into six
/// tetrahedra (the marching-cubes variant with no ambiguous cases, so the mesh is
/// watertight where observed); cubes touching an unobserved voxel are skipped.
/// Vertices sit where the TSDF interpolates linearly to zero on an edge; normals are
/// the TSDF gradient; colours the nearer voxel's colour (grey 200 without colours).
SurfaceMesh marchingCubes(const VolumeParams& volume, const TsdfVoxel* tsdf,  // [n, n, n]
                          const ColorVoxel* colors,                           // [n, n, n] or null
                          const Progress* progress);

}  // namespace hf::fusion::detail
