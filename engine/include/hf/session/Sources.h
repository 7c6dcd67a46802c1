#pragma once
// Opening and describing sources by location, for the window and the CLI alike. A
// location is any of:
//
//   a folder or file io::openFrameSource opens   TUM, 7-Scenes or dataset folder, .oni file
//   openni                                        the first live OpenNI2 device
//   openni:<uri>                                  the device with that URI (listOpenNIDevices)
//   synth:<preset>[/<sequence>]                   a preset rendered on the fly (synth::SyntheticSource);
//                                                 sequence by folder name, name or index (default: the first)
//   <scene>.json[/<sequence>]                     a scene file (docs/scene-format.md), likewise
//
// describeSource() says what a source holds (what `hf info` prints); findSources() lists
// the sources inside a folder that is not one itself, such as the output of `hf synth`.

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "hf/core/Intrinsics.h"
#include "hf/io/DepthSummary.h"
#include "hf/io/FrameSource.h"
#include "hf/io/OpenNISource.h"

namespace hf::session {

struct SourceOptions {
  /// Intrinsics file for TUM folders (a camera.json, or fx fy cx cy on one line); empty:
  /// camera.json in the folder if present, else the fr1/fr2/fr3 default from the folder name.
  std::string intrinsicsFile;
  /// Presets (synth:<preset>): the seed of layouts, trajectories and noise, as hf synth's.
  std::uint64_t seed = 1;
  /// Presets: frames per sequence; 0: the preset's default.
  int frames = 0;
  /// Presets: image size in pixels (intrinsics scale with it); 0 x 0: the preset's default.
  int width = 0, height = 0;
  /// Presets: the models folder; nullopt: the shared models when found (synth::choosePresetModels).
  std::optional<std::filesystem::path> modelsFolder;
  /// Presets: procedural models only, even when model files are found.
  bool proceduralModels = false;
};

/// The kind of source `location` names, without opening it; throws hf::Error listing
/// every form above when it is none.
io::SourceKind detectSourceKind(const std::string& location);

/// Opens the source at `location` (any form above). Throws hf::Error naming the location
/// and the problem: no such file, an unknown preset (listing the presets), a sequence
/// the preset or scene file lacks (listing its sequences), no such OpenNI2 device.
std::unique_ptr<io::FrameSource> openSource(const std::string& location, const SourceOptions& options = {});

/// What a source holds, as `hf info` shows it.
struct SourceInfo {
  std::string location;                ///< as the source reports it
  io::SourceKind kind = io::SourceKind::Tum;
  std::optional<std::int64_t> frames;  ///< nullopt: live
  Intrinsics intrinsics;
  std::string intrinsicsOrigin;        ///< where a TUM folder's intrinsics came from; empty for other kinds
  bool groundTruth = false;            ///< frames carry T_world_camera
  std::optional<io::Frame> first;      ///< the first frame, when read and the source has one
  io::DepthSummary depth;              ///< of the first frame's depth (metres); all zero without one
};

/// Describes an open source; with `readFirstFrame` it reads the next frame (the first,
/// for a source just opened) for `first` and `depth`, which advances the source.
SourceInfo describeSource(io::FrameSource& source, bool readFirstFrame = true);
/// Opens `location` and describes it, first frame included.
SourceInfo describeSource(const std::string& location, const SourceOptions& options = {});

/// The sources below `folder` (folders only; a source is not searched inside), searched
/// `levels` deep, in name order. Empty when there is none.
std::vector<std::filesystem::path> findSources(const std::filesystem::path& folder, int levels = 2);

}  // namespace hf::session
