#pragma once
// Mesh files through Assimp: OBJ+MTL, glTF/GLB and DAE (and whatever else Assimp
// reads), with diffuse textures (external PNG/JPEG files or embedded in GLB), base
// colour factors, vertex colours and glTF texture transforms. The scene graph is
// flattened with its node transforms. Builds without Assimp throw a clear hf::Error.

#include <filesystem>

#include "hf/synth/Mesh.h"

namespace hf::synth {

/// True when this build loads mesh files (it was built with Assimp).
bool meshFilesSupported();

/// Loads every mesh of a model file into one Mesh in the file's own units and axes
/// (normalise it with normaliseToObjectFrame). Throws hf::Error naming the file for a
/// missing or unreadable file, a file without triangles, a missing texture, or a build
/// without Assimp.
Mesh loadMeshFile(const std::filesystem::path& path);

}  // namespace hf::synth
