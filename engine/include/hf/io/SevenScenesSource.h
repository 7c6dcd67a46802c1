#pragma once
// FrameSource over a Microsoft 7-Scenes folder: frame-NNNNNN.color.{png,jpg} (8-bit
// RGB), frame-NNNNNN.depth.png (16-bit millimetres; 0 and 65535 mean no depth),
// frame-NNNNNN.pose.txt (4x4 row-major T_world_camera, metres) and an optional
// camera-intrinsics.txt (3x3 K; fx=fy=585, cx=320, cy=240 when absent). Colour and
// depth are not registered; the depth intrinsics are used for both. Timestamps are
// index / 30 s.

#include <array>
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "hf/io/FrameSource.h"

namespace hf::io {

/// Parses a 3x3 camera matrix (9 numbers, row-major) into intrinsics of the given size.
Intrinsics parseSevenScenesIntrinsics(std::string_view text, const std::string& name, int width = 640,
                                      int height = 480);
/// Parses a pose.txt (16 numbers, row-major 4x4 camera-to-world) and validates it.
Pose parseSevenScenesPose(std::string_view text, const std::string& name);

class SevenScenesSource : public FrameSource {
 public:
  /// Lists frame-*.pose.txt and reads the first depth image (its size becomes the
  /// intrinsics' size); throws hf::Error naming the file.
  explicit SevenScenesSource(const std::filesystem::path& folder);

  /// True when `folder` holds at least one frame-*.pose.txt. Never throws.
  static bool isSevenScenesFolder(const std::filesystem::path& folder);

  /// The next frame: colour, depth in metres (0 and 65535 give 0), timestamp
  /// fileIndex / 30 s, and the pose of pose.txt (T_world_camera, metres).
  std::optional<Frame> next() override;
  std::optional<std::int64_t> frameCount() const override { return std::int64_t(frames_.size()); }
  void seek(std::int64_t index) override;
  std::int64_t position() const override { return position_; }
  Intrinsics intrinsics() const override { return intrinsics_; }
  bool hasGroundTruth() const override { return true; }
  SourceKind kind() const override { return SourceKind::SevenScenes; }
  std::string location() const override { return folder_.string(); }

  /// The NNNNNN of frame `index`'s file names.
  std::int64_t fileIndex(std::int64_t index) const;

 private:
  Frame readFrame(std::int64_t index) const;

  std::filesystem::path folder_;
  std::vector<std::int64_t> frames_;  // file numbers, ascending
  Intrinsics intrinsics_;
  std::int64_t position_ = 0;
};

}  // namespace hf::io
