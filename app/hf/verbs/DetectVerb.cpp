// hf detect -if SOURCE -ifo TREE...: Hough-forest detection per frame (thesis Appendix C,
// headless). One JSON line per frame on stdout; with --out, overlay PNGs (projected boxes)
// and Hough-space projections; with --profile, frame rate and per-stage times.

#include <cstdio>
#include <filesystem>
#include <optional>
#include <string>

#include "OrientationOptions.h"
#include "ProgressBar.h"
#include "Verb.h"
#include "hf/core/Error.h"
#include "hf/core/Progress.h"
#include "hf/core/Timing.h"
#include "hf/detect/Detector.h"
#include "hf/detect/Overlay.h"
#include "hf/forest/ForestFile.h"
#include "hf/io/FrameSource.h"
#include "hf/io/Json.h"
#include "hf/io/Png.h"

namespace hf::cli {
namespace {

std::string detectionsJson(std::int64_t frame, double timestamp, const detect::FrameDetections& found) {
  io::JsonWriter w;
  w.beginObject();
  w.field("frame", frame);
  w.field("timestamp", timestamp);
  w.field("valid_pixels", found.validPixels);
  w.field("votes", found.totalVotes);
  w.key("detections");
  w.beginArray();
  for (const detect::Detection& d : found.detections) {
    w.beginObject();
    w.field("class", d.classId);
    w.field("score", d.score);
    w.key("centre");
    w.beginArray();
    for (int i = 0; i < 3; ++i) w.value(d.centre[i]);
    w.endArray();
    w.key("orientation");  // qx qy qz qw
    w.beginArray();
    w.value(d.orientation.x());
    w.value(d.orientation.y());
    w.value(d.orientation.z());
    w.value(d.orientation.w());
    w.endArray();
    w.key("size");
    w.beginArray();
    for (int i = 0; i < 3; ++i) w.value(d.size[i]);
    w.endArray();
    w.endObject();
  }
  w.endArray();
  w.endObject();
  return w.text();
}

std::string frameName(const char* prefix, std::int64_t index) {
  char name[64];
  std::snprintf(name, sizeof(name), "%s-%06lld.png", prefix, static_cast<long long>(index));
  return name;
}

}  // namespace

void declareDetect(ArgParser& parser) {
  parser.requiredOption({"--input-file", "-if"}, "SOURCE", "the frames: a TUM, 7-Scenes or dataset folder, an .oni file, or \"openni\"")
      .list({"--input-forest", "-ifo"}, "TREE", "tree files (tree-*.json.gz) or a folder holding them")
      .option({"--out", "-o"}, "DIR", "write overlay-NNNNNN.png (boxes on the image), hough-NNNNNN.png (votes seen along z) and hough-top-NNNNNN.png (seen along y) here")
      .flag({"--profile"}, "print the frame rate and the time of each stage")
      .option({"--depth"}, "D", "descend the trees to depth D (root = 1; default: the leaves)", "0")
      .option({"--stride"}, "S", "vote with every S-th pixel in x and y", "1")
      .option({"--threshold"}, "T", "minimum normalised vote mass of a detection", "0.02")
      .option({"--frames", "-n"}, "N", "stop after N frames (default: all; required for a live sensor)")
      .option({"--boxes"}, "DATASET", "take each class's box size from the annotations of this (training) dataset")
      .epilog("Example: hf detect -if /tmp/test/dataset/test-0 -ifo /tmp/forest/tree-*.json.gz --out /tmp/seen --profile");
  declareOrientationOptions(parser);
}

int runDetect(const VerbContext& context) {
  const ParsedArgs& args = context.args;
  const std::vector<std::string> treeArgs = args.values("--input-forest");
  if (treeArgs.empty()) throw UsageError("give the forest: -ifo TREE... (tree-*.json.gz files or their folder)");
  std::vector<std::filesystem::path> treePaths(treeArgs.begin(), treeArgs.end());
  detect::DetectorOptions options;
  options.depth = int(args.integer("--depth", 0, 1000));
  options.stride = int(args.integer("--stride", 1, 64));
  options.meanShift.threshold = float(args.number("--threshold", 0.0, 1.0));
  readOrientationOptions(args, options);
  if (auto boxes = args.optionalValue("--boxes")) options.classBoxSizes = detect::classBoxSizesFromDataset(*boxes);
  const std::int64_t maxFrames = args.given("--frames") ? args.integer("--frames", 1) : 0;
  const bool profile = args.flag("--profile");
  std::optional<std::filesystem::path> outFolder;
  if (auto out = args.optionalValue("--out")) {
    outFolder = *out;
    std::error_code error;
    std::filesystem::create_directories(*outFolder, error);
    if (error || !std::filesystem::is_directory(*outFolder))
      throw Error("cannot create the output folder " + *out + ": " + error.message());
  }

  const auto source = io::openFrameSource(args.value("--input-file"));
  if (!source->frameCount() && maxFrames == 0)
    throw UsageError("a live source has no end: give --frames N, how many frames to detect in");
  detect::Detector detector(forest::readForest(treePaths), options, context.device);
  const Intrinsics camera = source->intrinsics();

  ProgressBar bar(context.err, context.terminal);
  Progress progress(bar.callback());
  progress.setStage("detect");
  std::optional<std::int64_t> total = source->frameCount();
  if (total && maxFrames > 0) *total = std::min(*total, maxFrames);

  StageTimings timings;
  std::int64_t frames = 0, withoutDepth = 0;
  double seconds = 0.0;
  while (maxFrames == 0 || frames < maxFrames) {
    std::optional<io::Frame> frame;
    {
      ScopedTimer timer(profile ? &timings : nullptr, "reading");
      frame = source->next();
    }
    if (!frame) break;
    ScopedTimer all(nullptr, "");
    const detect::FrameDetections found =
        detector.detect(frame->color, frame->depth, camera, profile ? &timings : nullptr);
    seconds += all.elapsedSeconds();
    if (found.validPixels == 0) ++withoutDepth;
    context.out << detectionsJson(frame->index, frame->timestamp, found) << "\n";
    if (outFolder) {
      ScopedTimer timer(profile ? &timings : nullptr, "writing images");
      io::writePng(*outFolder / frameName("overlay", frame->index),
                   detect::renderDetectionOverlay(frame->color, found.detections, camera));
      const detect::HoughSpace space = detector.houghSpace();
      io::writePng(*outFolder / frameName("hough", frame->index), detect::renderHoughProjection(space));
      io::writePng(*outFolder / frameName("hough-top", frame->index),
                   detect::renderHoughProjection(space, 4, detect::HoughView::AlongY));
    }
    ++frames;
    if (total && *total > 0) progress.update(double(frames) / double(*total));
  }
  context.out.flush();
  progress.finish();
  bar.finish();
  if (withoutDepth > 0)
    context.err << "warning: " << withoutDepth << (withoutDepth == 1 ? " frame has" : " frames have")
                << " no valid depth; they have no detections\n";
  if (profile) {
    char line[160];
    std::snprintf(line, sizeof(line), "%lld frames on %s, depth %d, stride %d: %.2f ms/frame detection, %.1f FPS\n",
                  static_cast<long long>(frames), context.device.describe().c_str(), detector.depth(), options.stride,
                  frames ? 1e3 * seconds / double(frames) : 0.0, seconds > 0.0 ? double(frames) / seconds : 0.0);
    context.err << line << timings.table();
  }
  return 0;
}

}  // namespace hf::cli
