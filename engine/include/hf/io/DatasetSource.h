#pragma once
// FrameSource over a dataset folder (DatasetReader.h): colour, and depth converted to
// metres with camera.json's depth_unit_m. No ground-truth camera pose: dataset frames
// store object poses, not camera poses. Frames of all sequences follow each other.

#include <filesystem>

#include "hf/io/DatasetReader.h"
#include "hf/io/FrameSource.h"

namespace hf::io {

class DatasetSource : public FrameSource {
 public:
  /// Scans the dataset; throws hf::Error naming the file when it is not one.
  explicit DatasetSource(const std::filesystem::path& folder);

  /// The next frame: colour and depth in metres; timestamp index / 30 s; no pose.
  std::optional<Frame> next() override;
  std::optional<std::int64_t> frameCount() const override { return reader_.frameCount(); }
  void seek(std::int64_t index) override;
  std::int64_t position() const override { return position_; }
  /// The first sequence's intrinsics (every sequence must have the same frame size).
  Intrinsics intrinsics() const override { return reader_.info(0).intrinsics; }
  bool hasGroundTruth() const override { return false; }
  SourceKind kind() const override { return SourceKind::Dataset; }
  std::string location() const override { return reader_.folder().string(); }

  /// The reader underneath, for the object annotations and file paths.
  const DatasetReader& reader() const { return reader_; }

 private:
  DatasetReader reader_;
  std::int64_t position_ = 0;
};

}  // namespace hf::io
