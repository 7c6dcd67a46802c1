#include "hf/synth/SyntheticSource.h"

#include <algorithm>
#include <cctype>

#include "hf/core/Error.h"
#include "hf/synth/SceneFile.h"
#include "hf/synth/SyntheticSequenceWriter.h"
#include "hf/synth/Trajectory.h"

namespace hf::synth {
namespace {

bool isIndex(const std::string& text) {
  return !text.empty() && text.size() < 10 &&
         std::all_of(text.begin(), text.end(), [](char c) { return std::isdigit(static_cast<unsigned char>(c)); });
}

std::string sequenceList(const std::vector<SequenceRef>& sequences) {
  std::string list;
  for (const SequenceRef& s : sequences) list += (list.empty() ? "" : ", ") + s.folderName;
  return list;
}

}  // namespace

std::vector<SequenceRef> listSequences(const SceneSet& scenes) {
  std::vector<SequenceRef> sequences;
  for (std::size_t s = 0; s < scenes.scenes.size(); ++s)
    for (std::size_t q = 0; q < scenes.scenes[s].sequences.size(); ++q)
      sequences.push_back(SequenceRef{sequences.size(), s, q,
                                      sequenceFolderName(scenes.scenes[s], scenes.scenes[s].sequences[q])});
  return sequences;
}

SequenceRef findSequence(const SceneSet& scenes, const std::string& selector, const std::string& what) {
  const std::vector<SequenceRef> sequences = listSequences(scenes);
  if (sequences.empty()) throw Error(what + " has no sequences");
  const std::string known = "; its sequences are " + sequenceList(sequences) + " (or an index, 0 to " +
                            std::to_string(sequences.size() - 1) + ")";
  if (selector.empty()) return sequences.front();
  if (isIndex(selector)) {
    const std::size_t index = std::stoul(selector);
    if (index >= sequences.size())
      throw Error(what + " has no sequence " + selector + known);
    return sequences[index];
  }
  for (const SequenceRef& s : sequences)
    if (s.folderName == selector) return s;
  std::vector<SequenceRef> byName;
  for (const SequenceRef& s : sequences)
    if (scenes.scenes[s.scene].sequences[s.sequence].name == selector) byName.push_back(s);
  if (byName.size() == 1) return byName.front();
  if (byName.size() > 1)
    throw Error(what + ": sequence \"" + selector + "\" is in several scenes (" + sequenceList(byName) +
                "); name it by its folder name");
  throw Error(what + " has no sequence \"" + selector + "\"" + known);
}

SyntheticSource::SyntheticSource(SceneSet scenes, const SequenceRef& sequence, std::string location)
    : scenes_(std::make_unique<SceneSet>(std::move(scenes))), sequence_(sequence), location_(std::move(location)) {
  scenes_->camera.validate("scene camera");
  HF_REQUIRE(sequence_.scene < scenes_->scenes.size() &&
                 sequence_.sequence < scenes_->scenes[sequence_.scene].sequences.size(),
             location_ + ": no sequence " + sequence_.folderName + " in the scene set");
  const Scene& scene = scenes_->scenes[sequence_.scene];
  const SequenceSpec& spec = scene.sequences[sequence_.sequence];
  models_ = std::make_unique<ModelLibrary>(*scenes_);
  built_ = buildScene(*scenes_, scene, *models_);
  for (const PlacedObject& object : built_.objects)
    boxes_.push_back(WorldBox{object.id, object.classId, object.model, object.worldFromObject, object.size});

  // The same seed, trajectory and checks as writeSyntheticDataset, so the frames match.
  const std::string context = "scene \"" + scene.name + "\" sequence \"" + spec.name + "\"";
  const std::uint64_t seed = sequenceSeed(scenes_->seed, sequence_.ordinal);
  HF_REQUIRE(spec.durationSeconds / spec.frames >= 1e-3,
             context + ": frames must be at least 1 ms apart (duration / frames)");
  poses_ = generateTrajectory(spec.trajectory, spec.frames, spec.durationSeconds, seed, context);
  const Room& room = *built_.geometry.room();
  for (std::size_t i = 0; i < poses_.size(); ++i) {
    const Eigen::Vector3f p = poses_[i].translation();
    HF_REQUIRE(room.contains(p), context + " frame " + std::to_string(i) + ": the camera at (" +
                                     std::to_string(p.x()) + ", " + std::to_string(p.y()) + ", " +
                                     std::to_string(p.z()) + ") m is outside the room");
  }
  noise_ = std::make_unique<KinectNoiseModel>(scenes_->noise, seed);
  durationSeconds_ = spec.durationSeconds;
}

SyntheticSource::~SyntheticSource() = default;

std::unique_ptr<SyntheticSource> SyntheticSource::fromPreset(const std::string& preset, const PresetOptions& options,
                                                             const std::string& selector) {
  SceneSet scenes = makePreset(preset, options);
  const SequenceRef sequence = findSequence(scenes, selector, "preset " + preset);
  return std::make_unique<SyntheticSource>(std::move(scenes), sequence, "synth:" + preset + "/" + sequence.folderName);
}

std::unique_ptr<SyntheticSource> SyntheticSource::fromSceneFile(const std::filesystem::path& path,
                                                                const std::string& selector) {
  SceneSet scenes = readSceneFile(path);
  const SequenceRef sequence = findSequence(scenes, selector, "scene file " + path.string());
  return std::make_unique<SyntheticSource>(std::move(scenes), sequence, path.string());
}

std::optional<io::Frame> SyntheticSource::next() {
  if (position_ >= std::int64_t(poses_.size())) return std::nullopt;
  const double t = double(position_) * durationSeconds_ / double(poses_.size());
  const Pose& worldFromCamera = poses_[std::size_t(position_)];
  synthesizeFrame(built_, scenes_->camera, *noise_, worldFromCamera, position_, t, frame_);
  hasLast_ = true;
  io::Frame frame;
  frame.index = position_;
  frame.timestamp = t;
  frame.color = frame_.sensorColour;
  frame.depth = frame_.sensorDepth;
  frame.groundTruthPose = worldFromCamera;
  ++position_;
  return frame;
}

void SyntheticSource::seek(std::int64_t index) {
  if (index < 0 || index > std::int64_t(poses_.size()))
    throw Error("cannot seek in " + location_ + " to frame " + std::to_string(index) + ": it has " +
                std::to_string(poses_.size()) + " frames");
  position_ = index;
}

const Image<std::uint16_t>& SyntheticSource::lastMask() const {
  HF_REQUIRE(hasLast_, location_ + ": no frame has been read yet, so there is no mask");
  return frame_.truth.instanceId;
}

const std::vector<io::ObjectAnnotation>& SyntheticSource::lastObjects() const {
  HF_REQUIRE(hasLast_, location_ + ": no frame has been read yet, so there are no objects");
  return frame_.visibleObjects;
}

}  // namespace hf::synth
