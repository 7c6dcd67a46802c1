#pragma once
// Scene files (JSON, docs/scene-format.md): parsing with errors that name the file and
// the field ("scene.json: field "scenes[0].objects[1].pose[3]" must be a finite number"),
// and writing, so that a preset or a scene with every default spelled out can be
// saved, edited and run again with identical results.

#include <filesystem>
#include <string>
#include <string_view>

#include "hf/synth/Scene.h"

namespace hf::synth {

/// Parses scene-file text; `name` starts every error; relative paths are resolved
/// against `folder` (the scene file's folder). Checks that model files exist, that
/// model references, ids and names are valid, and that poses are finite.
SceneSet parseSceneJson(std::string_view text, const std::string& name, const std::filesystem::path& folder);
/// Reads and parses a scene file; errors name the file.
SceneSet readSceneFile(const std::filesystem::path& path);
/// The scene set as scene-file JSON (every field written, paths absolute).
std::string sceneToJson(const SceneSet& scenes);

}  // namespace hf::synth
