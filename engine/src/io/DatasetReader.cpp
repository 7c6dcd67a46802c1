#include "hf/io/DatasetReader.h"

#include <algorithm>
#include <system_error>

#include "DatasetFileNames.h"
#include "hf/core/Error.h"
#include "hf/io/CameraFile.h"
#include "hf/io/ObjectAnnotationJson.h"
#include "hf/io/Png.h"

namespace hf::io {
namespace {

std::vector<std::int64_t> listFrames(const std::filesystem::path& folder) {
  std::vector<std::int64_t> indices;
  std::error_code ec;
  for (std::filesystem::directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec)) {
    const auto index = detail::frameIndexOf(it->path().filename().string(), ".json");
    std::error_code fileError;
    if (index && it->is_regular_file(fileError)) indices.push_back(*index);
  }
  if (ec) throw Error("cannot list dataset folder " + folder.string() + ": " + ec.message());
  std::sort(indices.begin(), indices.end());
  return indices;
}

bool hasFrameJson(const std::filesystem::path& folder) {
  std::error_code ec;
  for (std::filesystem::directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec)) {
    std::error_code fileError;
    if (detail::frameIndexOf(it->path().filename().string(), ".json") && it->is_regular_file(fileError)) return true;
  }
  return false;
}

std::vector<std::filesystem::path> sortedSubfolders(const std::filesystem::path& folder) {
  std::vector<std::filesystem::path> folders;
  std::error_code ec;
  for (std::filesystem::directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec))
    if (it->is_directory(ec)) folders.push_back(it->path());
  std::sort(folders.begin(), folders.end());
  return folders;
}

template <class T>
void checkSize(const Image<T>& image, const Intrinsics& k, const std::filesystem::path& file,
               const std::filesystem::path& camera) {
  if (!image.sameSize(k.width, k.height))
    throw Error(file.string() + ": image is " + std::to_string(image.width()) + "x" + std::to_string(image.height()) +
                ", but " + camera.string() + " says " + std::to_string(k.width) + "x" + std::to_string(k.height));
}

}  // namespace

bool DatasetReader::isSequenceFolder(const std::filesystem::path& folder) {
  std::error_code ec;
  return std::filesystem::is_regular_file(folder / detail::kCameraFileName, ec) && hasFrameJson(folder);
}

bool DatasetReader::isDataset(const std::filesystem::path& folder) {
  std::error_code ec;
  if (!std::filesystem::is_directory(folder, ec)) return false;
  if (isSequenceFolder(folder)) return true;
  for (const auto& sub : sortedSubfolders(folder))
    if (isSequenceFolder(sub)) return true;
  return false;
}

DatasetReader::DatasetReader(const std::filesystem::path& folder) : folder_(folder) {
  std::error_code ec;
  if (!std::filesystem::exists(folder, ec)) throw Error("dataset " + folder.string() + " does not exist");
  if (!std::filesystem::is_directory(folder, ec)) throw Error("dataset " + folder.string() + " is not a folder");

  std::vector<std::pair<std::filesystem::path, std::string>> candidates;
  // camera.json alone (a dataset of no frames yet) still makes a folder a sequence.
  if (std::filesystem::exists(folder / detail::kCameraFileName, ec)) {
    candidates.emplace_back(folder, ".");
  } else {
    for (const auto& sub : sortedSubfolders(folder))
      if (isSequenceFolder(sub)) candidates.emplace_back(sub, sub.filename().string());
  }
  if (candidates.empty())
    throw Error(folder.string() + " is not a dataset folder: expected camera.json and frame-*.json files, "
                                  "or subfolders holding them");

  for (auto& [path, name] : candidates) {
    DatasetSequence sequence;
    sequence.folder = path;
    sequence.name = name;
    sequence.info = readCameraFile(path / detail::kCameraFileName);
    sequence.frameIndices = listFrames(path);
    sequence.firstFrame = frameCount_;
    frameCount_ += std::int64_t(sequence.frameIndices.size());
    sequences_.push_back(std::move(sequence));
  }
}

const DatasetInfo& DatasetReader::info(int sequence) const {
  HF_REQUIRE(sequence >= 0 && sequence < sequenceCount(),
             "dataset " + folder_.string() + ": no sequence " + std::to_string(sequence) + " (it has " +
                 std::to_string(sequenceCount()) + ")");
  return sequences_[std::size_t(sequence)].info;
}

int DatasetReader::sequenceOf(std::int64_t i) const {
  HF_REQUIRE(i >= 0 && i < frameCount_, "dataset " + folder_.string() + ": no frame " + std::to_string(i) +
                                            " (it has " + std::to_string(frameCount_) + ")");
  // The last sequence starting at or before i (empty sequences share a start).
  const auto it = std::upper_bound(sequences_.begin(), sequences_.end(), i,
                                   [](std::int64_t value, const DatasetSequence& s) { return value < s.firstFrame; });
  int s = int(it - sequences_.begin()) - 1;
  while (i - sequences_[std::size_t(s)].firstFrame >= std::int64_t(sequences_[std::size_t(s)].frameIndices.size())) ++s;
  return s;
}

DatasetFramePaths DatasetReader::paths(std::int64_t i) const {
  DatasetFramePaths paths;
  paths.sequence = sequenceOf(i);
  const DatasetSequence& sequence = sequences_[std::size_t(paths.sequence)];
  paths.fileIndex = sequence.frameIndices[std::size_t(i - sequence.firstFrame)];
  const std::string stem = detail::frameStem(paths.fileIndex);
  paths.color = sequence.folder / (stem + ".color.png");
  paths.depth = sequence.folder / (stem + ".depth.png");
  paths.mask = sequence.folder / (stem + ".mask.png");
  paths.json = sequence.folder / (stem + ".json");
  return paths;
}

DatasetFrame DatasetReader::read(std::int64_t i) const {
  const DatasetFramePaths where = paths(i);
  const DatasetSequence& sequence = sequences_[std::size_t(where.sequence)];
  const Intrinsics& k = sequence.info.intrinsics;
  const std::filesystem::path camera = sequence.folder / detail::kCameraFileName;
  DatasetFrame frame;
  frame.index = where.fileIndex;
  frame.color = readPngRgb(where.color);
  checkSize(frame.color, k, where.color, camera);
  frame.depthMm = readPngGray16(where.depth);
  checkSize(frame.depthMm, k, where.depth, camera);
  frame.mask = readPngGray16(where.mask);
  checkSize(frame.mask, k, where.mask, camera);
  frame.objects = readObjectAnnotations(where.json);
  return frame;
}

}  // namespace hf::io
