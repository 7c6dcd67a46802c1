#pragma once
// DatasetReader: random access to a dataset folder (docs/architecture.md), or to a folder of
// dataset folders, where each subfolder holding camera.json and frame-*.json is one
// sequence, taken in sorted name order. Frames are numbered 0 .. frameCount()-1 across
// all sequences. read() is const and may be called from several threads at once.

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "hf/io/DatasetFrame.h"

namespace hf::io {

/// One recorded sequence: a folder with camera.json and frames.
struct DatasetSequence {
  std::filesystem::path folder;
  std::string name;                          ///< folder name relative to the dataset root ("." for a single folder)
  DatasetInfo info;                          ///< from its camera.json
  std::vector<std::int64_t> frameIndices;    ///< the NNNNNN of its frame-NNNNNN.json files, ascending
  std::int64_t firstFrame = 0;               ///< global number of its first frame
};

/// Where the files of one frame are.
struct DatasetFramePaths {
  int sequence = 0;
  std::int64_t fileIndex = 0;  ///< the NNNNNN of the file names
  std::filesystem::path color, depth, mask, json;
};

class DatasetReader {
 public:
  /// Scans the folder (camera.json files are read and validated, images are not);
  /// throws hf::Error when it is not a dataset or a camera.json is bad.
  explicit DatasetReader(const std::filesystem::path& folder);

  /// True when `folder` holds camera.json and at least one frame-*.json, or has such
  /// subfolders. Never throws.
  static bool isDataset(const std::filesystem::path& folder);
  /// True when `folder` itself holds camera.json and frame-*.json. Never throws.
  static bool isSequenceFolder(const std::filesystem::path& folder);

  /// The folder it was opened on.
  const std::filesystem::path& folder() const { return folder_; }
  /// Frames of all sequences together.
  std::int64_t frameCount() const { return frameCount_; }
  /// Number of sequences (1 for a single dataset folder).
  int sequenceCount() const { return int(sequences_.size()); }
  /// The sequences in sorted folder-name order.
  const std::vector<DatasetSequence>& sequences() const { return sequences_; }
  /// The camera of one sequence.
  const DatasetInfo& info(int sequence = 0) const;
  /// The sequence that global frame `i` belongs to.
  int sequenceOf(std::int64_t i) const;
  /// File paths of global frame `i`.
  DatasetFramePaths paths(std::int64_t i) const;
  /// Reads global frame `i`: all four files, checked against camera.json. Throws
  /// hf::Error naming the file for a missing or corrupt file, an 8-bit depth or mask,
  /// a size other than camera.json's, or a bad object list.
  DatasetFrame read(std::int64_t i) const;

 private:
  std::filesystem::path folder_;
  std::vector<DatasetSequence> sequences_;
  std::int64_t frameCount_ = 0;
};

}  // namespace hf::io
