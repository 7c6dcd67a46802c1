// hf fuse SOURCE: KinectFusion over a source (docs/fusion.md): tracks every frame,
// fuses it into a TSDF volume, and writes the trajectory (TUM format), the mesh
// (binary PLY), a rendered view, and with --profile a per-stage timing table. The run
// is a session::FusionRun; the volume and tracking options are fusionSchema()'s.

#include <cmath>
#include <cstdio>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "ProgressBar.h"
#include "SchemaOptions.h"
#include "Verb.h"
#include "hf/core/Error.h"
#include "hf/core/Progress.h"
#include "hf/core/Timing.h"
#include "hf/fusion/FusionSchema.h"
#include "hf/fusion/KinectFusion.h"
#include "hf/io/FrameSource.h"
#include "hf/io/Png.h"
#include "hf/io/TumTrajectory.h"
#include "hf/session/FusionRun.h"
#include "hf/session/Sources.h"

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

// An option of hf fuse that sets a fusionSchema() parameter: a value, or a flag that
// turns a Boolean parameter off.
struct FusionOption {
  std::vector<std::string> names;
  std::string valueName;  ///< empty: a flag setting the parameter to false
  std::string parameter;
  std::string defaultText = {};  ///< empty: the schema's default
};

const std::vector<FusionOption>& volumeOptions() {
  static const std::vector<FusionOption> options = {
      {{"--volume-size", "-ms"}, "M", "volumeSize"},
      {{"--voxels", "-vs"}, "N", "voxelsPerSide"},
      {{"--truncation"}, "M", "truncation"},
      {{"--volume-near"}, "M", "volumeNearDistance"},
      {{"--max-weight"}, "W", "maxWeight"},
      {{"--near-weight-depth"}, "M", "nearWeightDepth"},
      {{"--no-color"}, "", "colorVolume"},
  };
  return options;
}

// After --icp-iterations. hf fuse rejects pairs beyond 20 degrees, a rounder figure
// than the engine's default of 0.35 rad.
const std::vector<FusionOption>& trackingOptions() {
  static const std::vector<FusionOption> options = {
      {{"--icp-distance"}, "M", "icpDistanceThreshold"},
      {{"--icp-angle"}, "DEG", "icpAngleThreshold", "20"},
      {{"--icp-equal-weights"}, "", "icpDepthWeights"},
      {{"--icp-huber"}, "M", "icpHuber"},
      {{"--photometric"}, "W", "photometricWeight"},
      {{"--normal-span"}, "N", "normalSpan"},
      {{"--max-depth"}, "M", "maxDepth"},
      {{"--max-pose-std"}, "M", "maxPoseStd"},
      {{"--min-constraint"}, "F", "minConstraint"},
      {{"--reset-after"}, "K", "resetAfterLostFrames"},
  };
  return options;
}

const char* const kIterationParameters[3] = {"icpIterationsFull", "icpIterationsHalf", "icpIterationsQuarter"};

const ParameterSpec& parameter(const std::string& name) {
  const Parameter<fusion::FusionOptions>* p = fusion::fusionSchema().find(name);
  if (!p) throw std::logic_error("hf fuse: no fusion parameter '" + name + "'");
  return p->spec;
}

void declareOptions(ArgParser& parser, const std::vector<FusionOption>& options) {
  for (const FusionOption& o : options) {
    if (o.valueName.empty()) {
      parser.flag(o.names, schemaHelp(parameter(o.parameter), "Off: "));
    } else {
      parser.option(o.names, o.valueName, schemaHelp(parameter(o.parameter)),
                    o.defaultText.empty() ? schemaDefaultText(fusion::fusionSchema(), o.parameter) : o.defaultText);
    }
  }
}

void readOptions(const ParsedArgs& args, const std::vector<FusionOption>& options, fusion::FusionOptions& values) {
  for (const FusionOption& o : options) {
    if (o.valueName.empty()) fusion::fusionSchema().set(values, o.parameter, !args.flag(o.names.front()));
    else setFromOption(fusion::fusionSchema(), values, o.parameter, args, o.names.front());
  }
}

void readIterations(const ParsedArgs& args, fusion::FusionOptions& values) {
  const std::vector<double> iterations = numberList("--icp-iterations", args.value("--icp-iterations"), 3);
  for (std::size_t i = 0; i < 3; ++i) {
    const ParameterSpec& spec = parameter(kIterationParameters[i]);
    if (iterations[i] < spec.minimum || iterations[i] > spec.maximum || iterations[i] != std::floor(iterations[i]))
      throw UsageError("--icp-iterations: each value must be a whole number in [" +
                       parameterValueText(std::int64_t(spec.minimum)) + ", " +
                       parameterValueText(std::int64_t(spec.maximum)) + "]");
    fusion::fusionSchema().set(values, kIterationParameters[i], std::int64_t(iterations[i]));
  }
}

std::string iterationsDefault() {
  std::string text;
  for (const char* name : kIterationParameters) {
    if (!text.empty()) text += ',';  // not ("," + ...): GCC 12 -Wrestrict false positive
    text += schemaDefaultText(fusion::fusionSchema(), name);
  }
  return text;
}

void printVerbose(std::ostream& err, const fusion::TrackingResult& result) {
  char text[256];
  std::snprintf(text, sizeof text,
                "frame %lld %s: %d valid, %d inliers, rms %.2f mm, moved %.1f mm %.2f deg, pose std %.4f mm %.5f deg, "
                "weakest %.3f%%\n",
                (long long)result.frameIndex, fusion::toString(result.state).c_str(), result.validPixels,
                result.inliers, 1e3 * result.residualRms, 1e3 * result.motionTranslation,
                result.motionRotation * 180.0 / M_PI, 1e3 * result.poseStdTranslation,
                result.poseStdRotation * 180.0 / M_PI, 100.0 * result.weakestConstraint);
  err << text;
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
      .group("Volume");
  declareOptions(parser, volumeOptions());
  const ParameterSpec& iterations = parameter(kIterationParameters[0]);
  parser.group("Tracking")
      .option({"--icp-iterations"}, "A,B,C",
              "ICP iterations at full, half and quarter resolution [" + parameterValueText(std::int64_t(iterations.minimum)) +
                  " to " + parameterValueText(std::int64_t(iterations.maximum)) + " each]",
              iterationsDefault());
  declareOptions(parser, trackingOptions());
  parser.flag({"--start-at-ground-truth"}, "start at the source's first ground-truth pose (world = its world frame)")
      .option({"--intrinsics"}, "FILE", "intrinsics of a TUM folder: a camera.json or one line `fx fy cx cy`")
      .epilog("Examples:\n"
              "  hf fuse ../shared/data/7scenes-redkitchen-000-299/data --volume-size 4 --voxels 512 \\\n"
              "      --volume-near -1 --trajectory t.txt --mesh m.ply --profile\n"
              "  hf ate t.txt ../shared/data/7scenes-redkitchen-000-299/data");
}

int runFuse(const VerbContext& context) {
  const ParsedArgs& args = context.args;
  session::FusionRunOptions runOptions;
  runOptions.maxFrames = args.given("--frames") ? args.integer("--frames", 1) : 0;
  runOptions.startAtGroundTruth = args.flag("--start-at-ground-truth");
  runOptions.copyFrame = false;
  fusion::FusionOptions options;
  readOptions(args, volumeOptions(), options);
  readIterations(args, options);
  readOptions(args, trackingOptions(), options);
  options.profile = args.flag("--profile");
  const std::vector<double> offset = numberList("--render-offset", args.value("--render-offset"), 3);

  session::SourceOptions sourceOptions;
  if (auto file = args.optionalValue("--intrinsics")) sourceOptions.intrinsicsFile = *file;
  auto source = session::openSource(args.positional("SOURCE"), sourceOptions);
  if (!source->frameCount() && runOptions.maxFrames == 0)
    throw UsageError("a live source has no end: give --frames N, how many frames to fuse");
  if (runOptions.startAtGroundTruth && !source->hasGroundTruth())
    throw UsageError("--start-at-ground-truth: " + source->location() + " has no poses");
  const Intrinsics intrinsics = source->intrinsics();
  session::FusionRun run(std::move(source), options, context.device, runOptions);
  const fusion::FusionOptions& used = run.fusion().options();
  context.err << "fusing " << run.source().location() << " on " << context.device.describe() << ": "
              << used.voxelsPerSide << "^3 voxels over " << used.volumeSize << " m (" << 1e3 * used.voxelSize()
              << " mm voxels, truncation " << 1e3 * used.effectiveTruncation() << " mm, "
              << (run.fusion().volumeBytes() >> 20) << " MiB)\n";

  ProgressBar bar(context.err, context.terminal);
  Progress progress(bar.callback());
  const bool verbose = args.flag("--verbose");
  const session::FusionCounts counts = run.run(progress, [&](const session::FusionSnapshot& frame) {
    if (verbose) printVerbose(context.err, frame.tracking);
    if (frame.tracking.state == fusion::TrackingState::Lost || frame.tracking.state == fusion::TrackingState::Reset)
      context.err << (context.terminal ? "\r" : "") << frame.tracking.message << "\n";
  });
  const double seconds = run.seconds();
  bar.finish();

  if (auto path = args.optionalValue("--trajectory")) io::writeTumTrajectory(*path, run.trajectory());
  if (args.given("--render") || args.given("--render-color")) {
    Pose view = run.firstPose().value_or(run.fusion().pose());
    view.translation() += view.linear() * Eigen::Vector3f(float(offset[0]), float(offset[1]), float(offset[2]));
    const fusion::RaycastImages images = run.render(view, intrinsics);
    if (auto path = args.optionalValue("--render")) io::writePng(*path, images.shaded);
    if (auto path = args.optionalValue("--render-color")) {
      if (images.color.empty()) throw UsageError("--render-color needs the colour volume (drop --no-color)");
      io::writePng(*path, images.color);
    }
  }
  std::size_t triangles = 0;
  if (auto path = args.optionalValue("--mesh")) {
    const fusion::SurfaceMesh mesh = run.mesh();
    fusion::writePlyBinary(*path, mesh);
    triangles = mesh.triangles.size();
  }

  const std::int64_t processed = counts.processed;
  char line[256];
  std::snprintf(line, sizeof line, "%lld frames: %lld tracked, %lld lost, %lld resets; %.1f ms/frame (%.1f frames/s)\n",
                (long long)processed, (long long)counts.tracked, (long long)counts.lost, (long long)counts.resets,
                processed ? 1e3 * seconds / double(processed) : 0.0, seconds > 0 ? double(processed) / seconds : 0.0);
  context.out << line;
  if (args.given("--trajectory"))
    context.out << "trajectory " << args.value("--trajectory") << " (" << run.trajectory().size() << " poses)\n";
  if (args.given("--mesh")) context.out << "mesh " << args.value("--mesh") << " (" << triangles << " triangles)\n";
  if (options.profile) {
    context.out << run.fusion().timings().table();
    const double perFrame = processed ? 1e3 * run.fusion().timings().totalSeconds() / double(processed) : 0.0;
    std::snprintf(line, sizeof line, "fusion stages: %.2f ms/frame\n", perFrame);
    context.out << line;
  }
  return 0;
}

}  // namespace hf::cli
