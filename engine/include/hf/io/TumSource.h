#pragma once
// FrameSource over a TUM RGB-D folder (TumSequence.h): colour as 8-bit RGB, depth PNG
// divided by 5000 to metres, ground truth from groundtruth.txt when present.

#include <filesystem>
#include <memory>

#include "hf/io/FrameSource.h"
#include "hf/io/TumSequence.h"

namespace hf::io {

class TumSource : public FrameSource {
 public:
  /// Opens the folder (reads the lists and the first depth image, whose size becomes
  /// the intrinsics' size); throws hf::Error naming the file.
  explicit TumSource(const std::filesystem::path& folder, const SourceOptions& options = {});

  /// The next frame: colour, depth in metres (PNG / 5000), depth timestamp, and the
  /// ground-truth pose at that time when groundtruth.txt has one.
  std::optional<Frame> next() override;
  std::optional<std::int64_t> frameCount() const override { return std::int64_t(sequence_.frames().size()); }
  void seek(std::int64_t index) override;
  std::int64_t position() const override { return position_; }
  Intrinsics intrinsics() const override { return intrinsics_; }
  bool hasGroundTruth() const override { return sequence_.hasGroundTruth(); }
  SourceKind kind() const override { return SourceKind::Tum; }
  std::string location() const override { return sequence_.folder().string(); }

  /// The parsed lists, association and ground truth.
  const TumSequence& sequence() const { return sequence_; }
  /// Where the intrinsics came from (file, camera.json, fr1/2/3 or ROS default).
  TumIntrinsicsOrigin intrinsicsOrigin() const { return sequence_.intrinsicsOrigin(); }

 private:
  TumSequence sequence_;
  Intrinsics intrinsics_;
  std::int64_t position_ = 0;
};

}  // namespace hf::io
