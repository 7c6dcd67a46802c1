#include "ui/app/CommandLine.h"

#include <QCoreApplication>

#include "hf/Config.h"

namespace hf::ui {

void addCommandLineOptions(QCommandLineParser& parser) {
  parser.setApplicationDescription(
      QCoreApplication::translate("houghfusion",
                                  "The HoughFusion window: KinectFusion annotation of RGB-D videos.\n"
                                  "With -platform offscreen and --play, --write-training-data or --screenshot it runs\n"
                                  "the same window without a display and exits when done."));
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
  });
}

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
  if (!options.dock.isEmpty() && options.screenshot.isEmpty()) return QStringLiteral("--dock needs --screenshot");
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
