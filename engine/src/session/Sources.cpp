#include "hf/session/Sources.h"

#include <algorithm>
#include <system_error>

#include "hf/core/Error.h"
#include "hf/io/TumSource.h"
#include "hf/synth/PresetModels.h"
#include "hf/synth/Presets.h"
#include "hf/synth/SyntheticSource.h"

namespace hf::session {
namespace {

constexpr const char* kSynthPrefix = "synth:";
constexpr const char* kSceneExtension = ".json";

std::string presetList() {
  std::string list;
  for (const std::string& name : synth::presetNames()) list += (list.empty() ? "" : ", ") + name;
  return list;
}

bool startsWith(const std::string& text, const std::string& prefix) { return text.rfind(prefix, 0) == 0; }

// A location split into what names the sequence set and the sequence in it.
struct SyntheticLocation {
  std::string set;       // the preset name or the scene file's path
  std::string sequence;  // empty: the first
};

SyntheticLocation splitPreset(const std::string& location) {
  const std::string rest = location.substr(std::string(kSynthPrefix).size());
  const auto slash = rest.find('/');
  if (slash == std::string::npos) return {rest, {}};
  return {rest.substr(0, slash), rest.substr(slash + 1)};
}

// "scenes/a.json" or "scenes/a.json/<sequence>" when the .json part is a file; nullopt
// for anything else.
std::optional<SyntheticLocation> splitSceneFile(const std::string& location) {
  std::error_code ec;
  const std::string extension(kSceneExtension);
  if (location.size() > extension.size() &&
      location.compare(location.size() - extension.size(), extension.size(), extension) == 0)
    return std::filesystem::is_directory(location, ec) ? std::nullopt
                                                       : std::optional(SyntheticLocation{location, {}});
  const auto at = location.rfind(extension + "/");
  if (at == std::string::npos) return std::nullopt;
  const std::string file = location.substr(0, at + extension.size());
  if (!std::filesystem::is_regular_file(file, ec)) return std::nullopt;
  return SyntheticLocation{file, location.substr(at + extension.size() + 1)};
}

std::unique_ptr<io::FrameSource> openPreset(const std::string& location, const SourceOptions& options) {
  const SyntheticLocation where = splitPreset(location);
  const auto& names = synth::presetNames();
  if (std::find(names.begin(), names.end(), where.set) == names.end())
    throw Error(location + ": unknown preset \"" + where.set + "\" (known: " + presetList() + ")");
  HF_REQUIRE((options.width == 0) == (options.height == 0),
             location + ": give the image width and height together");
  synth::PresetOptions preset;
  preset.frames = options.frames;
  preset.width = options.width;
  preset.height = options.height;
  preset.seed = options.seed;
  preset.modelsFolder = synth::choosePresetModels(where.set, options.modelsFolder, options.proceduralModels).folder;
  return synth::SyntheticSource::fromPreset(where.set, preset, where.sequence);
}

}  // namespace

io::SourceKind detectSourceKind(const std::string& location) {
  if (startsWith(location, kSynthPrefix)) return io::SourceKind::Synthetic;
  if (const auto scene = splitSceneFile(location)) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(scene->set, ec))
      throw Error("scene file " + scene->set +
                  (std::filesystem::exists(scene->set, ec) ? " is not a file" : " does not exist"));
    return io::SourceKind::Synthetic;
  }
  try {
    return io::detectSourceKind(location);
  } catch (const Error& error) {
    throw Error(std::string(error.what()) + "; or 'synth:<preset>[/<sequence>]' (presets: " + presetList() +
                ") or a scene file (.json) rendered on the fly");
  }
}

std::unique_ptr<io::FrameSource> openSource(const std::string& location, const SourceOptions& options) {
  if (detectSourceKind(location) != io::SourceKind::Synthetic) {
    io::SourceOptions ioOptions;
    ioOptions.intrinsicsFile = options.intrinsicsFile;
    return io::openFrameSource(location, ioOptions);
  }
  if (startsWith(location, kSynthPrefix)) return openPreset(location, options);
  const SyntheticLocation scene = *splitSceneFile(location);
  return synth::SyntheticSource::fromSceneFile(scene.set, scene.sequence);
}

SourceInfo describeSource(io::FrameSource& source, bool readFirstFrame) {
  SourceInfo info;
  info.location = source.location();
  info.kind = source.kind();
  info.frames = source.frameCount();
  info.intrinsics = source.intrinsics();
  info.groundTruth = source.hasGroundTruth();
  if (const auto* tum = dynamic_cast<const io::TumSource*>(&source))
    info.intrinsicsOrigin = io::toString(tum->intrinsicsOrigin());
  if (readFirstFrame) {
    info.first = source.next();
    if (info.first) info.depth = io::summarizeDepth(info.first->depth);
  }
  return info;
}

SourceInfo describeSource(const std::string& location, const SourceOptions& options) {
  const auto source = openSource(location, options);
  return describeSource(*source);
}

std::vector<std::filesystem::path> findSources(const std::filesystem::path& folder, int levels) {
  std::vector<std::filesystem::path> children, found;
  std::error_code ec;
  for (std::filesystem::directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec))
    if (it->is_directory(ec)) children.push_back(it->path());
  std::sort(children.begin(), children.end());
  for (const auto& child : children) {
    try {
      io::detectSourceKind(child.string());
      found.push_back(child);
    } catch (const Error&) {
      if (levels > 1) {
        const std::vector<std::filesystem::path> below = findSources(child, levels - 1);
        found.insert(found.end(), below.begin(), below.end());
      }
    }
  }
  return found;
}

}  // namespace hf::session
