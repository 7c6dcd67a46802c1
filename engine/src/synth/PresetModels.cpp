#include "hf/synth/PresetModels.h"

#include <system_error>

#include "hf/core/Error.h"
#include "hf/synth/MeshLoader.h"
#include "hf/synth/Presets.h"

namespace hf::synth {

std::vector<std::filesystem::path> defaultModelSearchStarts() {
  std::vector<std::filesystem::path> starts;
  std::error_code ec;
  const std::filesystem::path cwd = std::filesystem::current_path(ec);
  if (!ec) starts.push_back(cwd);
  const std::filesystem::path executable = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (!ec) starts.push_back(executable.parent_path());
  return starts;
}

PresetModelsChoice choosePresetModels(const std::string& preset, const std::optional<std::filesystem::path>& given,
                                      bool proceduralOnly) {
  PresetModelsChoice choice;
  if (proceduralOnly || preset == "tiny") return choice;
  if (given) {
    std::error_code ec;
    if (!std::filesystem::is_directory(*given, ec))
      throw Error("the models folder " + given->string() + " is not a folder");
  }
  const std::optional<std::filesystem::path> folder = given ? given : findSharedModels(defaultModelSearchStarts());
  if (!folder) return choice;
  // Without Assimp every role would silently fall back to its procedural stand-in while
  // the summary named the folder: asked for, that is an error; found, a note.
  if (!meshFilesSupported()) {
    if (given)
      throw Error("the models folder " + folder->string() +
                  " cannot be used: this build cannot read mesh files (built without Assimp; install "
                  "libassimp-dev and rebuild, or use procedural models)");
    choice.proceduralReason = "; this build has no Assimp to read " + folder->string();
    return choice;
  }
  choice.folder = *folder;
  choice.missingFiles = missingModelFiles(*folder);
  return choice;
}

std::string modelSummary(const SceneSet& scenes, const std::string& proceduralReason) {
  int fromFiles = 0;
  for (const auto& [name, spec] : scenes.models) fromFiles += spec.file.empty() ? 0 : 1;
  if (fromFiles == 0) return "procedural models" + proceduralReason;
  return "models from " + scenes.modelsFolder.string() + ": " + std::to_string(fromFiles) + " of " +
         std::to_string(scenes.models.size()) + " from files";
}

}  // namespace hf::synth
