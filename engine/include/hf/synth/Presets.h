#pragma once
// Ready-made benchmarks (docs/scene-format.md, "Presets"):
//   chairs-train  three chair classes, each alone and unoccluded in two rooms, recorded
//                 by the thesis protocol (4 quadrants x near/far): 2 x 3 x 8 = 48 sequences
//   chairs-test   a third room, eight sequences: the first two with several class-1
//                 chairs only, the rest mixing classes, with partial occlusions and clutter
//   tiny          one small room, two chairs, two 3-frame sequences at 80 x 60 (unit tests)
// With a models folder (../shared/data/models) the chairs and much of the furniture are
// the real models; without one every model is procedural.

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "hf/synth/Scene.h"

namespace hf::synth {

struct PresetOptions {
  int frames = 0;                     ///< frames per sequence; 0: the preset's default
  int width = 0, height = 0;          ///< image size; 0: the preset's default (intrinsics scaled)
  std::uint64_t seed = 1;
  std::filesystem::path modelsFolder; ///< the shared models folder; empty: procedural models only
};

/// The preset names, in documentation order.
const std::vector<std::string>& presetNames();
/// Frames per sequence of a preset by default.
int presetDefaultFrames(const std::string& name);
/// The scene set of a preset; throws hf::Error for an unknown name (listing the known
/// ones) or bad options.
SceneSet makePreset(const std::string& name, const PresetOptions& options);

/// The presets' model files (relative to a models folder) that `modelsFolder` lacks: the
/// roles that fall back to their procedural stand-ins even with the folder given.
std::vector<std::filesystem::path> missingModelFiles(const std::filesystem::path& modelsFolder);

/// The first `<folder>/../shared/data/models` that exists, for `folder` and each of
/// its ancestors, over all start folders; nullopt when there is none.
std::optional<std::filesystem::path> findSharedModels(const std::vector<std::filesystem::path>& startFolders);

}  // namespace hf::synth
