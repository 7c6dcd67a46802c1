// hf synth --preset P --out DIR | --scene S.json --out DIR: synthetic RGB-D benchmarks
// with exact ground truth (docs/scene-format.md): a TUM sequence of Kinect-like noisy
// frames and a ground-truth dataset folder per sequence, boxes.json, camera.json and the
// scene file that reproduces the run.

#include <filesystem>
#include <optional>
#include <string>

#include "ProgressBar.h"
#include "Verb.h"
#include "hf/core/Error.h"
#include "hf/core/Progress.h"
#include "hf/core/Timing.h"
#include "hf/io/Png.h"
#include "hf/synth/ContactSheet.h"
#include "hf/synth/PresetModels.h"
#include "hf/synth/Presets.h"
#include "hf/synth/SceneFile.h"
#include "hf/synth/SyntheticSequenceWriter.h"

namespace hf::cli {
namespace {

std::string presetList() {
  std::string list;
  for (const std::string& name : synth::presetNames()) list += (list.empty() ? "" : ", ") + name;
  return list;
}

// The models of preset `preset` (synth::choosePresetModels), its errors in terms of
// --models and --procedural.
synth::PresetModelsChoice presetModels(const ParsedArgs& args, const std::string& preset) {
  std::optional<std::filesystem::path> given;
  if (auto folder = args.optionalValue("--models")) given = *folder;
  try {
    return synth::choosePresetModels(preset, given, args.flag("--procedural"));
  } catch (const Error&) {
    if (!given) throw;
    std::error_code ec;
    if (!std::filesystem::is_directory(*given, ec))
      throw UsageError("--models " + given->string() + " is not a folder");
    throw UsageError("--models " + given->string() + ": this build cannot read mesh files (built without "
                     "Assimp; install libassimp-dev and rebuild, or pass --procedural)");
  }
}

}  // namespace

void declareSynth(ArgParser& parser) {
  parser.requiredOption({"--out", "-o"}, "DIR", "the output folder (created; must be empty)")
      .option({"--preset", "-p"}, "P", "a ready-made benchmark: " + presetList())
      .option({"--scene", "-s"}, "S.json", "a scene file (docs/scene-format.md) instead of a preset")
      .group("Preset options")
      .option({"--frames", "-n"}, "N", "frames per sequence (default: the preset's)")
      .option({"--width"}, "W", "image width in pixels (default: the preset's; intrinsics scale with it)")
      .option({"--height"}, "H", "image height in pixels")
      .option({"--seed"}, "S", "seed of layouts, trajectories and noise", "1")
      .option({"--models"}, "DIR", "the 3D models folder (default: ../shared/data/models when found)")
      .flag({"--procedural"}, "use procedural models only, even when model files are found")
      .group("Output options")
      .flag({"--noisy-dataset"}, "put the sensor's noisy images in the dataset folders (default: noise-free)")
      .option({"--threads"}, "T", "PNG encoding threads per writer (0: half the cores)", "0")
      .option({"--png-level"}, "L", "zlib level of the PNGs, 0 (fastest) to 9 (smallest)", "1")
      .option({"--contact-sheet"}, "PNG", "also write a contact sheet of a few frames (sensor colour and depth, "
                                          "true depth, mask) to PNG")
      .flag({"--timings"}, "print the time of each stage")
      .epilog("Examples:\n  hf synth --preset chairs-train --out /tmp/train\n"
              "  hf synth --preset tiny --out /tmp/tiny && hf info /tmp/tiny/tum/tiny-orbit\n"
              "  hf synth --scene /tmp/tiny/scene.json --out /tmp/tiny-again");
}

int runSynth(const VerbContext& context) {
  const ParsedArgs& args = context.args;
  const bool hasPreset = args.given("--preset"), hasScene = args.given("--scene");
  if (hasPreset == hasScene) throw UsageError("give exactly one of --preset P (" + presetList() + ") and --scene S.json");

  synth::SceneSet scenes;
  std::string what;
  if (hasPreset) {
    synth::PresetOptions options;
    if (args.given("--frames")) options.frames = int(args.integer("--frames", 1, 100000));
    if (args.given("--width")) options.width = int(args.integer("--width", 8, 8192));
    if (args.given("--height")) options.height = int(args.integer("--height", 6, 8192));
    if (args.given("--width") != args.given("--height")) throw UsageError("give --width and --height together");
    options.seed = std::uint64_t(args.integer("--seed", 0));
    const synth::PresetModelsChoice models = presetModels(args, args.value("--preset"));
    options.modelsFolder = models.folder;
    // A partial folder (a copy cut short, a renamed model) would otherwise show only as a
    // lower count in the summary.
    if (!models.missingFiles.empty()) {
      const auto& missing = models.missingFiles;
      context.err << "warning: " << models.folder.string() << " lacks " << missing.size() << " of the preset's model "
                  << (missing.size() == 1 ? "file" : "files") << " (procedural stand-ins drawn):";
      for (const auto& file : missing) context.err << " " << file.string();
      context.err << "\n";
    }
    scenes = synth::makePreset(args.value("--preset"), options);
    what = "preset " + args.value("--preset") + " (" + synth::modelSummary(scenes, models.proceduralReason) + ")";
  } else {
    for (const char* option : {"--frames", "--width", "--height", "--seed", "--models", "--procedural"})
      if (args.given(option))
        throw UsageError(std::string(option) + " applies to presets; a scene file sets it itself");
    scenes = synth::readSceneFile(args.value("--scene"));
    what = "scene " + args.value("--scene");
  }

  synth::SynthOutputOptions options;
  options.writerThreads = int(args.integer("--threads", 0, 256));
  options.pngLevel = int(args.integer("--png-level", 0, 9));
  options.noisyDatasetImages = args.flag("--noisy-dataset");

  ProgressBar bar(context.err, context.terminal);
  Progress progress(bar.callback());
  StageTimings timings;
  const synth::SynthSummary summary =
      synth::writeSyntheticDataset(scenes, args.value("--out"), options, progress, &timings);
  bar.finish();
  char rate[64];
  std::snprintf(rate, sizeof rate, "%.1f s, %.1f frames/s", summary.seconds,
                summary.seconds > 0 ? double(summary.frames) / summary.seconds : 0.0);
  context.out << "wrote " << summary.frames << " frames in " << summary.sequences << " sequences of " << what
              << " to " << args.value("--out") << " (" << scenes.camera.toString() << "; " << rate << ")\n";
  if (args.flag("--timings")) context.out << timings.table();
  if (auto sheet = args.optionalValue("--contact-sheet")) {
    io::writePng(*sheet, synth::makeContactSheet(args.value("--out")), io::PngWriteOptions{9});
    context.out << "contact sheet: " << *sheet << "\n";
  }
  return 0;
}

}  // namespace hf::cli
