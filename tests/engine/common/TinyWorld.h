#pragma once
// A tiny synthetic world for detection tests: the `tiny` preset (two chairs in a small
// room, two sequences) at 160×120 and a forest trained on it, made once per test process
// (suite fixture) and kept in memory and as tree files.

#include <filesystem>
#include <string>
#include <vector>

#include "TestSupport.h"
#include "hf/core/Progress.h"
#include "hf/forest/ForestFile.h"
#include "hf/forest/Trainer.h"
#include "hf/synth/Presets.h"
#include "hf/synth/SyntheticSequenceWriter.h"

namespace hf::test {

struct TinyWorld {
  std::filesystem::path dataset;  ///< the dataset folder (a folder of the two sequences)
  std::filesystem::path forest;   ///< tree-<n>.json.gz of `trees`
  std::vector<forest::Tree> trees;
};

/// Writes the `tiny` preset with `frames` per sequence into processTempDir(name) and
/// trains a forest on it with `parameters` on the CPU.
inline TinyWorld makeTinyWorld(const std::string& name, int frames, const forest::TrainingParameters& parameters) {
  TinyWorld world;
  const std::filesystem::path root = processTempDir(name);
  std::filesystem::remove_all(root);
  synth::PresetOptions preset;
  preset.frames = frames;
  preset.width = 160;
  preset.height = 120;
  synth::SynthOutputOptions output;
  output.writerThreads = 1;
  synth::writeSyntheticDataset(synth::makePreset("tiny", preset), root / "synth", output, Progress());
  world.dataset = root / "synth" / "dataset";
  world.trees = forest::trainForest(world.dataset, parameters, Device::cpu());
  world.forest = root / "forest";
  forest::writeForest(world.forest, world.trees);
  return world;
}

}  // namespace hf::test
