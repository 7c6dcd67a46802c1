// hf detect -if SOURCE -ifo TREE...: Hough-forest detection per frame (thesis Appendix C,
// headless). One JSON line per frame on stdout; with --out, overlay PNGs (projected boxes)
// and Hough-space projections; with --profile, frame rate and per-stage times. The work
// is a session::DetectionSession run (hf/session/DetectionSession.h).

#include <cstdio>
#include <filesystem>
#include <string>

#include "OrientationOptions.h"
#include "ProgressBar.h"
#include "Verb.h"
#include "hf/core/Error.h"
#include "hf/core/Progress.h"
#include "hf/detect/DetectionJson.h"
#include "hf/detect/Detector.h"
#include "hf/forest/ForestFile.h"
#include "hf/io/FrameSource.h"
#include "hf/session/DetectionSession.h"

namespace hf::cli {

void declareDetect(ArgParser& parser) {
  parser.requiredOption({"--input-file", "-if"}, "SOURCE", "the frames: a TUM, 7-Scenes or dataset folder, an .oni file, or \"openni\"")
      .list({"--input-forest", "-ifo"}, "TREE", "tree files (tree-*.json.gz) or a folder holding them")
      .option({"--out", "-o"}, "DIR", "write overlay-NNNNNN.png (boxes on the image), hough-NNNNNN.png (votes seen along z) and hough-top-NNNNNN.png (seen along y) here")
      .flag({"--profile"}, "print the frame rate and the time of each stage");
  declareDetectionOption(parser, "depth");
  declareDetectionOption(parser, "stride");
  declareDetectionOption(parser, "threshold");
  parser.option({"--frames", "-n"}, "N", "stop after N frames (default: all; required for a live sensor)")
      .option({"--boxes"}, "DATASET", "take each class's box size from the annotations of this (training) dataset")
      .epilog("Example: hf detect -if /tmp/test/dataset/test-0 -ifo /tmp/forest/tree-*.json.gz --out /tmp/seen --profile");
  declareOrientationOptions(parser);
}

int runDetect(const VerbContext& context) {
  const ParsedArgs& args = context.args;
  const std::vector<std::string> treeArgs = args.values("--input-forest");
  if (treeArgs.empty()) throw UsageError("give the forest: -ifo TREE... (tree-*.json.gz files or their folder)");
  std::vector<std::filesystem::path> treePaths(treeArgs.begin(), treeArgs.end());
  session::DetectionSessionOptions options;
  for (const char* parameter : {"depth", "stride", "threshold"}) readDetectionOption(args, parameter, options.detector);
  readOrientationOptions(args, options.detector);
  if (auto boxes = args.optionalValue("--boxes"))
    options.detector.classBoxSizes = detect::classBoxSizesFromDataset(*boxes);
  options.maxFrames = args.given("--frames") ? args.integer("--frames", 1) : 0;
  options.stageTimes = args.flag("--profile");
  session::DetectionRunOptions run;
  if (auto out = args.optionalValue("--out")) {
    run.imageFolder = *out;
    std::error_code error;
    std::filesystem::create_directories(*run.imageFolder, error);
    if (error || !std::filesystem::is_directory(*run.imageFolder))
      throw Error("cannot create the output folder " + *out + ": " + error.message());
  }

  auto source = io::openFrameSource(args.value("--input-file"));
  if (!source->frameCount() && options.maxFrames == 0)
    throw UsageError("a live source has no end: give --frames N, how many frames to detect in");
  session::DetectionSession detection(std::move(source), forest::readForest(treePaths), context.device, options);

  ProgressBar bar(context.err, context.terminal);
  Progress progress(bar.callback());
  const session::DetectionRunSummary summary = session::runDetection(
      detection,
      [&](const session::DetectionSnapshot& s) {
        context.out << detect::detectionsToJson(s.frameIndex, s.timestamp, s.found) << "\n";
      },
      run, progress);
  context.out.flush();
  bar.finish();
  if (summary.framesWithoutDepth > 0)
    context.err << "warning: " << summary.framesWithoutDepth
                << (summary.framesWithoutDepth == 1 ? " frame has" : " frames have")
                << " no valid depth; they have no detections\n";
  if (options.stageTimes) {
    const double frames = double(summary.frames), seconds = summary.detectSeconds;
    char line[160];
    std::snprintf(line, sizeof(line), "%lld frames on %s, depth %d, stride %d: %.2f ms/frame detection, %.1f FPS\n",
                  static_cast<long long>(summary.frames), context.device.describe().c_str(),
                  detection.detector().depth(), detection.detectorOptions().stride,
                  summary.frames ? 1e3 * seconds / frames : 0.0, seconds > 0.0 ? frames / seconds : 0.0);
    context.err << line << detection.timings().table();
  }
  return 0;
}

}  // namespace hf::cli
