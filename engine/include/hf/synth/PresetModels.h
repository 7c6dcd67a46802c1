#pragma once
// Which models a preset is rendered with: the shared models folder (given, or found as
// ../shared/data/models beside the working folder or the executable), or procedural
// models only. `hf synth`, the synthetic source and the window choose alike, so a preset
// renders the same frames whichever of them runs it.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "hf/synth/Scene.h"

namespace hf::synth {

struct PresetModelsChoice {
  /// The models folder to give PresetOptions::modelsFolder; empty: procedural models only.
  std::filesystem::path folder;
  /// The preset model files (relative to `folder`) that it lacks; their procedural
  /// stand-ins are drawn instead (worth a warning: a copy cut short, a renamed model).
  std::vector<std::filesystem::path> missingFiles;
  /// Why a folder that was found is not used (this build cannot read mesh files); empty
  /// otherwise. Appended to modelSummary()'s "procedural models".
  std::string proceduralReason;
};

/// The folders the shared models are searched from: the working folder and the
/// executable's folder.
std::vector<std::filesystem::path> defaultModelSearchStarts();

/// Chooses the models of preset `preset`. `given`: a models folder the user named (it
/// must be a folder; throws hf::Error when it is not, or when this build cannot read
/// mesh files). Otherwise the shared models are searched from defaultModelSearchStarts().
/// `proceduralOnly`, and the tiny preset (procedural by design, so unit tests never
/// depend on model files), give procedural models whatever is found.
PresetModelsChoice choosePresetModels(const std::string& preset, const std::optional<std::filesystem::path>& given,
                                      bool proceduralOnly);

/// What the frames of a scene set show: "models from DIR: 5 of 9 from files", or
/// "procedural models" followed by `proceduralReason` ("; this build has no Assimp ...").
std::string modelSummary(const SceneSet& scenes, const std::string& proceduralReason);

}  // namespace hf::synth
