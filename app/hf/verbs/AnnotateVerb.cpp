// hf annotate -if SOURCE -wtd DIR [-ms 2] [-vs 256] --boxes B.json: the thesis's
// ground_truth tool without its window (Appendix A). Frames are tracked and fused
// (KinectFusion), world-frame boxes give every frame's object poses and masks, and the
// frames go to a dataset folder (DESIGN.md). Boxes come from a boxes.json (as hf synth
// writes), from a project file, or from one click each on the model (--click). The run
// is session::annotateSource (a session::AnnotationSession); the project's settings
// are annotationSchema()'s, merged over the project file by annotate::mergeProject.

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iomanip>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "ProgressBar.h"
#include "SchemaOptions.h"
#include "Verb.h"
#include "hf/annotate/AnnotationPipeline.h"
#include "hf/annotate/AnnotationProject.h"
#include "hf/annotate/AnnotationSchema.h"
#include "hf/annotate/BoxesFile.h"
#include "hf/annotate/MaskSheet.h"
#include "hf/annotate/Placement.h"
#include "hf/io/Png.h"
#include "hf/core/Error.h"
#include "hf/core/Progress.h"
#include "hf/io/FrameSource.h"
#include "hf/session/AnnotateSource.h"
#include "hf/session/Sources.h"

namespace hf::cli {
namespace {

Eigen::Vector3f parseSize(const std::string& text) {
  float x = 0, y = 0, z = 0;
  char end = 0;
  if (std::sscanf(text.c_str(), "%f,%f,%f%c", &x, &y, &z, &end) != 3 || !(x > 0) || !(y > 0) || !(z > 0) ||
      !std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z))
    throw UsageError("--box-size: '" + text + "' is not three positive lengths in metres (e.g. 0.5,0.5,0.9) or fit");
  return {x, y, z};
}

// An option of hf annotate that sets an annotationSchema() setting of the project.
struct SettingOption {
  enum class Kind { Value, On, Off };  // a value, or a flag setting a Boolean true or false
  std::vector<std::string> names;
  std::string parameter;
  Kind kind = Kind::Value;
  std::string valueName = {};
};

const ParameterSpec& setting(const std::string& name) {
  const Parameter<annotate::AnnotationProject>* p = annotate::annotationSchema().find(name);
  if (!p) throw std::logic_error("hf annotate: no annotation setting '" + name + "'");
  return p->spec;
}

const SettingOption kModelSize{{"--model-size", "-ms"}, "volumeSize", SettingOption::Kind::Value, "M"};
const SettingOption kVoxels{{"--volumetric-size", "-vs"}, "volumeVoxels", SettingOption::Kind::Value, "N"};
const SettingOption kGroundTruth{{"--use-gt-poses"}, "groundTruthPoses", SettingOption::Kind::On};
const SettingOption kEvery{{"--every", "-k"}, "every", SettingOption::Kind::Value, "N"};
const SettingOption kPhotometric{{"--photometric"}, "photometricWeight", SettingOption::Kind::Value, "W"};
const SettingOption kDepthTolerance{{"--depth-tolerance"}, "depthTolerance", SettingOption::Kind::Value, "M"};
const SettingOption kNoLivePoints{{"--no-live-points"}, "labelLivePoints", SettingOption::Kind::Off};
const SettingOption kLivePoints{{"--live-points"}, "labelLivePoints", SettingOption::Kind::On};
const SettingOption kNoFillGaps{{"--no-fill-gaps"}, "fillGaps", SettingOption::Kind::Off};
const SettingOption kGapNeighbours{{"--gap-neighbours"}, "gapNeighbours", SettingOption::Kind::Value, "N"};
const SettingOption kNoLiveSupport{{"--no-live-support"}, "liveSupport", SettingOption::Kind::Off};
const SettingOption kMinVisible{{"--min-visible"}, "minVisibleFraction", SettingOption::Kind::Value, "F"};

// Every setting option, in the order the command line's settings are applied.
const SettingOption* const kSettings[] = {
    &kModelSize,  &kVoxels,       &kGroundTruth,  &kEvery,          &kPhotometric,   &kDepthTolerance,
    &kNoLivePoints, &kLivePoints, &kNoFillGaps, &kGapNeighbours, &kNoLiveSupport, &kMinVisible};

void declare(ArgParser& parser, const SettingOption& o) {
  const ParameterSpec& spec = setting(o.parameter);
  switch (o.kind) {
    case SettingOption::Kind::Value:
      parser.option(o.names, o.valueName, schemaHelp(spec),
                    schemaDefaultText(annotate::annotationSchema(), o.parameter));
      break;
    case SettingOption::Kind::On: parser.flag(o.names, schemaHelp(spec)); break;
    case SettingOption::Kind::Off: parser.flag(o.names, schemaHelp(spec, "Off: ")); break;
  }
}

// The settings given on the command line, which override the project file's.
std::vector<std::pair<std::string, ParameterValue>> givenSettings(const ParsedArgs& args) {
  if (args.flag("--live-points") && args.flag("--no-live-points"))
    throw UsageError("--live-points and --no-live-points contradict each other");
  std::vector<std::pair<std::string, ParameterValue>> settings;
  for (const SettingOption* o : kSettings) {
    const std::string& option = o->names.front();
    if (o->kind == SettingOption::Kind::Value) {
      if (args.given(option)) settings.emplace_back(o->parameter, schemaValue(args, option, setting(o->parameter)));
    } else if (args.flag(option)) {
      settings.emplace_back(o->parameter, o->kind == SettingOption::Kind::On);
    }
  }
  return settings;
}

}  // namespace

void declareAnnotate(ArgParser& parser) {
  parser.group("Thesis options (ground_truth)")
      .option({"--input-file", "-if"}, "SOURCE",
              "a TUM, 7-Scenes or dataset folder or an .oni file (default: the live sensor, \"openni\")")
      .requiredOption({"--write-training-data", "-wtd"}, "DIR", "the dataset folder to write");
  declare(parser, kModelSize);
  declare(parser, kVoxels);
  parser.group("Boxes")
      .option({"--boxes"}, "B.json", "world-frame boxes (the boxes.json hf synth writes)")
      .list({"--click"}, "U,V[@F]", "place a box with one click on the model render at pixel U,V of frame F (default 0)")
      .option({"--class"}, "C", "class of the boxes placed by --click", "1")
      .option({"--box-size"}, "SX,SY,SZ|fit",
              "edge lengths in metres of the boxes placed by --click, or fit: each box fitted to the clicked "
              "object (yaw, size and centre from its model points above the floor)",
              "0.5,0.5,0.9")
      .option({"--project"}, "P.json",
              "annotation project: read when it exists (source, volume, boxes and edits), written at the end")
      .group("Annotation");
  declare(parser, kGroundTruth);
  declare(parser, kEvery);
  parser.option({"--frames", "-n"}, "N", "read at most N source frames (required for a live sensor)");
  for (const SettingOption* o : {&kPhotometric, &kDepthTolerance, &kNoLivePoints, &kLivePoints, &kNoFillGaps,
                                 &kGapNeighbours, &kNoLiveSupport, &kMinVisible})
    declare(parser, *o);
  parser.flag({"--append"}, "add the frames to an existing dataset with the same camera")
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
  annotate::AnnotationProject base;
  std::optional<std::filesystem::path> projectPath;
  if (auto p = args.optionalValue("--project")) {
    projectPath = *p;
    std::error_code ec;
    if (std::filesystem::exists(*projectPath, ec)) base = annotate::readProjectFile(*projectPath);
  }
  annotate::ProjectOverrides overrides;
  if (args.given("--input-file")) overrides.source = args.value("--input-file");
  overrides.settings = givenSettings(args);
  if (auto boxes = args.optionalValue("--boxes")) overrides.boxes = annotate::readBoxesFile(*boxes);
  annotate::AnnotationProject project = annotate::mergeProject(std::move(base), overrides);

  annotate::AnnotationRun run;
  const int classId = int(args.integer("--class", 1, 65535));
  const bool fitSize = args.value("--box-size") == "fit";
  const Eigen::Vector3f size = fitSize ? annotate::defaultBoxSize(classId) : parseSize(args.value("--box-size"));
  for (const std::string& text : args.values("--click")) {
    annotate::ClickRequest click;
    try {
      click = annotate::parseClick(text);
    } catch (const Error& e) {
      throw UsageError(std::string("--click: ") + e.what());
    }
    click.classId = classId;
    click.size = size;
    click.fitSize = fitSize;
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

  const auto source = session::openSource(project.source);
  io::DatasetWriter::Options writerOptions;
  writerOptions.threads = int(args.integer("--threads", 0, 1024));
  writerOptions.png.compressionLevel = int(args.integer("--png-level", 0, 9));
  writerOptions.append = args.flag("--append");
  annotate::DatasetSink sink(args.value("--write-training-data"), io::DatasetInfo{source->intrinsics(), 0.001},
                             writerOptions);

  ProgressBar bar(context.err, context.terminal);
  Progress progress(bar.callback());
  const annotate::AnnotationSummary summary = session::annotateSource(*source, project, sink, context.device, run, progress);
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
