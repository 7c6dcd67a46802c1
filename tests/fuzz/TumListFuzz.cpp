// libFuzzer target: the plain-text formats of TUM and 7-Scenes folders: rgb.txt /
// depth.txt lists, groundtruth.txt trajectories, 7-Scenes pose.txt and
// camera-intrinsics.txt. Any bytes must parse or give hf::Error, never a crash; an
// accepted trajectory must write and re-parse with the same number of poses, and
// association must pair each entry at most once.

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>
#include <vector>

#include "hf/core/Error.h"
#include "hf/io/SevenScenesSource.h"
#include "hf/io/TumSequence.h"
#include "hf/io/TumTrajectory.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    const auto entries = hf::io::parseTumList(text, "rgb.txt");
    std::vector<double> a, b;
    for (std::size_t i = 0; i < entries.size(); ++i) (i % 2 ? a : b).push_back(entries[i].timestamp);
    std::vector<bool> usedA(a.size()), usedB(b.size());
    for (const auto& [i, j] : hf::io::associateTimestamps(a, b, 0.02)) {
      if (usedA[i] || usedB[j]) std::abort();
      usedA[i] = usedB[j] = true;
    }
  } catch (const hf::Error&) {
  }
  hf::io::TumTrajectory trajectory;
  bool parsed = false;
  try {
    trajectory = hf::io::parseTumTrajectory(text, "groundtruth.txt");
    parsed = true;
  } catch (const hf::Error&) {
  }
  if (parsed) {
    if (hf::io::parseTumTrajectory(hf::io::tumTrajectoryText(trajectory), "rewritten.txt").size() != trajectory.size())
      std::abort();
    if (!trajectory.empty()) (void)hf::io::poseAtTime(trajectory, trajectory.front().timestamp + 0.01);
  }
  try {
    (void)hf::io::parseSevenScenesPose(text, "frame-000000.pose.txt");
  } catch (const hf::Error&) {
  }
  try {
    (void)hf::io::parseSevenScenesIntrinsics(text, "camera-intrinsics.txt");
  } catch (const hf::Error&) {
  }
  return 0;
}
