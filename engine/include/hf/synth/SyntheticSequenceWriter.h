#pragma once
// Generates a whole synthetic benchmark into a folder (docs/scene-format.md, "Output"):
//
//   OUT/scene.json                  the scene set with every default spelled out
//   OUT/camera.json                 the intrinsics
//   OUT/tum/<scene>-<sequence>/     TUM RGB-D: the sensor's noisy frames, rgb.txt, depth.txt,
//                                   groundtruth.txt (T_world_camera), camera.json, boxes.json
//   OUT/dataset/<scene>-<sequence>/ dataset folder (docs/architecture.md): colour, depth (mm), instance
//                                   mask and per-frame JSON of the visible objects
//
// OUT/dataset is a folder of dataset folders, so it is itself a dataset.

#include <cstdint>
#include <filesystem>
#include <string>

#include "hf/core/Progress.h"
#include "hf/core/Timing.h"
#include "hf/synth/Scene.h"

namespace hf::synth {

struct SynthOutputOptions {
  int writerThreads = 0;  ///< PNG encoding threads per writer; 0: half the cores (at least 1)
  int pngLevel = 1;       ///< zlib level 0..9
  /// Images in the dataset folders: the noise-free render (default) or the sensor's
  /// noisy frames. Masks, depth edges and poses are exact either way.
  bool noisyDatasetImages = false;
};

struct SynthSummary {
  std::size_t sequences = 0;
  std::int64_t frames = 0;
  double seconds = 0.0;
};

/// The 64-bit seed of the n-th sequence (over all scenes) of a set with `seed`.
std::uint64_t sequenceSeed(std::uint64_t seed, std::size_t ordinal);

/// Renders every sequence into `out` (created; must be empty or absent). Reports
/// progress per frame and stops with hf::Cancelled when asked; stage times go to
/// `timings` when given. Throws hf::Error naming the scene, sequence and frame on
/// failure (e.g. a camera outside the room).
SynthSummary writeSyntheticDataset(const SceneSet& scenes, const std::filesystem::path& out,
                                   const SynthOutputOptions& options, const Progress& progress,
                                   StageTimings* timings = nullptr);

}  // namespace hf::synth
