// hf annotate -if SOURCE -wtd DIR [-ms 2] [-vs 256] --boxes B.json: the thesis's
// ground_truth tool without its window (Appendix A). Frames are tracked and fused
// (KinectFusion), world-frame boxes give every frame's object poses and masks, and the
// frames go to a dataset folder (DESIGN.md). Boxes come from a boxes.json (as hf synth
// writes), from a project file, or from one click each on the model (--click).

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iomanip>
#include <optional>
#include <sstream>
#include <string>

#include "ProgressBar.h"
#include "Verb.h"
#include "hf/annotate/AnnotationPipeline.h"
#include "hf/annotate/AnnotationProject.h"
#include "hf/annotate/BoxesFile.h"
#include "hf/annotate/MaskSheet.h"
#include "hf/annotate/Placement.h"
#include "hf/io/Png.h"
#include "hf/core/Error.h"
#include "hf/core/Progress.h"
#include "hf/io/FrameSource.h"

namespace hf::cli {
namespace {

// "u,v" or "u,v@frame".
annotate::ClickRequest parseClick(const std::string& text) {
  annotate::ClickRequest click;
  int u = 0, v = 0;
  long long frame = 0;
  char end = 0;
  const bool withFrame = std::sscanf(text.c_str(), "%d,%d@%lld%c", &u, &v, &frame, &end) == 3;
  const bool plain = !withFrame && std::sscanf(text.c_str(), "%d,%d%c", &u, &v, &end) == 2;
  if ((!withFrame && !plain) || u < 0 || v < 0 || frame < 0)
    throw UsageError("--click: '" + text + "' is not a pixel; use u,v or u,v@frame (e.g. 320,240@15)");
  click.u = u;
  click.v = v;
  click.frame = withFrame ? frame : 0;
  return click;
}

Eigen::Vector3f parseSize(const std::string& text) {
  float x = 0, y = 0, z = 0;
  char end = 0;
  if (std::sscanf(text.c_str(), "%f,%f,%f%c", &x, &y, &z, &end) != 3 || !(x > 0) || !(y > 0) || !(z > 0) ||
      !std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z))
    throw UsageError("--box-size: '" + text + "' is not three positive lengths in metres (e.g. 0.5,0.5,0.9)");
  return {x, y, z};
}

}  // namespace

void declareAnnotate(ArgParser& parser) {
  parser.group("Thesis options (ground_truth)")
      .option({"--input-file", "-if"}, "SOURCE",
              "a TUM, 7-Scenes or dataset folder or an .oni file (default: the live sensor, \"openni\")")
      .requiredOption({"--write-training-data", "-wtd"}, "DIR", "the dataset folder to write")
      .option({"--model-size", "-ms"}, "M", "edge length of the cubic KinectFusion volume, metres (with --use-gt-poses the most: fitted to the boxes)", "2")
      .option({"--volumetric-size", "-vs"}, "N", "voxels per side of the volume", "256")
      .group("Boxes")
      .option({"--boxes"}, "B.json", "world-frame boxes (the boxes.json hf synth writes)")
      .list({"--click"}, "U,V[@F]", "place a box with one click on the model render at pixel U,V of frame F (default 0)")
      .option({"--class"}, "C", "class of the boxes placed by --click", "1")
      .option({"--box-size"}, "SX,SY,SZ", "edge lengths in metres of the boxes placed by --click", "0.5,0.5,0.9")
      .option({"--project"}, "P.json",
              "annotation project: read when it exists (source, volume, boxes and edits), written at the end")
      .group("Annotation")
      .flag({"--use-gt-poses"}, "use the source's ground-truth camera poses instead of tracking")
      .option({"--every", "-k"}, "N", "annotate every N-th frame of the source", "1")
      .option({"--frames", "-n"}, "N", "read at most N source frames (required for a live sensor)")
      .option({"--photometric"}, "W",
              "tracking also aligns the colour images' intensities, weight W (0: depth alone, for colour not registered "
              "to depth)",
              "0.01")
      .option({"--depth-tolerance"}, "M", "metres: label only where the live depth agrees with the model (0: off)", "0")
      .flag({"--no-live-points"}, "label from the model only, not also from live depth points inside a box")
      .flag({"--live-points"}, "also label pixels whose live depth point lies inside a box (the default)")
      .flag({"--no-fill-gaps"}, "leave pixels without model or live depth unlabelled (default: their neighbours' label)")
      .option({"--gap-neighbours"}, "N", "labelled neighbours (of 8) a gap needs to take their label, 1 to 8",
              std::to_string(annotate::kDefaultGapNeighbours))
      .flag({"--no-live-support"},
            "let model hits label pixels the live depth contradicts (the masks before session 5; docs/annotate.md)")
      .option({"--min-visible"}, "F", "leave out objects with a smaller visible fraction, 0..1", "0.1")
      .flag({"--append"}, "add the frames to an existing dataset with the same camera")
      .option({"--threads"}, "T", "writer threads (0: one per core)", "0")
      .option({"--png-level"}, "L", "zlib level of the depth and mask PNGs, 0 to 9", "1")
      .flag({"--profile"}, "print a per-stage timing table")
      .option({"--contact-sheet"}, "PNG", "afterwards, write a contact sheet of the masks over colour")
      .option({"--sheet-layout"}, "CxR", "columns x rows of the contact sheet", "4x3")
      .option({"--sheet-width"}, "W", "pixels per contact-sheet tile", "200")
      .epilog(
          "Examples:\n"
          "  hf synth --preset chairs-train --frames 60 --out /tmp/synth\n"
          "  hf annotate -if /tmp/synth/tum/lounge-class1-q0-near -wtd /tmp/train/q0-near \\\n"
          "      --boxes /tmp/synth/tum/lounge-class1-q0-near/boxes.json\n"
          "  hf annotate -if ../shared/data/7scenes-redkitchen-000-299/data -wtd /tmp/kitchen \\\n"
          "      -ms 3 --click 400,300@20 --class 1 --project /tmp/kitchen.json\n"
          "Frames where tracking is lost and frames before any box exists are not written.");
}

int runAnnotate(const VerbContext& context) {
  const ParsedArgs& args = context.args;
  annotate::AnnotationProject project;
  std::optional<std::filesystem::path> projectPath;
  if (auto p = args.optionalValue("--project")) {
    projectPath = *p;
    std::error_code ec;
    if (std::filesystem::exists(*projectPath, ec)) project = annotate::readProjectFile(*projectPath);
  }
  if (args.given("--input-file")) project.source = args.value("--input-file");
  if (project.source.empty()) project.source = "openni";
  if (project.source != "openni")  // the project file must find it from anywhere
    project.source = std::filesystem::absolute(project.source).lexically_normal().string();
  if (args.given("--model-size") || !projectPath) project.volume.size = float(args.number("--model-size", 0.05, 100.0));
  if (args.given("--volumetric-size") || !projectPath)
    project.volume.voxels = int(args.integer("--volumetric-size", 16, 1024));
  if (args.flag("--use-gt-poses")) project.useGroundTruthPoses = true;
  if (args.flag("--live-points") && args.flag("--no-live-points"))
    throw UsageError("--live-points and --no-live-points contradict each other");
  if (args.flag("--live-points")) project.mask.labelLivePoints = true;
  if (args.flag("--no-live-points")) project.mask.labelLivePoints = false;
  if (args.flag("--no-fill-gaps")) project.mask.fillGaps = false;
  if (args.given("--gap-neighbours") || !projectPath)
    project.mask.gapNeighbours = int(args.integer("--gap-neighbours", 1, 8));
  if (args.flag("--no-live-support")) project.mask.liveSupport = false;
  if (args.given("--photometric") || !projectPath)
    project.tracking.photometricWeight = float(args.number("--photometric", 0.0, 1000.0));
  if (args.given("--every") || !projectPath) project.every = int(args.integer("--every", 1, 1000000));
  if (args.given("--depth-tolerance") || !projectPath)
    project.mask.depthTolerance = float(args.number("--depth-tolerance", 0.0, 10.0));
  if (args.given("--min-visible") || !projectPath) project.mask.minVisibleFraction = float(args.number("--min-visible", 0.0, 1.0));
  if (auto boxes = args.optionalValue("--boxes"))
    for (const annotate::WorldBox& box : annotate::readBoxesFile(*boxes)) project.setBox(0, box);

  annotate::AnnotationRun run;
  const int classId = int(args.integer("--class", 1, 65535));
  const Eigen::Vector3f size = parseSize(args.value("--box-size"));
  for (const std::string& text : args.values("--click")) {
    annotate::ClickRequest click = parseClick(text);
    click.classId = classId;
    click.size = size;
    run.clicks.push_back(click);
  }
  if (project.edits.empty() && run.clicks.empty())
    throw UsageError("no boxes: give --boxes B.json, --click U,V[@F] or a --project with boxes");
  if (args.given("--frames")) run.maxFrames = args.integer("--frames", 1);

  annotate::MaskSheetOptions sheet;
  char end = 0;
  if (std::sscanf(args.value("--sheet-layout").c_str(), "%dx%d%c", &sheet.columns, &sheet.rows, &end) != 2 ||
      sheet.columns < 1 || sheet.rows < 1 || sheet.columns > 32 || sheet.rows > 32)
    throw UsageError("--sheet-layout: '" + args.value("--sheet-layout") + "' is not CxR (e.g. 4x3)");
  sheet.thumbnailWidth = int(args.integer("--sheet-width", 16, 4096));

  const auto source = io::openFrameSource(project.source);
  if (!project.intrinsics) project.intrinsics = source->intrinsics();
  io::DatasetWriter::Options writerOptions;
  writerOptions.threads = int(args.integer("--threads", 0, 1024));
  writerOptions.png.compressionLevel = int(args.integer("--png-level", 0, 9));
  writerOptions.append = args.flag("--append");
  annotate::DatasetSink sink(args.value("--write-training-data"), io::DatasetInfo{source->intrinsics(), 0.001},
                             writerOptions);

  ProgressBar bar(context.err, context.terminal);
  Progress progress(bar.callback());
  const annotate::AnnotationSummary summary = annotate::annotateSource(*source, project, sink, context.device, run, progress);
  bar.finish();
  if (projectPath) annotate::writeProjectFile(*projectPath, project);

  context.out << "annotated " << summary.framesWritten << (summary.framesWritten == 1 ? " frame" : " frames") << " ("
              << summary.objectsWritten << " objects, " << summary.framesLost << " lost) of " << source->location()
              << " into " << sink.location() << "; " << summary.framesRead << " frames in " << std::fixed
              << std::setprecision(1) << summary.seconds << " s = " << std::setprecision(2)
              << summary.framesPerSecond() << " frames/s on " << context.device.toString() << "\n";
  if (projectPath) context.out << "project: " << projectPath->string() << "\n";
  if (auto sheetPath = args.optionalValue("--contact-sheet")) {
    io::writePng(*sheetPath, annotate::makeMaskSheet(sink.location(), sheet), io::PngWriteOptions{9});
    context.out << "contact sheet: " << *sheetPath << "\n";
  }
  if (args.flag("--profile")) {
    context.out << "stage           calls   total ms    mean ms\n";
    for (const StageTiming& stage : summary.stages) {
      char line[128];
      std::snprintf(line, sizeof line, "%-14s %6ld %10.1f %10.2f\n", stage.name.c_str(), stage.calls,
                    stage.totalSeconds * 1e3, stage.meanMilliseconds());
      context.out << line;
    }
  }
  return 0;
}

}  // namespace hf::cli
