#pragma once
// A TUM RGB-D folder (rgb.txt, depth.txt, optional groundtruth.txt; images named by
// timestamp). List files hold `timestamp path` lines (seconds, path relative to the
// folder); '#' starts a comment. Each depth frame is associated with the nearest RGB
// frame within 20 ms as TUM's associate.py does: candidate pairs are taken greedily by
// smallest time difference, each frame used once, the result sorted by time.

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "hf/core/Intrinsics.h"
#include "hf/core/Pose.h"
#include "hf/io/TumTrajectory.h"

namespace hf::io {

/// One line of rgb.txt or depth.txt.
struct TumListEntry {
  double timestamp = 0.0;  ///< seconds
  std::string path;        ///< relative to the sequence folder
};

/// Parses rgb.txt / depth.txt text; `name` starts every error, which gives the line.
std::vector<TumListEntry> parseTumList(std::string_view text, const std::string& name);
/// Reads rgb.txt / depth.txt; errors name the file and line.
std::vector<TumListEntry> readTumList(const std::filesystem::path& path);

/// Pairs (index into a, index into b) whose timestamps (seconds) differ by at most
/// maxDifference, chosen as associate.py does, sorted by a's timestamp.
std::vector<std::pair<std::size_t, std::size_t>> associateTimestamps(const std::vector<double>& a,
                                                                     const std::vector<double>& b,
                                                                     double maxDifference = 0.02);

/// Where a TUM sequence's intrinsics came from.
enum class TumIntrinsicsOrigin { OptionsFile, FolderCameraJson, Freiburg1, Freiburg2, Freiburg3, RosDefault };
/// "intrinsics file", "camera.json", "fr1 default", "fr2 default", "fr3 default", "ROS default".
std::string toString(TumIntrinsicsOrigin origin);

/// The published TUM calibrations (fx fy cx cy, 640x480) by folder name: a name
/// containing "freiburg1"/"fr1" (likewise 2, 3) gives that camera, else the ROS default
/// (525, 525, 319.5, 239.5).
std::pair<Intrinsics, TumIntrinsicsOrigin> tumDefaultIntrinsics(const std::string& folderName);
/// Intrinsics from a file: a camera.json, or one line `fx fy cx cy` (pixels; size
/// 640x480). `hasSize`, when given, says whether the file stated the size (camera.json).
Intrinsics readIntrinsicsFile(const std::filesystem::path& path, bool* hasSize = nullptr);

/// One associated frame.
struct TumFrameEntry {
  double timestamp = 0.0;       ///< of the depth image, seconds
  double colorTimestamp = 0.0;  ///< seconds
  std::filesystem::path color, depth;
  std::optional<Pose> groundTruth;  ///< T_world_camera at `timestamp` (see poseAtTime)
};

class TumSequence {
 public:
  /// Reads the lists and ground truth of `folder` and chooses the intrinsics:
  /// `intrinsicsFile` when not empty, else camera.json in the folder, else by folder
  /// name (tumDefaultIntrinsics). Images are not read. Throws hf::Error naming the file.
  static TumSequence open(const std::filesystem::path& folder, const std::string& intrinsicsFile = {});

  const std::filesystem::path& folder() const { return folder_; }
  /// Frames associated by time, sorted by depth timestamp.
  const std::vector<TumFrameEntry>& frames() const { return frames_; }
  /// Pixels; the size is 640x480 unless the intrinsics came from a camera.json.
  const Intrinsics& intrinsics() const { return intrinsics_; }
  TumIntrinsicsOrigin intrinsicsOrigin() const { return origin_; }
  /// True when the intrinsics came from a camera.json, which states the frame size.
  bool intrinsicsHaveSize() const { return intrinsicsHaveSize_; }
  /// True when groundtruth.txt exists and holds poses.
  bool hasGroundTruth() const { return hasGroundTruth_; }

 private:
  std::filesystem::path folder_;
  std::vector<TumFrameEntry> frames_;
  Intrinsics intrinsics_;
  TumIntrinsicsOrigin origin_ = TumIntrinsicsOrigin::RosDefault;
  bool intrinsicsHaveSize_ = false;
  bool hasGroundTruth_ = false;
};

}  // namespace hf::io
