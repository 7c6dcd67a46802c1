#include "ui/app/CommandLine.h"

#include <QCoreApplication>

#include "hf/Config.h"

namespace hf::ui {

void addCommandLineOptions(QCommandLineParser& parser) {
  parser.setApplicationDescription(
      QCoreApplication::translate("houghfusion",
                                  "The HoughFusion window: KinectFusion annotation of RGB-D videos, Hough-forest\n"
                                  "training and live detection.\n"
                                  "With -platform offscreen and --play, --write-training-data, --detect or --screenshot\n"
                                  "it runs the same window without a display and exits when done."));
  parser.addHelpOption();
  parser.addVersionOption();
  parser.addOptions({
      {"open",
       "Open SOURCE: a TUM, 7-Scenes or dataset folder, an .oni file, openni[:URI], "
       "synth:PRESET[/SEQUENCE] or SCENE.json[/SEQUENCE].",
       "SOURCE"},
      {"project", "Open the annotation project P (its source unless --open is given).", "P"},
      {"boxes", "Add the boxes of boxes.json B from the first frame on.", "B"},
      {"play", "Play N frames, then stop (default with --write-training-data: all; else 1).", "N"},
      {"write-training-data", "Write the annotated frames to the dataset folder DIR.", "DIR"},
      {"screenshot", "When done, write a PNG of the window (or of --dock) to OUT.", "OUT"},
      {"dock",
       "The dock --screenshot grabs: rgb, depth, model, mask, timeline, source, or all "
       "(OUT-<dock>.png for each).",
       "NAME"},
      {"device", "Compute device D: auto, cpu, cuda or cuda:N.", "D"},
      {"select", "Select box ID for --screenshot (its gizmo and the Box dock show it).", "ID"},
      {"model-view",
       "The model view's camera for --screenshot: follow (the live camera, default), fit, "
       "top, front or side.",
       "VIEW"},
      {"ground-truth-poses", "Integrate at the source's ground-truth camera poses instead of tracking."},
      {"preset-frames", "Synthetic presets: render N frames per sequence.", "N"},
      {"preset-size", "Synthetic presets: render WxH pixels (intrinsics scaled).", "WxH"},
      {"mode", "Show mode M: annotate (default), train, detect or evaluate.", "M"},
      {"detect-forest", "Detect with the forest in folder DIR (tree-*.json.gz).", "DIR"},
      {"detect-source", "Detect in SOURCE (any form --open takes; default: --open).", "SOURCE"},
      {"detect", "Detect in N frames in the Detect mode, then stop (instead of the annotation script).", "N"},
      {"detect-threshold", "Detection threshold: minimum normalised vote mass in [0, 1].", "T"},
      {"detect-depth", "Tree depth to detect at (root = 1).", "D"},
      {"detect-stride", "Vote with every S-th pixel in x and y.", "S"},
      {"detect-boxes", "Take each class's box size from the annotations of dataset DIR.", "DIR"},
      {"detect-verbose", "Print the verbose readout (Appendix C's v): each frame's detections."},
      {"hough-3d", "The Hough-space dock shows its 3D view (where OpenGL exists)."},
  });
}

namespace {

std::optional<QString> readDetectOptions(const QCommandLineParser& parser, CommandLineOptions& options) {
  options.mode = parser.value("mode");
  if (!options.mode.isEmpty() && !QStringList{"annotate", "train", "detect", "evaluate"}.contains(options.mode))
    return QStringLiteral("--mode: '%1' is not annotate, train, detect or evaluate").arg(options.mode);
  options.detectForest = parser.value("detect-forest");
  options.detectSource = parser.value("detect-source");
  options.detectBoxes = parser.value("detect-boxes");
  options.detectVerbose = parser.isSet("detect-verbose");
  options.hough3d = parser.isSet("hough-3d");
  if (parser.isSet("detect")) {
    bool ok = false;
    const qlonglong frames = parser.value("detect").toLongLong(&ok);
    if (!ok || frames < 1)
      return QStringLiteral("--detect: '%1' is not a positive whole number").arg(parser.value("detect"));
    options.detectFrames = frames;
  }
  if (parser.isSet("detect-threshold")) {
    bool ok = false;
    const float threshold = parser.value("detect-threshold").toFloat(&ok);
    if (!ok || !(threshold >= 0.0f && threshold <= 1.0f))
      return QStringLiteral("--detect-threshold: '%1' is not a number in [0, 1]").arg(parser.value("detect-threshold"));
    options.detectThreshold = threshold;
  }
  for (const char* name : {"detect-depth", "detect-stride"}) {
    if (!parser.isSet(name)) continue;
    bool ok = false;
    const int value = parser.value(name).toInt(&ok);
    if (!ok || value < 1)
      return QStringLiteral("--%1: '%2' is not a positive whole number").arg(QLatin1String(name), parser.value(name));
    (QLatin1String(name) == QLatin1String("detect-depth") ? options.detectDepth : options.detectStride) = value;
  }
  if (options.detecting()) {
    if (options.detectForest.isEmpty()) return QStringLiteral("--detect needs --detect-forest DIR");
    if (options.detectSource.isEmpty()) options.detectSource = options.open;
    if (options.detectSource.isEmpty()) return QStringLiteral("--detect needs --detect-source SOURCE or --open");
    if (options.play || !options.writeTrainingData.isEmpty())
      return QStringLiteral("--detect runs the Detect mode: it does not go with --play or --write-training-data");
  }
  return std::nullopt;
}

}  // namespace

std::optional<QString> readCommandLineOptions(const QCommandLineParser& parser, CommandLineOptions& options) {
  options.open = parser.value("open");
  options.project = parser.value("project");
  options.boxes = parser.value("boxes");
  options.writeTrainingData = parser.value("write-training-data");
  options.screenshot = parser.value("screenshot");
  options.dock = parser.value("dock");
  options.device = parser.value("device");
  options.modelView = parser.value("model-view");
  if (!options.modelView.isEmpty() && !QStringList{"follow", "fit", "top", "front", "side"}.contains(options.modelView))
    return QStringLiteral("--model-view: '%1' is not follow, fit, top, front or side").arg(options.modelView);
  options.groundTruthPoses = parser.isSet("ground-truth-poses");
  if (parser.isSet("play")) {
    bool ok = false;
    const qlonglong frames = parser.value("play").toLongLong(&ok);
    if (!ok || frames < 1)
      return QStringLiteral("--play: '%1' is not a positive whole number").arg(parser.value("play"));
    options.play = frames;
  }
  if (parser.isSet("select")) {
    bool ok = false;
    options.select = parser.value("select").toInt(&ok);
    if (!ok || options.select < 1) return QStringLiteral("--select: '%1' is not a box id").arg(parser.value("select"));
  }
  if (parser.isSet("preset-frames")) {
    bool ok = false;
    options.presetFrames = parser.value("preset-frames").toInt(&ok);
    if (!ok || options.presetFrames < 1)
      return QStringLiteral("--preset-frames: '%1' is not a positive whole number").arg(parser.value("preset-frames"));
  }
  if (parser.isSet("preset-size")) {
    const QStringList parts = parser.value("preset-size").split('x');
    bool okW = false, okH = false;
    if (parts.size() == 2) {
      options.presetWidth = parts[0].toInt(&okW);
      options.presetHeight = parts[1].toInt(&okH);
    }
    if (!okW || !okH || options.presetWidth < 8 || options.presetHeight < 8)
      return QStringLiteral("--preset-size: '%1' is not WxH (e.g. 160x120)").arg(parser.value("preset-size"));
  }
  if (auto problem = readDetectOptions(parser, options)) return problem;
  if (!options.dock.isEmpty() && options.screenshot.isEmpty()) return QStringLiteral("--dock needs --screenshot");
  if (options.detecting()) return std::nullopt;  // the detection script needs no annotation source
  if (options.scripted() && options.open.isEmpty() && options.project.isEmpty())
    return QStringLiteral("--play, --write-training-data and --screenshot need --open or --project");
  return std::nullopt;
}

QString versionLine() {
  return QStringLiteral("houghfusion %1 (Qt %2; CUDA %3; OpenNI2 %4)")
      .arg(QLatin1String(HF_VERSION), QLatin1String(qVersion()), HF_HAVE_CUDA ? "yes" : "no",
           HF_HAVE_OPENNI2 ? "yes" : "no");
}

}  // namespace hf::ui
