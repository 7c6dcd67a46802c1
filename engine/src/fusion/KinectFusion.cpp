// KinectFusion: the per-frame pipeline (preprocess, track, integrate, raycast) over the
// backend dispatchers of FusionBackends.h, with tracking-failure checks.

#include "hf/fusion/KinectFusion.h"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <type_traits>
#include <unistd.h>

#include "fusion/Buffer.h"
#include "fusion/FusionBackends.h"
#include "fusion/MarchingCubes.h"
#include "hf/Config.h"
#include "hf/core/Error.h"

namespace hf::fusion {

namespace detail {
std::uint64_t hostPhysicalMemory() {
  const long pages = sysconf(_SC_PHYS_PAGES), pageSize = sysconf(_SC_PAGESIZE);
  return pages > 0 && pageSize > 0 ? std::uint64_t(pages) * std::uint64_t(pageSize) : 0;
}
}  // namespace detail

using namespace detail;

namespace {

// Pyramid levels: the geometric ICP runs on the finest three (FusionOptions::icpIterations),
// the photometric term also on a fourth (80x60 at 640x480), whose blurred intensities
// reach across a fast frame's step of several centimetres at 2-3 m.
constexpr int kLevels = 4;
constexpr int kGeometricLevels = 3;
constexpr int kMinPhotometricWidth = 64;
// The photometric refinement is undone when it leaves fewer than this share of the depth
// pairs, or a depth residual RMS above growth * before + slack (metres).
constexpr double kPhotometricInlierShare = 0.9, kPhotometricResidualGrowth = 1.25, kPhotometricResidualSlack = 0.0005;
// An ICP level stops early once an update moves less than this.
constexpr double kConvergedMetres = 5e-5, kConvergedRadians = 5e-5;

std::string frameName(std::int64_t index) { return "frame " + std::to_string(index); }

constexpr std::int64_t kReferencePixels = 640 * 480;  // the resolution FusionOptions::maxPoseStd is for

struct PoseConstraint {
  float translationStd = std::numeric_limits<float>::infinity();
  float rotationStd = std::numeric_limits<float>::infinity();
  float weakestShare = 0.0f;
};

// The share of the pairs' (weighted) normal information along the least constrained
// translation direction: the smallest eigenvalue of A's translation block, sum w n n^T,
// over its trace (unit normals). 1/3 when the normals are spread evenly, 0 for a single
// plane; free of the noise level, the pair count and the reference point, unlike the std.
float weakestShare(const Eigen::Matrix<double, 6, 6>& A) {
  const Eigen::Matrix3d normals = A.bottomRightCorner<3, 3>();
  const double trace = normals.trace();
  if (!(trace > 0.0) || !normals.allFinite()) return 0.0f;
  const double smallest = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(normals, Eigen::EigenvaluesOnly).eigenvalues()(0);
  return float(std::max(0.0, smallest) / trace);
}

// Standard deviations of the pose that the final ICP system leaves, as in
// TrackingResult::poseStdTranslation / poseStdRotation (and weakestShare). A = sum w J^T J with the twist
// (omega, t) about the world origin (IcpKernels.h); with constant weights w the
// least-squares covariance is sigma^2 (J^T J)^-1 = sigma^2 w A^-1, so with the depth and
// Huber weights the mean weight (the trace of A's translation block over the pair count:
// the normals are unit) stands in for w. The twist is then moved to the camera centre c
// (t_c = t + omega x c), so the translation figure does not grow with the distance from
// the world origin and a turn about a far point shows as its sideways lever.
PoseConstraint poseConstraint(const Eigen::Matrix<double, 6, 6>& A, double pairs, double sumSquares,
                              const Eigen::Vector3d& cameraCentre) {
  PoseConstraint singular;  // infinite std
  if (!(pairs > 6.0) || !A.allFinite()) return singular;
  singular.weakestShare = weakestShare(A);
  const double meanWeight = A.bottomRightCorner<3, 3>().trace() / pairs;
  const double variance = sumSquares / (pairs - 6.0) * meanWeight;
  const Eigen::LDLT<Eigen::Matrix<double, 6, 6>> ldlt(A);
  if (ldlt.info() != Eigen::Success || !ldlt.isPositive() || !(ldlt.vectorD().minCoeff() > 0.0))
    return singular;
  Eigen::Matrix<double, 6, 6> M = Eigen::Matrix<double, 6, 6>::Identity();
  M.bottomLeftCorner<3, 3>() << 0.0, cameraCentre.z(), -cameraCentre.y(),  //
      -cameraCentre.z(), 0.0, cameraCentre.x(),                               //
      cameraCentre.y(), -cameraCentre.x(), 0.0;                               // omega x c = -[c]x omega
  const Eigen::Matrix<double, 6, 6> covariance =
      variance * M * ldlt.solve(Eigen::Matrix<double, 6, 6>::Identity()) * M.transpose();
  if (!covariance.allFinite()) return singular;
  using Solver = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>;
  const double t = Solver(covariance.bottomRightCorner<3, 3>(), Eigen::EigenvaluesOnly).eigenvalues()(2);
  const double r = Solver(covariance.topLeftCorner<3, 3>(), Eigen::EigenvaluesOnly).eigenvalues()(2);
  if (!(t >= 0.0) || !(r >= 0.0)) return singular;
  return {float(std::sqrt(t)), float(std::sqrt(r)), singular.weakestShare};
}

/// exp of a twist (omega, t) as a rigid transform (rotation by Rodrigues, translation as is:
/// the small-step update of point-to-plane ICP).
Pose twistToPose(const Eigen::Matrix<double, 6, 1>& xi) {
  const Eigen::Vector3d omega = xi.head<3>();
  const double angle = omega.norm();
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  if (angle > 0.0) rotation = Eigen::AngleAxisd(angle, omega / angle).toRotationMatrix();
  Eigen::Isometry3d result = Eigen::Isometry3d::Identity();
  result.linear() = rotation;
  result.translation() = xi.tail<3>();
  return result.cast<float>();
}

/// Re-orthonormalises the rotation of a pose (accumulated float updates drift).
Pose orthonormalised(const Pose& pose) {
  Pose result = pose;
  const Eigen::Quaternionf q(pose.linear());
  result.linear() = q.normalized().toRotationMatrix();
  return result;
}

}  // namespace

struct KinectFusion::State {
  Intrinsics intrinsics;
  FusionOptions options;
  Device device;
  VolumeParams volume;
  Pose volumePose = Pose::Identity();
  Pose initialPose = Pose::Identity();

  Buffer<TsdfVoxel> tsdf;
  Buffer<ColorVoxel> colors;
  Buffer<std::uint8_t> bricks;  ///< 1 per 8^3 brick that may hold a surface (markBricks)

  Buffer<float> rawDepth, cleanDepth;
  Buffer<Rgb8> colorImage;
  std::array<Buffer<float>, kLevels> depthLevels;
  std::array<Buffer<Float3>, kLevels> liveVertices, liveNormals;
  std::array<Intrinsics, kLevels> levelIntrinsics;
  int levels = kGeometricLevels;  ///< levels in use: kLevels with the photometric term (its intensity-only level)
  // Grey-intensity pyramids of the photometric term (FusionOptions::photometricWeight):
  // this frame's, and that of the frame the model maps were rendered at (swapped in
  // after each raycast, so the pair always describes one camera).
  std::array<Buffer<float>, kLevels> liveIntensity, modelIntensity;
  bool liveHasIntensity = false, modelHasIntensity = false;
  // The model maps at modelPose (world frame; depth: camera z), raycast after each
  // integrated frame: the next frame's ICP target and modelView()'s source.
  Buffer<Float3> modelVertices, modelNormals;
  Buffer<float> modelDepth;
  Buffer<double> icpScratch;
  Pose modelPose = Pose::Identity();
  bool hasModelView = false;           ///< the model maps hold a raycast of the current model
  mutable RaycastImages view;          ///< host copies of the model maps, made on demand
  mutable unsigned viewParts = 0;      ///< ModelViewPart bits of `view` that hold the current maps

  Pose pose = Pose::Identity();
  Pose lastMotion = Pose::Identity();  ///< pose change of the last tracked frame (the constant-velocity start)
  bool hasVelocity = false;
  bool empty = true;
  std::int64_t frames = 0;
  int lostRun = 0;
  std::int64_t lastGoodIndex = 0;  ///< source index of the last integrated frame
  float frameMaxDepth = 0.0f;      ///< metres, the deepest usable pixel of the current frame
  StageTimings timings;

  /// Runs `work` timed as `stage` (synchronising a GPU first when profiling).
  template <class F>
  void timed(const char* stage, F&& work) {
    ScopedTimer timer(&timings, stage);
    work();
    if (options.profile) synchronize(device);
  }

  void checkFrame(const io::Frame& frame) const {
    if (!frame.depth.sameSize(intrinsics.width, intrinsics.height))
      throw Error("fusion: " + frameName(frame.index) + " has a " + std::to_string(frame.depth.width()) + "x" +
                  std::to_string(frame.depth.height()) + " depth image, but the fusion was set up for " +
                  std::to_string(intrinsics.width) + "x" + std::to_string(intrinsics.height));
    if (!frame.color.empty() && !frame.color.sameSize(frame.depth))
      throw Error("fusion: " + frameName(frame.index) + " has a " + std::to_string(frame.color.width()) + "x" +
                  std::to_string(frame.color.height()) + " colour image for a " + std::to_string(frame.depth.width()) +
                  "x" + std::to_string(frame.depth.height()) + " depth image");
  }

  /// Pixels with usable depth; also sets frameMaxDepth.
  int countValid(const Image<float>& depth) {
    const float lo = options.minDepth, hi = options.maxDepth;
    const float* d = depth.data();
    int count = 0;
    float deepest = 0.0f;
    for (std::int64_t i = 0; i < depth.pixelCount(); ++i) {
      const bool ok = d[i] >= lo && d[i] <= hi;
      count += ok ? 1 : 0;
      deepest = ok ? std::max(deepest, d[i]) : deepest;
    }
    frameMaxDepth = deepest;
    return count;
  }

  void useDevice() const {
#if HF_HAVE_CUDA
    if (device.isCuda()) useCudaDevice(device.index());
#endif
  }

  void uploadAndPreprocess(const io::Frame& frame) {
    timed("preprocess", [&] {
      rawDepth.upload(frame.depth.data());
      const bool photometric = options.photometricWeight > 0.0f;
      const bool withColor = (options.colorVolume || photometric) && !frame.color.empty();
      if (withColor) colorImage.upload(frame.color.data());
      const int w = intrinsics.width, h = intrinsics.height;
      liveHasIntensity = photometric && withColor;
      if (liveHasIntensity) {
        detail::intensity(device, colorImage.data(), liveIntensity[0].data(), w, h);
        for (int level = 1; level < levels; ++level)
          downsampleIntensity(device, liveIntensity[level - 1].data(), liveIntensity[level].data(),
                              levelIntrinsics[level - 1].width, levelIntrinsics[level - 1].height);
      }
      detail::cleanDepth(device, rawDepth.data(), cleanDepth.data(), std::int64_t(w) * h, options.minDepth,
                         options.maxDepth);
      bilateralFilter(device, cleanDepth.data(), depthLevels[0].data(), w, h, options.bilateralSigmaSpace,
                      options.bilateralSigmaDepth);
      for (int level = 1; level < levels; ++level)
        downsample(device, depthLevels[level - 1].data(), depthLevels[level].data(), levelIntrinsics[level - 1].width,
                   levelIntrinsics[level - 1].height, options.bilateralSigmaDepth);
      for (int level = 0; level < levels; ++level) {
        const Intrinsics& k = levelIntrinsics[level];
        vertexNormalMap(device, depthLevels[level].data(), liveVertices[level].data(), liveNormals[level].data(),
                        k.width, k.height, k.fx, k.fy, k.cx, k.cy, options.normalDepthJump);
      }
    });
  }

  void integrateAt(const Pose& T_world_camera, bool withColor) {
    timed("integrate", [&] {
      IntegrateParams p;
      p.volume = volume;
      p.cameraFromVolume = Rigid3f::fromPose(T_world_camera.inverse() * volumePose);
      p.fx = intrinsics.fx;
      p.fy = intrinsics.fy;
      p.cx = intrinsics.cx;
      p.cy = intrinsics.cy;
      p.width = intrinsics.width;
      p.height = intrinsics.height;
      p.minDepth = options.minDepth;
      p.maxDepth = std::min(options.maxDepth, frameMaxDepth);  // nothing to update beyond the deepest pixel
      p.bricks = bricks.data();
      p.nearWeightDepth = options.nearWeightDepth;
      detail::integrate(device, p, cleanDepth.data(), withColor ? colorImage.data() : nullptr, tsdf.data(),
                        withColor ? colors.data() : nullptr);
    });
  }

  RaycastParams raycastParams(const Pose& T_world_camera, const Intrinsics& k) const {
    RaycastParams p;
    p.volume = volume;
    p.volumeFromCamera = Rigid3f::fromPose(volumePose.inverse() * T_world_camera);
    p.cameraFromWorld = Rigid3f::fromPose(T_world_camera.inverse());
    p.fx = k.fx;
    p.fy = k.fy;
    p.cx = k.cx;
    p.cy = k.cy;
    p.width = k.width;
    p.height = k.height;
    p.minDepth = options.minDepth;
    p.stepFactor = options.raycastStepFactor;
    p.normalSpan = options.normalSpan;
    p.bricks = bricks.data();
    return p;
  }

  void raycastModel(const Pose& T_world_camera) {
    timed("raycast", [&] {
      // Every pixel, so that modelView() is a whole view; rays start just before the
      // frame's depth where it has some (the surface is almost always there), elsewhere
      // before the previous view's depth at that pixel (holes in the depth stay put).
      detail::raycast(device, raycastParams(T_world_camera, intrinsics), tsdf.data(), nullptr, cleanDepth.data(),
                      hasModelView ? modelDepth.data() : nullptr, modelVertices.data(), modelNormals.data(),
                      modelDepth.data(), nullptr, nullptr);
    });
    modelPose = T_world_camera;
    hasModelView = true;
    viewParts = 0;
  }

  /// After raycastModel at this frame's pose: this frame's intensity describes the new
  /// model maps (the next frame's photometric target).
  void keepIntensityForModel() {
    std::swap(liveIntensity, modelIntensity);
    modelHasIntensity = liveHasIntensity;
    liveHasIntensity = false;
  }

  /// Brings the model-map parts asked for to the host (once per frame) and empties the
  /// parts that are not current.
  const RaycastImages& modelView(unsigned parts) const {
    const int w = intrinsics.width, h = intrinsics.height;
    view.pose = hasModelView ? modelPose : pose;
    view.intrinsics = intrinsics;
    view.shaded = Image<Rgb8>();
    view.color = Image<Rgb8>();
    auto refresh = [&](auto& image, const auto& buffer, unsigned part) {
      if (!hasModelView || !(parts & part)) {
        if (!(viewParts & part)) image = std::decay_t<decltype(image)>();
        return;
      }
      if (viewParts & part) return;
      if (!image.sameSize(w, h)) image.resize(w, h);
      buffer.download(image.data());
      viewParts |= part;
    };
    useDevice();
    refresh(view.vertices, modelVertices, unsigned(ModelViewPart::Vertices));
    refresh(view.normals, modelNormals, unsigned(ModelViewPart::Normals));
    refresh(view.depth, modelDepth, unsigned(ModelViewPart::Depth));
    return view;
  }

  /// What the Gauss-Newton levels leave for the failure checks.
  struct Alignment {
    double lastSums[kIcpTerms] = {};  ///< the last full-resolution sums
    Eigen::Matrix<double, 6, 6> geometricA = Eigen::Matrix<double, 6, 6>::Zero();  ///< depth alone: the pose std
    Eigen::Matrix<double, 6, 6> jointA = Eigen::Matrix<double, 6, 6>::Zero();  ///< with intensity: the weakest share
    bool evaluatedFinest = false, evaluatedJoint = false;
    float gain = 1.0f;  ///< exposure of the live frame relative to the model's, re-estimated each iteration
  };

  /// Coarse-to-fine Gauss-Newton from `estimate`: the depth pairs alone (icpIterations), or
  /// with the photometric term (photometricIterations, also on the intensity-only level).
  void align(bool withIntensity, const Pose& modelFromWorld, Pose& estimate, Alignment& out) {
    for (int level = levels - 1; level >= 0; --level) {
      const Intrinsics& k = levelIntrinsics[level];
      // Levels under kMinPhotometricWidth pixels across hold too few pairs for the intensity term.
      const int iterations = !withIntensity ? (level < kGeometricLevels ? options.icpIterations[std::size_t(level)] : 0)
                             : k.width >= kMinPhotometricWidth ? options.photometricIterations[std::size_t(level)]
                                                               : 0;
      for (int iteration = 0; iteration < iterations; ++iteration) {
        IcpParams p;
        p.worldFromLive = Rigid3f::fromPose(estimate);
        p.modelFromWorld = Rigid3f::fromPose(modelFromWorld);
        p.fx = intrinsics.fx;
        p.fy = intrinsics.fy;
        p.cx = intrinsics.cx;
        p.cy = intrinsics.cy;
        p.modelWidth = intrinsics.width;
        p.modelHeight = intrinsics.height;
        p.liveWidth = k.width;
        p.liveHeight = k.height;
        p.distanceThreshold = options.icpDistanceThreshold;
        p.cosAngleThreshold = std::cos(options.icpAngleThreshold);
        p.depthWeights = options.icpDepthWeights;
        p.huber = options.icpHuber;
        if (withIntensity) {
          p.liveIntensity = liveIntensity[level].data();
          p.modelIntensity = modelIntensity[level].data();
          p.levelFx = k.fx;
          p.levelFy = k.fy;
          p.levelCx = k.cx;
          p.levelCy = k.cy;
          p.photometricWeight = options.photometricWeight;
          p.photometricHuber = options.photometricHuber;
          p.photometricGain = out.gain;
          p.liveSupport = 2;
          p.modelSupport = (2 << level) + 1;
        }
        double sums[kIcpTerms];
        icpReduce(device, p, liveVertices[level].data(), liveNormals[level].data(), modelVertices.data(),
                  modelNormals.data(), icpScratch.data(), sums);
        Eigen::Matrix<double, 6, 6> A;
        Eigen::Matrix<double, 6, 1> b;
        int t = 0;
        for (int i = 0; i < 6; ++i)
          for (int j = i; j < 6; ++j) A(i, j) = A(j, i) = sums[t++];
        for (int i = 0; i < 6; ++i) b(i) = sums[21 + i];
        if (level == 0) {
          std::copy(sums, sums + kIcpTerms, out.lastSums);
          (withIntensity ? out.jointA : out.geometricA) = A;
          (withIntensity ? out.evaluatedJoint : out.evaluatedFinest) = true;
        }
        if (withIntensity && sums[31] > 100.0 && sums[30] > 0.0) {
          const float g = float(sums[29] / sums[30]);
          if (std::isfinite(g) && g > 0.25f && g < 4.0f) out.gain = g;
        }
        if (sums[27] < 6.0) break;  // nothing to solve at this level
        const Eigen::Matrix<double, 6, 1> xi = A.ldlt().solve(b);
        if (!xi.allFinite()) break;
        estimate = orthonormalised(twistToPose(xi) * estimate);
        if (xi.head<3>().norm() < kConvergedRadians && xi.tail<3>().norm() < kConvergedMetres) break;
      }
    }
  }

  /// The joint depth + intensity levels from the depth's estimate; undone when the depth
  /// fits worse after them (a wrong minimum of the texture, colour not registered to depth).
  void refineWithIntensity(const Pose& modelFromWorld, Pose& estimate, Alignment& alignment) {
    const Pose depthEstimate = estimate;
    double depthSums[kIcpTerms];
    std::copy(alignment.lastSums, alignment.lastSums + kIcpTerms, depthSums);
    align(true, modelFromWorld, estimate, alignment);
    const double* joint = alignment.lastSums;
    if (!alignment.evaluatedJoint || !(depthSums[27] > 0.0)) return;
    const double before = std::sqrt(depthSums[28] / depthSums[27]);
    const double after = joint[27] > 0.0 ? std::sqrt(joint[28] / joint[27]) : HUGE_VAL;
    if (joint[27] < kPhotometricInlierShare * depthSums[27] ||
        after > kPhotometricResidualGrowth * before + kPhotometricResidualSlack) {
      estimate = depthEstimate;
      std::copy(depthSums, depthSums + kIcpTerms, alignment.lastSums);
      alignment.evaluatedJoint = false;
    }
  }

  /// ICP of the live pyramid against the model maps, from the last good pose (the depth's
  /// basin is wide); then, with the photometric term on and both intensities at hand, the
  /// joint refinement from there (the intensity's basin is a few pixels).
  void track(TrackingResult& result) {
    ScopedTimer timer(&timings, "track");
    Pose estimate = pose;
    const Pose modelFromWorld = modelPose.inverse();
    Alignment alignment;
    align(false, modelFromWorld, estimate, alignment);
    if (options.photometricWeight > 0.0f && liveHasIntensity && modelHasIntensity && alignment.evaluatedFinest) {
      refineWithIntensity(modelFromWorld, estimate, alignment);
      // A fast camera's step can leave both basins from the last pose; the same two
      // stages from the last motion repeated, and the lower intensity cost wins.
      if (options.photometricVelocityStart && hasVelocity) {
        Pose predicted = orthonormalised(pose * lastMotion);
        Alignment other;
        align(false, modelFromWorld, predicted, other);
        if (other.evaluatedFinest) {
          refineWithIntensity(modelFromWorld, predicted, other);
          if (other.evaluatedJoint && alignment.evaluatedJoint &&
              other.lastSums[32] / other.lastSums[31] < alignment.lastSums[32] / alignment.lastSums[31]) {
            estimate = predicted;
            alignment = other;
          }
        }
      }
    }
    const double* lastSums = alignment.lastSums;
    const bool evaluatedFinest = alignment.evaluatedFinest;
    timer.stop();

    const double inliers = evaluatedFinest ? lastSums[27] : 0.0;
    result.inliers = int(inliers);
    result.residualRms = inliers > 0 ? float(std::sqrt(lastSums[28] / inliers)) : 0.0f;
    const Pose motion = pose.inverse() * estimate;
    result.motionTranslation = motion.translation().norm();
    result.motionRotation = Eigen::AngleAxisf(motion.linear()).angle();
    if (evaluatedFinest && inliers >= options.minInliers) {
      const PoseConstraint c =
          poseConstraint(alignment.geometricA, inliers, lastSums[28], estimate.translation().cast<double>());
      result.poseStdTranslation = c.translationStd;
      result.poseStdRotation = c.rotationStd;
      result.weakestConstraint = alignment.evaluatedJoint ? float(weakestShare(alignment.jointA)) : c.weakestShare;
    }

    const double needed = std::max<double>(options.minInliers, options.minInlierFraction * result.validPixels);
    const std::int64_t framesSinceGood = std::max<std::int64_t>(1, result.frameIndex - lastGoodIndex);
    // The formal std falls as 1 / sqrt(pairs): the limit is for 640x480 and grows as
    // sqrt(640 * 480 / pixels) for smaller images.
    const float poseStdLimit =
        options.maxPoseStd * std::sqrt(float(kReferencePixels) / float(std::int64_t(intrinsics.width) * intrinsics.height));
    char text[200];
    if (!evaluatedFinest || inliers < needed) {
      std::snprintf(text, sizeof text, "too few inliers (%d < %.0f)", result.inliers, needed);
      result.reason = LostReason::TooFewInliers;
    } else if (result.residualRms > options.maxResidual) {
      std::snprintf(text, sizeof text, "large residual (%.1f mm RMS > %.1f mm)", 1e3 * result.residualRms,
                    1e3 * options.maxResidual);
      result.reason = LostReason::LargeResidual;
    } else if (result.motionTranslation > options.maxTranslation * float(framesSinceGood) ||
               result.motionRotation > options.maxRotation * float(framesSinceGood)) {
      std::snprintf(text, sizeof text, "implausible motion (%.3f m, %.1f deg in %lld frames)", result.motionTranslation,
                    result.motionRotation * 180.0 / M_PI, (long long)framesSinceGood);
      result.reason = LostReason::ImplausibleMotion;
    } else if (!std::isfinite(result.poseStdTranslation) || result.weakestConstraint < options.minConstraint ||
               (options.maxPoseStd > 0.0f && result.poseStdTranslation > poseStdLimit)) {
      std::snprintf(text, sizeof text,
                    "degenerate geometry (weakest direction %.2f%% of the constraint, limit %.2f%%; pose std %.3f mm, "
                    "limit %.3f mm; %.4f deg)",
                    100.0 * result.weakestConstraint, 100.0 * options.minConstraint, 1e3 * result.poseStdTranslation,
                    1e3 * poseStdLimit, result.poseStdRotation * 180.0 / M_PI);
      result.reason = LostReason::Degenerate;
    } else {
      result.state = TrackingState::Tracked;
      result.pose = estimate;
      return;
    }
    result.state = TrackingState::Lost;
    result.pose = pose;
    result.message = frameName(result.frameIndex) + ": lost: " + text;
  }

  void clearVolume() {
    tsdf.zero();
    colors.zero();
    bricks.zero();
  }
};

std::uint64_t volumeBytes(int voxelsPerSide, bool colorVolume) {
  const std::uint64_t voxels = std::uint64_t(voxelsPerSide) * voxelsPerSide * voxelsPerSide;
  return voxels * (sizeof(TsdfVoxel) + (colorVolume ? sizeof(ColorVoxel) : 0));
}

KinectFusion::KinectFusion(const Intrinsics& intrinsics, const FusionOptions& options, const Device& device)
    : state_(std::make_unique<State>()) {
  intrinsics.validate("fusion intrinsics");
  HF_REQUIRE(intrinsics.width >= 16 && intrinsics.height >= 16,
             "fusion: images must be at least 16x16 pixels, got " + std::to_string(intrinsics.width) + "x" +
                 std::to_string(intrinsics.height));
  options.validate();
  State& s = *state_;
  s.intrinsics = intrinsics;
  s.options = options;
  s.device = device;
  s.useDevice();
  s.initialPose = options.initialPose.value_or(Pose::Identity());
  s.pose = s.initialPose;
  if (options.volumePose) {
    s.volumePose = *options.volumePose;
  } else {
    Pose cameraFromVolume = Pose::Identity();
    cameraFromVolume.translation() =
        Eigen::Vector3f(-0.5f * options.volumeSize, -0.5f * options.volumeSize, options.volumeNearDistance);
    s.volumePose = s.initialPose * cameraFromVolume;
  }
  s.volume.n = options.voxelsPerSide;
  s.volume.voxelSize = options.voxelSize();
  s.volume.truncation = options.effectiveTruncation();
  s.volume.maxWeight = options.maxWeight;
  s.volume.worldFromVolume = Rigid3f::fromPose(s.volumePose);
  s.volume.volumeFromWorld = Rigid3f::fromPose(s.volumePose.inverse());

  const std::size_t voxels = std::size_t(s.volume.voxelCount());
  const std::string volumeName = "fusion volume (" + std::to_string(options.voxelsPerSide) + "^3 voxels)";
  s.tsdf = Buffer<TsdfVoxel>(device, voxels, volumeName + " TSDF");
  if (options.colorVolume) s.colors = Buffer<ColorVoxel>(device, voxels, volumeName + " colour");
  s.bricks = Buffer<std::uint8_t>(device, std::size_t(s.volume.brickCount()), volumeName + " bricks");

  const std::size_t pixels = std::size_t(intrinsics.width) * intrinsics.height;
  s.rawDepth = Buffer<float>(device, pixels);
  s.cleanDepth = Buffer<float>(device, pixels);
  const bool photometric = options.photometricWeight > 0.0f;
  if (options.colorVolume || photometric) s.colorImage = Buffer<Rgb8>(device, pixels);
  s.levels = photometric ? kLevels : kGeometricLevels;
  for (int level = 0; level < s.levels; ++level) {
    s.levelIntrinsics[level] = intrinsics.pyramidLevel(level);
    const std::size_t n = std::size_t(s.levelIntrinsics[level].width) * s.levelIntrinsics[level].height;
    s.depthLevels[level] = Buffer<float>(device, n);
    s.liveVertices[level] = Buffer<Float3>(device, n);
    s.liveNormals[level] = Buffer<Float3>(device, n);
    if (photometric) {
      s.liveIntensity[level] = Buffer<float>(device, n);
      s.modelIntensity[level] = Buffer<float>(device, n);
    }
  }
  s.modelVertices = Buffer<Float3>(device, pixels);
  s.modelNormals = Buffer<Float3>(device, pixels);
  s.modelDepth = Buffer<float>(device, pixels);
  if (device.isCuda()) s.icpScratch = Buffer<double>(device, kIcpScratchDoubles);
}

KinectFusion::~KinectFusion() = default;
KinectFusion::KinectFusion(KinectFusion&&) noexcept = default;
KinectFusion& KinectFusion::operator=(KinectFusion&&) noexcept = default;

TrackingResult KinectFusion::processFrame(const io::Frame& frame) {
  State& s = *state_;
  s.checkFrame(frame);
  s.useDevice();
  TrackingResult result;
  result.frameIndex = frame.index;
  result.timestamp = frame.timestamp;
  result.pose = s.pose;
  result.validPixels = s.countValid(frame.depth);
  ++s.frames;

  const int needed = std::max<int>(s.options.minInliers, int(frame.depth.pixelCount() / 100));
  if (result.validPixels < needed) {
    result.state = TrackingState::Lost;
    result.reason = LostReason::NoDepth;
    result.message = frameName(frame.index) + ": lost: no depth (" + std::to_string(result.validPixels) +
                     " valid pixels < " + std::to_string(needed) + ")";
    if (!s.empty) ++s.lostRun;
    s.hasVelocity = false;
    return result;
  }
  s.uploadAndPreprocess(frame);
  const bool withColor = s.options.colorVolume && !frame.color.empty();

  if (s.empty) {
    s.pose = s.initialPose;
    result.state = TrackingState::First;
  } else {
    s.track(result);
    if (result.state == TrackingState::Lost) {
      ++s.lostRun;
      s.hasVelocity = false;
      if (s.options.resetAfterLostFrames > 0 && s.lostRun >= s.options.resetAfterLostFrames) {
        s.clearVolume();
        result.state = TrackingState::Reset;
        result.message = frameName(frame.index) + ": reset after " + std::to_string(s.lostRun) +
                         " lost frames; the model restarts at the last good pose";
        result.pose = s.pose;
      } else {
        return result;
      }
    } else {
      s.lastMotion = s.pose.inverse() * result.pose;
      s.hasVelocity = true;
      s.pose = result.pose;
    }
  }
  s.lostRun = 0;
  s.lastGoodIndex = frame.index;
  result.pose = s.pose;
  s.integrateAt(s.pose, withColor);
  s.raycastModel(s.pose);
  s.keepIntensityForModel();
  s.empty = false;
  result.integrated = true;
  return result;
}

TrackingResult KinectFusion::integrateAtPose(const io::Frame& frame, const Pose& T_world_camera) {
  State& s = *state_;
  s.checkFrame(frame);
  HF_REQUIRE(isFinite(T_world_camera), "fusion: " + frameName(frame.index) + ": the given pose is not finite");
  s.useDevice();
  TrackingResult result;
  result.frameIndex = frame.index;
  result.timestamp = frame.timestamp;
  result.validPixels = s.countValid(frame.depth);
  result.state = s.empty ? TrackingState::First : TrackingState::Tracked;
  ++s.frames;
  s.uploadAndPreprocess(frame);
  s.pose = T_world_camera;
  result.pose = T_world_camera;
  s.integrateAt(T_world_camera, s.options.colorVolume && !frame.color.empty());
  s.raycastModel(T_world_camera);
  s.keepIntensityForModel();
  s.empty = false;
  s.lostRun = 0;
  s.lastGoodIndex = frame.index;
  result.integrated = true;
  return result;
}

void KinectFusion::reset() {
  State& s = *state_;
  s.useDevice();
  s.clearVolume();
  s.empty = true;
  s.pose = s.initialPose;
  s.frames = 0;
  s.lostRun = 0;
  s.hasModelView = false;
  s.viewParts = 0;
  s.modelHasIntensity = false;
  s.hasVelocity = false;
}

Pose KinectFusion::pose() const { return state_->pose; }
Pose KinectFusion::volumePose() const { return state_->volumePose; }
std::int64_t KinectFusion::frameCount() const { return state_->frames; }
bool KinectFusion::empty() const { return state_->empty; }
const FusionOptions& KinectFusion::options() const { return state_->options; }
const Intrinsics& KinectFusion::intrinsics() const { return state_->intrinsics; }
const Device& KinectFusion::device() const { return state_->device; }
const StageTimings& KinectFusion::timings() const { return state_->timings; }
std::uint64_t KinectFusion::volumeBytes() const {
  return fusion::volumeBytes(state_->options.voxelsPerSide, state_->options.colorVolume);
}

const RaycastImages& KinectFusion::modelView(ModelViewPart parts) const {
  return state_->modelView(unsigned(parts));
}

RaycastImages KinectFusion::raycast(const Pose& T_world_camera, const Intrinsics& intrinsics) const {
  const State& s = *state_;
  intrinsics.validate("raycast intrinsics");
  HF_REQUIRE(isFinite(T_world_camera), "fusion raycast: the pose is not finite");
  s.useDevice();
  const std::size_t pixels = std::size_t(intrinsics.width) * intrinsics.height;
  Buffer<Float3> vertices(s.device, pixels), normals(s.device, pixels);
  Buffer<float> depth(s.device, pixels);
  Buffer<Rgb8> shaded(s.device, pixels), color;
  if (s.options.colorVolume) color = Buffer<Rgb8>(s.device, pixels);
  detail::raycast(s.device, s.raycastParams(T_world_camera, intrinsics), s.tsdf.data(),
                  s.options.colorVolume ? s.colors.data() : nullptr, nullptr, nullptr, vertices.data(), normals.data(),
                  depth.data(), shaded.data(), s.options.colorVolume ? color.data() : nullptr);
  RaycastImages images;
  images.pose = T_world_camera;
  images.intrinsics = intrinsics;
  images.vertices = Image<Float3>(intrinsics.width, intrinsics.height);
  images.normals = Image<Float3>(intrinsics.width, intrinsics.height);
  images.depth = Image<float>(intrinsics.width, intrinsics.height);
  images.shaded = Image<Rgb8>(intrinsics.width, intrinsics.height);
  vertices.download(images.vertices.data());
  normals.download(images.normals.data());
  depth.download(images.depth.data());
  shaded.download(images.shaded.data());
  if (s.options.colorVolume) {
    images.color = Image<Rgb8>(intrinsics.width, intrinsics.height);
    color.download(images.color.data());
  }
  return images;
}

SurfaceMesh KinectFusion::extractMesh(const Progress* progress) const {
  const State& s = *state_;
  s.useDevice();
  std::vector<TsdfVoxel> tsdf;
  std::vector<ColorVoxel> colors;
  const TsdfVoxel* tsdfHost = s.tsdf.data();
  const ColorVoxel* colorHost = s.options.colorVolume ? s.colors.data() : nullptr;
  if (s.device.isCuda()) {
    tsdf.resize(s.tsdf.size());
    s.tsdf.download(tsdf.data());
    tsdfHost = tsdf.data();
    if (colorHost) {
      colors.resize(s.colors.size());
      s.colors.download(colors.data());
      colorHost = colors.data();
    }
  }
  return marchingCubes(s.volume, tsdfHost, colorHost, progress);
}

}  // namespace hf::fusion
