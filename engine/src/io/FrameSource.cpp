#include "hf/io/FrameSource.h"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <system_error>

#include "hf/core/Error.h"
#include "hf/io/DatasetReader.h"
#include "hf/io/DatasetSource.h"
#include "hf/io/OpenNISource.h"
#include "hf/io/SevenScenesSource.h"
#include "hf/io/TumSource.h"

namespace hf::io {
namespace {

constexpr const char* kExpected =
    "expected a TUM folder (rgb.txt), a 7-Scenes folder (frame-*.pose.txt), a dataset folder "
    "(camera.json + frame-*.json, or a folder of such folders), an .oni file, 'openni' for the first live device "
    "or 'openni:<uri>' for a given one";

bool endsWithOni(const std::string& location) {
  if (location.size() < 4) return false;
  std::string extension = location.substr(location.size() - 4);
  for (char& c : extension) c = char(std::tolower(static_cast<unsigned char>(c)));
  return extension == ".oni";
}

}  // namespace

std::string toString(SourceKind kind) {
  switch (kind) {
    case SourceKind::Tum: return "tum";
    case SourceKind::SevenScenes: return "7scenes";
    case SourceKind::Dataset: return "dataset";
    case SourceKind::Oni: return "oni";
    case SourceKind::OpenNIDevice: return "openni";
    case SourceKind::Synthetic: return "synthetic";
  }
  return "unknown";
}

FrameRead FrameSource::read(std::chrono::milliseconds) {
  FrameRead result;
  result.frame = next();
  result.status = result.frame ? ReadStatus::Frame : ReadStatus::End;
  return result;
}

SourceKind detectSourceKind(const std::string& location) {
  if (location == "openni" || location.rfind("openni:", 0) == 0) return SourceKind::OpenNIDevice;
  const std::filesystem::path path(location);
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw Error("'" + location + "' does not exist; " + kExpected);
  if (endsWithOni(location) && std::filesystem::is_regular_file(path, ec)) return SourceKind::Oni;
  if (std::filesystem::is_directory(path, ec)) {
    if (std::filesystem::exists(path / "rgb.txt", ec)) return SourceKind::Tum;
    if (SevenScenesSource::isSevenScenesFolder(path)) return SourceKind::SevenScenes;
    if (DatasetReader::isDataset(path)) return SourceKind::Dataset;
  }
  throw Error("'" + location + "' is not an RGB-D source: " + kExpected);
}

std::unique_ptr<FrameSource> openFrameSource(const std::string& location, const SourceOptions& options) {
  switch (detectSourceKind(location)) {
    case SourceKind::Tum: return std::make_unique<TumSource>(location, options);
    case SourceKind::SevenScenes: return std::make_unique<SevenScenesSource>(location);
    case SourceKind::Dataset: return std::make_unique<DatasetSource>(location);
    case SourceKind::Oni:
    case SourceKind::OpenNIDevice: return openOpenNISource(location);
    case SourceKind::Synthetic: break;  // rendered by hf::synth (session::openSource)
  }
  throw Error("'" + location + "' is not an RGB-D source: " + kExpected);
}

}  // namespace hf::io
