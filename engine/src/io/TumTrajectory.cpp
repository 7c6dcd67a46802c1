#include "hf/io/TumTrajectory.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "TextLines.h"
#include "hf/core/Error.h"
#include "hf/io/AtomicFile.h"

namespace hf::io {

TumTrajectory parseTumTrajectory(std::string_view text, const std::string& name) {
  TumTrajectory trajectory;
  detail::forEachLine(text, [&](std::size_t lineNumber, std::string_view line) {
    if (detail::isBlankOrComment(line)) return;
    const std::string where = name + " line " + std::to_string(lineNumber);
    const std::vector<std::string_view> fields = detail::tokens(line);
    if (fields.size() != 8)
      throw Error(where + ": expected 8 numbers `timestamp tx ty tz qx qy qz qw`, got " +
                  std::to_string(fields.size()) + " fields");
    double v[8];
    for (int i = 0; i < 8; ++i)
      if (!detail::parseDouble(fields[std::size_t(i)], v[i]))
        throw Error(where + ": field " + std::to_string(i + 1) + " is not a number: '" +
                    std::string(fields[std::size_t(i)]) + "'");
    if (!std::isfinite(v[0])) throw Error(where + ": timestamp is not finite");
    TimedPose sample;
    sample.timestamp = v[0];
    sample.pose = poseFromTum(float(v[1]), float(v[2]), float(v[3]), float(v[4]), float(v[5]), float(v[6]),
                              float(v[7]), where);
    trajectory.push_back(sample);
  });
  return trajectory;
}

TumTrajectory readTumTrajectory(const std::filesystem::path& path) {
  return parseTumTrajectory(readFileText(path), path.string());
}

std::string tumTrajectoryText(const TumTrajectory& trajectory) {
  std::string text = "# timestamp tx ty tz qx qy qz qw\n";
  char line[256];
  for (const TimedPose& sample : trajectory) {
    HF_REQUIRE(std::isfinite(sample.timestamp) && isFinite(sample.pose),
               "trajectory: pose at " + std::to_string(sample.timestamp) + " s is not finite");
    const std::array<float, 7> p = poseToTum(sample.pose);
    std::snprintf(line, sizeof line, "%.6f %.9g %.9g %.9g %.9g %.9g %.9g %.9g\n", sample.timestamp, double(p[0]),
                  double(p[1]), double(p[2]), double(p[3]), double(p[4]), double(p[5]), double(p[6]));
    text += line;
  }
  return text;
}

void writeTumTrajectory(const std::filesystem::path& path, const TumTrajectory& trajectory) {
  writeFileAtomic(path, tumTrajectoryText(trajectory));
}

std::optional<Pose> poseAtTime(const TumTrajectory& trajectory, double t, double maxDifference) {
  if (trajectory.empty() || !std::isfinite(t)) return std::nullopt;
  const auto after = std::lower_bound(trajectory.begin(), trajectory.end(), t,
                                      [](const TimedPose& sample, double time) { return sample.timestamp < time; });
  if (after != trajectory.end() && after->timestamp == t) return after->pose;
  if (after != trajectory.begin() && after != trajectory.end()) {
    const TimedPose& a = *(after - 1);
    const TimedPose& b = *after;
    // 1 us of slack: timestamps near 1.3e9 s carry rounding noise of about 1e-7 s.
    if (b.timestamp - a.timestamp <= 2 * maxDifference + 1e-6) {
      const float s = float((t - a.timestamp) / (b.timestamp - a.timestamp));
      const Eigen::Quaternionf qa(a.pose.linear()), qb(b.pose.linear());
      Pose pose = Pose::Identity();
      pose.linear() = qa.slerp(s, qb).normalized().toRotationMatrix();
      pose.translation() = (1 - s) * a.pose.translation() + s * b.pose.translation();
      return pose;
    }
  }
  const TimedPose* nearest = nullptr;
  if (after != trajectory.end()) nearest = &*after;
  if (after != trajectory.begin() && (!nearest || t - (after - 1)->timestamp < nearest->timestamp - t))
    nearest = &*(after - 1);
  if (nearest && std::abs(nearest->timestamp - t) <= maxDifference) return nearest->pose;
  return std::nullopt;
}

}  // namespace hf::io
