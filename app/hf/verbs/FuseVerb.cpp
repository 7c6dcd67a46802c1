// hf fuse SOURCE: KinectFusion over a source (docs/fusion.md): tracks every frame,
// fuses it into a TSDF volume, and writes the trajectory (TUM format), the mesh
// (binary PLY), a rendered view, and with --profile a per-stage timing table.

#include <cstdio>
#include <optional>
#include <sstream>
#include <string>

#include "ProgressBar.h"
#include "Verb.h"
#include "hf/core/Error.h"
#include "hf/core/Progress.h"
#include "hf/core/Timing.h"
#include "hf/fusion/KinectFusion.h"
#include "hf/io/FrameSource.h"
#include "hf/io/Png.h"
#include "hf/io/TumTrajectory.h"

namespace hf::cli {
namespace {

std::vector<double> numberList(const std::string& option, const std::string& text, std::size_t count) {
  std::vector<double> values;
  std::stringstream stream(text);
  std::string item;
  while (std::getline(stream, item, ',')) {
    try {
      std::size_t used = 0;
      values.push_back(std::stod(item, &used));
      if (used != item.size()) throw std::invalid_argument(item);
    } catch (const std::exception&) {
      throw UsageError(option + ": '" + text + "' is not a list of " + std::to_string(count) + " numbers (a,b,c)");
    }
  }
  if (values.size() != count)
    throw UsageError(option + ": '" + text + "' has " + std::to_string(values.size()) + " values, expected " +
                     std::to_string(count));
  return values;
}

}  // namespace

void declareFuse(ArgParser& parser) {
  parser.positional("SOURCE", "a TUM, 7-Scenes or dataset folder, an .oni file, or \"openni\"")
      .option({"--frames", "-n"}, "N", "process at most N frames (default: all; required for a live sensor)")
      .option({"--trajectory", "-t"}, "FILE", "write the camera trajectory (TUM format: time tx ty tz qx qy qz qw)")
      .option({"--mesh", "-m"}, "FILE.ply", "write the surface as a binary PLY mesh with vertex colours")
      .option({"--render"}, "FILE.png", "write the shaded model seen from the first camera (see --render-offset)")
      .option({"--render-color"}, "FILE.png", "write the colour model seen from the same viewpoint")
      .option({"--render-offset"}, "X,Y,Z", "move the render viewpoint by this much in the first camera's frame (metres)",
              "0,0,0")
      .flag({"--profile"}, "print a per-stage timing table (synchronises the GPU after each stage)")
      .flag({"--verbose"}, "print one line per frame: state, inliers, residual, motion")
      .group("Volume")
      .option({"--volume-size", "-ms"}, "M", "edge of the cubic volume in metres", "2")
      .option({"--voxels", "-vs"}, "N", "voxels per edge (256; 512 for room-sized scenes)", "256")
      .option({"--truncation"}, "M", "truncation distance in metres (0: 4 voxels, at least 1 cm)", "0")
      .option({"--volume-near"}, "M", "distance of the volume's near face in front of the first camera (may be negative)",
              "0.2")
      .option({"--max-weight"}, "W", "running-average weight cap", "128")
      .option({"--near-weight-depth"}, "M",
              "pixels nearer than M add (M / depth)^2 to the voxel weights, others 1 (0: all 1)", "2.5")
      .flag({"--no-color"}, "keep no colour volume (saves half the memory)")
      .group("Tracking")
      .option({"--icp-iterations"}, "A,B,C", "ICP iterations at full, half and quarter resolution", "10,5,4")
      .option({"--icp-distance"}, "M", "reject point pairs further apart than this (metres)", "0.1")
      .option({"--icp-angle"}, "DEG", "reject point pairs whose normals differ by more than this (degrees)", "20")
      .flag({"--icp-equal-weights"}, "weigh every point pair the same (default: by (1 m / depth)^3)")
      .option({"--icp-huber"}, "M", "pairs with a residual beyond M weigh M / residual (0: off)", "0.01")
      .option({"--photometric"}, "W",
              "also align the colour images' intensities, weight W m^2 per intensity^2 (0.01 is a good start; needs "
              "colour registered to depth; 0: depth alone)",
              "0")
      .option({"--normal-span"}, "N", "model normals by central differences over +-N voxels (1-4)", "2")
      .option({"--max-depth"}, "M", "ignore depth beyond this (metres)", "5")
      .option({"--max-pose-std"}, "M",
              "a frame whose pose std along its weakest direction exceeds M metres (at 640x480) is lost (degenerate; 0: off)",
              "0")
      .option({"--min-constraint"}, "F",
              "a frame whose weakest direction holds under F of the normals' information is lost (degenerate; 0: off)",
              "0.0025")
      .option({"--reset-after"}, "K", "clear the model after K consecutive lost frames (0: never)", "0")
      .flag({"--start-at-ground-truth"}, "start at the source's first ground-truth pose (world = its world frame)")
      .option({"--intrinsics"}, "FILE", "intrinsics of a TUM folder: a camera.json or one line `fx fy cx cy`")
      .epilog("Examples:\n"
              "  hf fuse ../shared/data/7scenes-redkitchen-000-299/data --volume-size 4 --voxels 512 \\\n"
              "      --volume-near -1 --trajectory t.txt --mesh m.ply --profile\n"
              "  hf ate t.txt ../shared/data/7scenes-redkitchen-000-299/data");
}

int runFuse(const VerbContext& context) {
  const ParsedArgs& args = context.args;
  const std::int64_t maxFrames = args.given("--frames") ? args.integer("--frames", 1) : 0;
  fusion::FusionOptions options;
  options.volumeSize = float(args.number("--volume-size", 0.01, 100.0));
  options.voxelsPerSide = int(args.integer("--voxels", 8, 4096));
  options.truncation = float(args.number("--truncation", 0.0, 10.0));
  options.volumeNearDistance = float(args.number("--volume-near", -100.0, 100.0));
  options.maxWeight = float(args.number("--max-weight", 1.0, 65535.0));
  options.nearWeightDepth = float(args.number("--near-weight-depth", 0.0, 100.0));
  options.colorVolume = !args.flag("--no-color");
  const std::vector<double> iterations = numberList("--icp-iterations", args.value("--icp-iterations"), 3);
  for (int i = 0; i < 3; ++i) {
    if (iterations[std::size_t(i)] < 0 || iterations[std::size_t(i)] > 100 ||
        iterations[std::size_t(i)] != double(int(iterations[std::size_t(i)])))
      throw UsageError("--icp-iterations: each value must be a whole number in [0, 100]");
    options.icpIterations[std::size_t(i)] = int(iterations[std::size_t(i)]);
  }
  options.icpDistanceThreshold = float(args.number("--icp-distance", 1e-4, 10.0));
  options.icpAngleThreshold = float(args.number("--icp-angle", 0.1, 180.0) * M_PI / 180.0);
  options.icpDepthWeights = !args.flag("--icp-equal-weights");
  options.icpHuber = float(args.number("--icp-huber", 0.0, 1.0));
  options.photometricWeight = float(args.number("--photometric", 0.0, 1000.0));
  options.normalSpan = int(args.integer("--normal-span", 1, 4));
  options.maxDepth = float(args.number("--max-depth", 0.5, 100.0));
  options.maxPoseStd = float(args.number("--max-pose-std", 0.0, 1.0));
  options.minConstraint = float(args.number("--min-constraint", 0.0, 1.0 / 3.0));
  options.resetAfterLostFrames = int(args.integer("--reset-after", 0, 1000000));
  options.profile = args.flag("--profile");
  const std::vector<double> offset = numberList("--render-offset", args.value("--render-offset"), 3);

  io::SourceOptions sourceOptions;
  if (auto file = args.optionalValue("--intrinsics")) sourceOptions.intrinsicsFile = *file;
  const auto source = io::openFrameSource(args.positional("SOURCE"), sourceOptions);
  const std::optional<std::int64_t> sourceFrames = source->frameCount();
  if (!sourceFrames && maxFrames == 0)
    throw UsageError("a live source has no end: give --frames N, how many frames to fuse");
  std::int64_t expected = sourceFrames.value_or(maxFrames);
  if (maxFrames > 0 && sourceFrames) expected = std::min(expected, maxFrames);
  const Intrinsics intrinsics = source->intrinsics();

  std::optional<io::Frame> frame = source->next();
  if (!frame) throw Error(source->location() + " has no frames");
  if (args.flag("--start-at-ground-truth")) {
    if (!frame->groundTruthPose) throw UsageError("--start-at-ground-truth: " + source->location() + " has no poses");
    options.initialPose = *frame->groundTruthPose;
  }
  fusion::KinectFusion fusion(intrinsics, options, context.device);
  context.err << "fusing " << source->location() << " on " << context.device.describe() << ": "
              << options.voxelsPerSide << "^3 voxels over " << options.volumeSize << " m ("
              << 1e3 * options.voxelSize() << " mm voxels, truncation " << 1e3 * options.effectiveTruncation()
              << " mm, " << (fusion.volumeBytes() >> 20) << " MiB)\n";

  ProgressBar bar(context.err, context.terminal);
  Progress progress(bar.callback());
  progress.setStage("fuse");
  io::TumTrajectory trajectory;
  std::optional<Pose> firstPose;
  std::int64_t processed = 0, tracked = 0, lost = 0, resets = 0;
  ScopedTimer wall(nullptr, "");
  while (frame && (maxFrames == 0 || processed < maxFrames)) {
    const fusion::TrackingResult result = fusion.processFrame(*frame);
    ++processed;
    if (args.flag("--verbose")) {
      char text[256];
      std::snprintf(text, sizeof text, "frame %lld %s: %d valid, %d inliers, rms %.2f mm, moved %.1f mm %.2f deg, pose std %.4f mm %.5f deg, weakest %.3f%%\n",
                    (long long)result.frameIndex, fusion::toString(result.state).c_str(), result.validPixels,
                    result.inliers, 1e3 * result.residualRms, 1e3 * result.motionTranslation,
                    result.motionRotation * 180.0 / M_PI, 1e3 * result.poseStdTranslation,
                    result.poseStdRotation * 180.0 / M_PI, 100.0 * result.weakestConstraint);
      context.err << text;
    }
    if (result.state == fusion::TrackingState::Lost) {
      ++lost;
      context.err << (context.terminal ? "\r" : "") << result.message << "\n";
    } else {
      if (result.state == fusion::TrackingState::Tracked) ++tracked;
      if (result.state == fusion::TrackingState::Reset) {
        ++resets;
        context.err << (context.terminal ? "\r" : "") << result.message << "\n";
      }
      if (!firstPose) firstPose = result.pose;
      trajectory.push_back(io::TimedPose{result.timestamp, result.pose});
    }
    progress.update(expected > 0 ? double(processed) / double(expected) : 1.0);
    progress.throwIfCancelled();
    if (maxFrames > 0 && processed >= maxFrames) break;
    frame = source->next();
  }
  const double seconds = wall.elapsedSeconds();
  progress.finish();
  bar.finish();

  if (auto path = args.optionalValue("--trajectory")) io::writeTumTrajectory(*path, trajectory);
  if (args.given("--render") || args.given("--render-color")) {
    Pose view = firstPose.value_or(fusion.pose());
    view.translation() += view.linear() * Eigen::Vector3f(float(offset[0]), float(offset[1]), float(offset[2]));
    const fusion::RaycastImages images = fusion.raycast(view, intrinsics);
    if (auto path = args.optionalValue("--render")) io::writePng(*path, images.shaded);
    if (auto path = args.optionalValue("--render-color")) {
      if (images.color.empty()) throw UsageError("--render-color needs the colour volume (drop --no-color)");
      io::writePng(*path, images.color);
    }
  }
  std::size_t triangles = 0;
  if (auto path = args.optionalValue("--mesh")) {
    const fusion::SurfaceMesh mesh = fusion.extractMesh();
    fusion::writePlyBinary(*path, mesh);
    triangles = mesh.triangles.size();
  }

  char line[256];
  std::snprintf(line, sizeof line, "%lld frames: %lld tracked, %lld lost, %lld resets; %.1f ms/frame (%.1f frames/s)\n",
                (long long)processed, (long long)tracked, (long long)lost, (long long)resets,
                processed ? 1e3 * seconds / double(processed) : 0.0, seconds > 0 ? double(processed) / seconds : 0.0);
  context.out << line;
  if (args.given("--trajectory"))
    context.out << "trajectory " << args.value("--trajectory") << " (" << trajectory.size() << " poses)\n";
  if (args.given("--mesh")) context.out << "mesh " << args.value("--mesh") << " (" << triangles << " triangles)\n";
  if (options.profile) {
    context.out << fusion.timings().table();
    const double perFrame = processed ? 1e3 * fusion.timings().totalSeconds() / double(processed) : 0.0;
    std::snprintf(line, sizeof line, "fusion stages: %.2f ms/frame\n", perFrame);
    context.out << line;
  }
  return 0;
}

}  // namespace hf::cli
