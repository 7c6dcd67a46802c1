#pragma once
// SyntheticSource: one sequence of a synthetic benchmark (a preset or a scene file,
// docs/scene-format.md) rendered frame by frame as a FrameSource, for demos and tests
// without files. Frames are what `hf synth` writes into tum/<scene>-<sequence>/ for the
// same scene set and seed: the sensor's noisy colour and depth (metres), the timestamp
// and groundTruthPose = T_world_camera. The sequence's world boxes (boxes.json) and the
// exact instance mask and visible objects of the last frame (the dataset folder's) are
// there too, to compare annotations with the generator's.
//
// Rendering is deterministic per frame (the noise draws from the sequence seed and the
// frame index), so seek() is free and a frame renders the same whenever it is read.

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "hf/io/FrameSource.h"
#include "hf/synth/BoxesFile.h"
#include "hf/synth/FrameSynthesizer.h"
#include "hf/synth/KinectNoiseModel.h"
#include "hf/synth/Presets.h"
#include "hf/synth/Scene.h"
#include "hf/synth/SceneBuilder.h"

namespace hf::synth {

/// A sequence of a scene set: its position over all scenes (the order hf synth writes
/// them in, which picks its seed) and its names.
struct SequenceRef {
  std::size_t ordinal = 0;  ///< over all scenes, from 0
  std::size_t scene = 0;    ///< index into SceneSet::scenes
  std::size_t sequence = 0; ///< index into that scene's sequences
  std::string folderName;   ///< "<scene>-<sequence>", the folder hf synth writes it to
};

/// Every sequence of a set, in the order hf synth writes them.
std::vector<SequenceRef> listSequences(const SceneSet& scenes);
/// The sequence named by `selector`: empty for the first, an index ("1"), a folder name
/// ("tiny-walk") or a sequence name unique in the set ("walk"). Throws hf::Error listing
/// the sequences of `what` (e.g. "preset tiny") when none matches.
SequenceRef findSequence(const SceneSet& scenes, const std::string& selector, const std::string& what);

class SyntheticSource final : public io::FrameSource {
 public:
  /// Builds the scene of `sequence` and its camera path; throws hf::Error naming the
  /// scene and sequence for a bad placement or a camera outside the room. `location`
  /// is what location() reports (e.g. "synth:tiny/tiny-walk").
  SyntheticSource(SceneSet scenes, const SequenceRef& sequence, std::string location);
  /// Sequence `selector` (see findSequence) of preset `preset`.
  static std::unique_ptr<SyntheticSource> fromPreset(const std::string& preset, const PresetOptions& options,
                                                     const std::string& selector = {});
  /// Sequence `selector` of the scene file at `path`.
  static std::unique_ptr<SyntheticSource> fromSceneFile(const std::filesystem::path& path,
                                                        const std::string& selector = {});
  ~SyntheticSource() override;

  /// Renders the frame at position() (sensor images, T_world_camera); nullopt after the last.
  std::optional<io::Frame> next() override;
  std::optional<std::int64_t> frameCount() const override { return std::int64_t(poses_.size()); }
  /// Any frame from 0 to frameCount(); throws hf::Error beyond.
  void seek(std::int64_t index) override;
  std::int64_t position() const override { return position_; }
  Intrinsics intrinsics() const override { return scenes_->camera; }
  bool hasGroundTruth() const override { return true; }
  io::SourceKind kind() const override { return io::SourceKind::Synthetic; }
  std::string location() const override { return location_; }

  /// The scene set rendered (with every default filled in).
  const SceneSet& scenes() const { return *scenes_; }
  /// The sequence rendered.
  const SequenceRef& sequence() const { return sequence_; }
  /// The annotated objects of the scene in world coordinates, as boxes.json holds them.
  const std::vector<WorldBox>& worldBoxes() const { return boxes_; }
  /// T_world_camera of every frame, as groundtruth.txt holds them.
  const std::vector<Pose>& trajectory() const { return poses_; }
  /// The last frame next() returned, noise-free render and annotation included (its
  /// instance mask is truth.instanceId, the dataset folder's mask); nullptr before one.
  const SyntheticFrame* lastFrame() const { return hasLast_ ? &frame_ : nullptr; }
  /// The exact instance mask of the last frame (0 background, else the object id).
  const Image<std::uint16_t>& lastMask() const;
  /// The objects visible in the last frame: id, class, T_camera_object and box size.
  const std::vector<io::ObjectAnnotation>& lastObjects() const;

 private:
  std::unique_ptr<SceneSet> scenes_;  // on the heap: the model library keeps its address
  SequenceRef sequence_;
  std::string location_;
  std::unique_ptr<ModelLibrary> models_;
  BuiltScene built_;
  std::vector<WorldBox> boxes_;
  std::vector<Pose> poses_;
  std::unique_ptr<KinectNoiseModel> noise_;
  double durationSeconds_ = 0.0;
  std::int64_t position_ = 0;
  SyntheticFrame frame_;
  bool hasLast_ = false;
};

}  // namespace hf::synth
