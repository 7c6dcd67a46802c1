#include "hf/io/TumSequence.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <tuple>

#include "TextLines.h"
#include "hf/core/Error.h"
#include "hf/io/AtomicFile.h"
#include "hf/io/CameraFile.h"

namespace hf::io {

std::vector<TumListEntry> parseTumList(std::string_view text, const std::string& name) {
  std::vector<TumListEntry> entries;
  detail::forEachLine(text, [&](std::size_t lineNumber, std::string_view line) {
    if (detail::isBlankOrComment(line)) return;
    const std::string where = name + " line " + std::to_string(lineNumber);
    const std::vector<std::string_view> fields = detail::tokens(line);
    if (fields.size() != 2)
      throw Error(where + ": expected `timestamp path`, got " + std::to_string(fields.size()) + " fields");
    TumListEntry entry;
    if (!detail::parseDouble(fields[0], entry.timestamp) || !std::isfinite(entry.timestamp))
      throw Error(where + ": timestamp is not a finite number: '" + std::string(fields[0]) + "'");
    entry.path = std::string(fields[1]);
    entries.push_back(std::move(entry));
  });
  return entries;
}

std::vector<TumListEntry> readTumList(const std::filesystem::path& path) {
  return parseTumList(readFileText(path), path.string());
}

std::vector<std::pair<std::size_t, std::size_t>> associateTimestamps(const std::vector<double>& a,
                                                                     const std::vector<double>& b,
                                                                     double maxDifference) {
  // associate.py considers all pairs closer than maxDifference; sorting b and looking
  // only inside the window gives the same candidates in O(n log n) for long sequences.
  std::vector<std::size_t> order(b.size());
  for (std::size_t j = 0; j < b.size(); ++j) order[j] = j;
  std::sort(order.begin(), order.end(), [&](std::size_t x, std::size_t y) { return std::tie(b[x], x) < std::tie(b[y], y); });
  struct Candidate {
    double difference;
    std::size_t i, j;
  };
  std::vector<Candidate> candidates;
  for (std::size_t i = 0; i < a.size(); ++i) {
    auto it = std::lower_bound(order.begin(), order.end(), a[i] - maxDifference,
                               [&](std::size_t j, double value) { return b[j] < value; });
    for (; it != order.end() && b[*it] <= a[i] + maxDifference; ++it) {
      const double difference = std::abs(a[i] - b[*it]);
      if (difference < maxDifference) candidates.push_back({difference, i, *it});
    }
  }
  // Ties broken as Python sorts the tuples (difference, a, b).
  std::sort(candidates.begin(), candidates.end(), [&](const Candidate& x, const Candidate& y) {
    return std::tie(x.difference, a[x.i], b[x.j], x.i, x.j) < std::tie(y.difference, a[y.i], b[y.j], y.i, y.j);
  });
  std::vector<bool> usedA(a.size(), false), usedB(b.size(), false);
  std::vector<std::pair<std::size_t, std::size_t>> matches;
  for (const Candidate& c : candidates) {
    if (usedA[c.i] || usedB[c.j]) continue;
    usedA[c.i] = usedB[c.j] = true;
    matches.emplace_back(c.i, c.j);
  }
  std::sort(matches.begin(), matches.end(), [&](const auto& x, const auto& y) {
    return std::tie(a[x.first], b[x.second], x.first) < std::tie(a[y.first], b[y.second], y.first);
  });
  return matches;
}

std::string toString(TumIntrinsicsOrigin origin) {
  switch (origin) {
    case TumIntrinsicsOrigin::OptionsFile: return "intrinsics file";
    case TumIntrinsicsOrigin::FolderCameraJson: return "camera.json";
    case TumIntrinsicsOrigin::Freiburg1: return "fr1 default";
    case TumIntrinsicsOrigin::Freiburg2: return "fr2 default";
    case TumIntrinsicsOrigin::Freiburg3: return "fr3 default";
    case TumIntrinsicsOrigin::RosDefault: return "ROS default";
  }
  return "unknown";
}

std::pair<Intrinsics, TumIntrinsicsOrigin> tumDefaultIntrinsics(const std::string& folderName) {
  std::string name = folderName;
  for (char& c : name) c = char(std::tolower(static_cast<unsigned char>(c)));
  auto has = [&](const char* text) { return name.find(text) != std::string::npos; };
  // Published calibrations of the TUM RGB-D benchmark (vision.in.tum.de, "File Formats").
  if (has("freiburg1") || has("fr1")) return {Intrinsics{517.3f, 516.5f, 318.6f, 255.3f, 640, 480}, TumIntrinsicsOrigin::Freiburg1};
  if (has("freiburg2") || has("fr2")) return {Intrinsics{520.9f, 521.0f, 325.1f, 249.7f, 640, 480}, TumIntrinsicsOrigin::Freiburg2};
  if (has("freiburg3") || has("fr3")) return {Intrinsics{535.4f, 539.2f, 320.1f, 247.6f, 640, 480}, TumIntrinsicsOrigin::Freiburg3};
  return {Intrinsics{525.0f, 525.0f, 319.5f, 239.5f, 640, 480}, TumIntrinsicsOrigin::RosDefault};
}

Intrinsics readIntrinsicsFile(const std::filesystem::path& path, bool* hasSize) {
  const std::string text = readFileText(path);
  const std::size_t first = text.find_first_not_of(" \t\r\n");
  const bool json = first != std::string::npos && text[first] == '{';
  if (hasSize) *hasSize = json;
  if (json) return parseCameraJson(text, path.string()).intrinsics;
  Intrinsics k;
  bool found = false;
  detail::forEachLine(text, [&](std::size_t lineNumber, std::string_view line) {
    if (found || detail::isBlankOrComment(line)) return;
    const std::vector<std::string_view> fields = detail::tokens(line);
    const std::string where = path.string() + " line " + std::to_string(lineNumber);
    if (fields.size() != 4)
      throw Error(where + ": expected `fx fy cx cy` (pixels) or a camera.json, got " + std::to_string(fields.size()) +
                  " fields");
    double v[4];
    for (int i = 0; i < 4; ++i)
      if (!detail::parseDouble(fields[std::size_t(i)], v[i]))
        throw Error(where + ": '" + std::string(fields[std::size_t(i)]) + "' is not a number");
    k = Intrinsics{float(v[0]), float(v[1]), float(v[2]), float(v[3]), 640, 480};
    found = true;
  });
  if (!found) throw Error(path.string() + ": no intrinsics found (expected `fx fy cx cy` or a camera.json)");
  k.validate(path.string());
  return k;
}

TumSequence TumSequence::open(const std::filesystem::path& folder, const std::string& intrinsicsFile) {
  std::error_code ec;
  if (!std::filesystem::is_directory(folder, ec))
    throw Error("TUM sequence " + folder.string() + (std::filesystem::exists(folder, ec) ? " is not a folder" : " does not exist"));
  TumSequence sequence;
  sequence.folder_ = folder;

  const std::vector<TumListEntry> rgb = readTumList(folder / "rgb.txt");
  const std::vector<TumListEntry> depth = readTumList(folder / "depth.txt");
  TumTrajectory groundTruth;
  const std::filesystem::path groundTruthPath = folder / "groundtruth.txt";
  if (std::filesystem::exists(groundTruthPath, ec)) {
    groundTruth = readTumTrajectory(groundTruthPath);
    std::stable_sort(groundTruth.begin(), groundTruth.end(),
                     [](const TimedPose& x, const TimedPose& y) { return x.timestamp < y.timestamp; });
    sequence.hasGroundTruth_ = !groundTruth.empty();
  }

  std::vector<double> depthTimes, rgbTimes;
  for (const auto& e : depth) depthTimes.push_back(e.timestamp);
  for (const auto& e : rgb) rgbTimes.push_back(e.timestamp);
  for (const auto& [d, c] : associateTimestamps(depthTimes, rgbTimes, 0.02)) {
    TumFrameEntry frame;
    frame.timestamp = depth[d].timestamp;
    frame.colorTimestamp = rgb[c].timestamp;
    frame.depth = folder / depth[d].path;
    frame.color = folder / rgb[c].path;
    if (sequence.hasGroundTruth_) frame.groundTruth = poseAtTime(groundTruth, frame.timestamp, 0.02);
    sequence.frames_.push_back(std::move(frame));
  }
  if (sequence.frames_.empty() && !rgb.empty() && !depth.empty())
    throw Error("TUM sequence " + folder.string() + ": no depth frame of depth.txt has an RGB frame of rgb.txt "
                "within 20 ms");

  if (!intrinsicsFile.empty()) {
    sequence.intrinsics_ = readIntrinsicsFile(intrinsicsFile, &sequence.intrinsicsHaveSize_);
    sequence.origin_ = TumIntrinsicsOrigin::OptionsFile;
  } else if (std::filesystem::exists(folder / "camera.json", ec)) {
    // Its depth_unit_m is not used: TUM depth is 1/5000 m by definition.
    sequence.intrinsics_ = readCameraFile(folder / "camera.json").intrinsics;
    sequence.origin_ = TumIntrinsicsOrigin::FolderCameraJson;
    sequence.intrinsicsHaveSize_ = true;
  } else {
    std::filesystem::path absolute = std::filesystem::absolute(folder, ec).lexically_normal();
    if (absolute.filename().empty()) absolute = absolute.parent_path();
    std::tie(sequence.intrinsics_, sequence.origin_) = tumDefaultIntrinsics(absolute.filename().string());
  }
  return sequence;
}

}  // namespace hf::io
