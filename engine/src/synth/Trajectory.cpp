#include "hf/synth/Trajectory.h"

#include <algorithm>
#include <cmath>

#include "hf/core/Error.h"
#include "hf/core/Random.h"

namespace hf::synth {
namespace {

constexpr std::uint32_t kStreamJitter = 0x7A11u;
constexpr std::uint32_t kStreamProtocol = 0x7A12u;
constexpr double kTwoPi = 6.283185307179586;
constexpr float kDegree = 0.017453292519943295f;

// Catmull-Rom through evenly spaced keyframes at s in [0, 1] (ends clamped).
float keyframes(const std::vector<float>& values, double s) {
  if (values.size() == 1) return values[0];
  const double x = std::clamp(s, 0.0, 1.0) * double(values.size() - 1);
  const int i = std::min(int(x), int(values.size()) - 2);
  const float t = float(x - double(i));
  auto at = [&](int k) { return values[std::size_t(std::clamp(k, 0, int(values.size()) - 1))]; };
  const float p0 = at(i - 1), p1 = at(i), p2 = at(i + 1), p3 = at(i + 2);
  return 0.5f * ((2.0f * p1) + (-p0 + p2) * t + (2.0f * p0 - 5.0f * p1 + 4.0f * p2 - p3) * t * t +
                 (-p0 + 3.0f * p1 - 3.0f * p2 + p3) * t * t * t);
}

// Six smooth zero-mean signals of unit standard deviation (x, y, z, roll, pitch, yaw).
class Shake {
 public:
  Shake(std::uint64_t seed, double periodSeconds) : period_(periodSeconds) {
    for (int dof = 0; dof < 6; ++dof) {
      CounterRng rng(seed, kStreamJitter, std::uint64_t(dof));
      for (int k = 0; k < 3; ++k) {
        phase_[dof][k] = rng.uniform(0.0f, float(kTwoPi));
        // Periods 1, ~0.45, ~0.2 of the slowest, each varied by +-15 %.
        speed_[dof][k] = float((1 << (k + k / 2)) * (0.85 + 0.3 * rng.uniform()));
      }
    }
  }
  double at(int dof, double t) const {
    constexpr double kAmplitude[3] = {1.0, 0.5, 0.25};
    double s = 0.0, variance = 0.0;
    for (int k = 0; k < 3; ++k) {
      s += kAmplitude[k] * std::sin(kTwoPi * double(speed_[dof][k]) * t / period_ + double(phase_[dof][k]));
      variance += 0.5 * kAmplitude[k] * kAmplitude[k];
    }
    return s / std::sqrt(variance);
  }

 private:
  double period_;
  float phase_[6][3];
  float speed_[6][3];
};

Pose shaken(const Pose& pose, const Shake& shake, const Jitter& jitter, double t) {
  Pose result = pose;
  const Eigen::Vector3f offset(float(shake.at(0, t)), float(shake.at(1, t)), float(shake.at(2, t)));
  result.translation() += jitter.positionMetres * offset;
  const float r = jitter.rotationDegrees * kDegree;
  // Small rotations about the camera's own axes (z roll, x pitch, y yaw).
  const Eigen::Matrix3f turn = (Eigen::AngleAxisf(r * float(shake.at(3, t)), Eigen::Vector3f::UnitZ()) *
                                Eigen::AngleAxisf(r * float(shake.at(4, t)), Eigen::Vector3f::UnitX()) *
                                Eigen::AngleAxisf(r * float(shake.at(5, t)), Eigen::Vector3f::UnitY()))
                                   .toRotationMatrix();
  result.linear() = pose.linear() * turn;
  return result;
}

void requireKeyframes(const std::vector<float>& values, const std::string& what, const std::string& context) {
  HF_REQUIRE(!values.empty(), context + ": " + what + " needs at least one keyframe");
  for (float v : values) HF_REQUIRE(std::isfinite(v), context + ": " + what + " must be finite");
}

}  // namespace

Pose lookAt(const Eigen::Vector3f& eye, const Eigen::Vector3f& target) {
  const Eigen::Vector3f forward = (target - eye).normalized();
  const Eigen::Vector3f up = Eigen::Vector3f::UnitZ();
  const Eigen::Vector3f right = forward.cross(up);
  HF_REQUIRE(right.norm() > 1e-4f && forward.allFinite(), "lookAt: the camera looks straight up or down, or at itself");
  Pose pose = Pose::Identity();
  pose.linear().col(0) = right.normalized();
  pose.linear().col(2) = forward;
  pose.linear().col(1) = forward.cross(pose.linear().col(0));
  pose.translation() = eye;
  return pose;
}

std::vector<Pose> generateTrajectory(const Trajectory& trajectory, int frames, double durationSeconds,
                                     std::uint64_t seed, const std::string& context) {
  HF_REQUIRE(frames >= 1, context + ": frames must be at least 1, got " + std::to_string(frames));
  HF_REQUIRE(std::isfinite(durationSeconds) && durationSeconds > 0.0,
             context + ": duration must be positive, got " + std::to_string(durationSeconds));
  const Jitter& jitter = std::visit([](const auto& t) -> const Jitter& { return t.jitter; }, trajectory);
  HF_REQUIRE(jitter.positionMetres >= 0.0f && jitter.rotationDegrees >= 0.0f && jitter.periodSeconds > 0.0f,
             context + ": jitter must be >= 0 with a positive period");
  const Shake shake(seed, jitter.periodSeconds);
  std::vector<Pose> poses;
  poses.reserve(std::size_t(frames));
  // Keyframes span the first to the last frame, so the last frame reaches the end.
  for (int i = 0; i < frames; ++i) {
    const double t = double(i) * durationSeconds / double(frames);
    const double s = frames == 1 ? 0.0 : double(i) / double(frames - 1);
    Pose pose;
    if (const auto* orbit = std::get_if<OrbitTrajectory>(&trajectory)) {
      requireKeyframes(orbit->azimuthDegrees, "azimuth", context);
      requireKeyframes(orbit->distanceMetres, "distance", context);
      requireKeyframes(orbit->heightMetres, "height", context);
      const float azimuth = keyframes(orbit->azimuthDegrees, s) * kDegree;
      const float distance = keyframes(orbit->distanceMetres, s);
      const float height = keyframes(orbit->heightMetres, s);
      const float dz = height - orbit->target.z();
      HF_REQUIRE(distance > std::abs(dz) + 0.05f,
                 context + ": at frame " + std::to_string(i) + " the distance " + std::to_string(distance) +
                     " m is not more than the height difference " + std::to_string(std::abs(dz)) + " m to the target");
      const float horizontal = std::sqrt(distance * distance - dz * dz);
      const Eigen::Vector3f eye = orbit->target + Eigen::Vector3f(horizontal * std::cos(azimuth),
                                                                  horizontal * std::sin(azimuth), dz);
      pose = lookAt(eye, orbit->target);
    } else {
      const auto& walk = std::get<WalkTrajectory>(trajectory);
      HF_REQUIRE(walk.waypoints.size() >= 2, context + ": a walk needs at least two waypoints");
      std::vector<float> cumulative{0.0f};
      for (std::size_t k = 1; k < walk.waypoints.size(); ++k)
        cumulative.push_back(cumulative.back() + (walk.waypoints[k] - walk.waypoints[k - 1]).norm());
      HF_REQUIRE(cumulative.back() > 0.0f, context + ": the waypoints of a walk must not all coincide");
      const float along = float(s) * cumulative.back();
      std::size_t k = 1;
      while (k + 1 < cumulative.size() && cumulative[k] < along) ++k;
      const float span = cumulative[k] - cumulative[k - 1];
      const float f = span > 0.0f ? (along - cumulative[k - 1]) / span : 0.0f;
      const Eigen::Vector3f eye = (1.0f - f) * walk.waypoints[k - 1] + f * walk.waypoints[k];
      pose = lookAt(eye, walk.lookAt);
    }
    poses.push_back(shaken(pose, shake, jitter, t));
  }
  return poses;
}

std::vector<ProtocolVideo> thesisProtocol(const Eigen::Vector3f& target, float firstAzimuthDegrees,
                                          std::uint64_t seed, const Jitter& jitter) {
  std::vector<ProtocolVideo> videos;
  for (int quadrant = 0; quadrant < 4; ++quadrant) {
    for (int far = 0; far < 2; ++far) {
      CounterRng rng(seed, kStreamProtocol, std::uint64_t(quadrant * 2 + far));
      ProtocolVideo video;
      video.name = std::string(far ? "q0-far" : "q0-near");
      video.name[1] = char('0' + quadrant);  // (GCC 12 warns falsely on chained string +)
      OrbitTrajectory& orbit = video.orbit;
      orbit.target = target;
      orbit.jitter = jitter;
      const float start = firstAzimuthDegrees + 90.0f * float(quadrant);
      // Stay a few degrees inside the quadrant so neighbouring videos overlap little.
      orbit.azimuthDegrees = {start + 3.0f, start + 45.0f, start + 87.0f};
      // Out and back within the band, clear of its ends by more than the jitter.
      const float lo = far ? 2.1f : 1.15f, hi = far ? 2.9f : 1.9f;
      const float mid = lo + (hi - lo) * (0.6f + 0.4f * rng.uniform());
      orbit.distanceMetres = {lo, mid, lo + 0.2f * (hi - lo) * rng.uniform()};
      // Hand-held heights: a person standing (far) or stooping a little (near).
      const float h = far ? 1.35f + 0.3f * rng.uniform() : 1.0f + 0.3f * rng.uniform();
      orbit.heightMetres = {h, h + 0.1f * (rng.uniform() - 0.5f), h + 0.15f * (rng.uniform() - 0.5f)};
      videos.push_back(std::move(video));
    }
  }
  return videos;
}

}  // namespace hf::synth
