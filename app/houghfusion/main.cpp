// houghfusion: the HoughFusion window. Interactive by default; with a script of options
// (--play, --write-training-data, --screenshot) it runs the same window, typically with
// `-platform offscreen`, and exits when the script is done (ui/app/HeadlessRun.h).

#include <QApplication>
#include <QCommandLineParser>
#include <QSettings>
#include <QTemporaryDir>
#include <QTextStream>
#include <QTimer>
#include <cstring>
#include <memory>

#include "ui/app/CommandLine.h"
#include "ui/app/HeadlessRun.h"
#include "ui/app/MainWindow.h"
#include "ui/app/Modes.h"
#include "ui/app/Settings.h"
#include "ui/engine/EngineController.h"
#include "ui/train/TrainHeadless.h"
#include "ui/train/TrainPage.h"

namespace {

bool asksForTextOnly(int argc, char** argv) {
  for (int i = 1; i < argc; ++i)
    for (const char* flag : {"--help", "-h", "--help-all", "--version", "-v"})
      if (std::strcmp(argv[i], flag) == 0) return true;
  return false;
}

// --help and --version need no display: answered with a QCoreApplication.
int printText(int argc, char** argv) {
  QCoreApplication app(argc, argv);
  QCommandLineParser parser;
  hf::ui::addCommandLineOptions(parser);
  hf::ui::addTrainOptions(parser);
  parser.parse(app.arguments());
  if (parser.isSet("version")) {
    QTextStream(stdout) << hf::ui::versionLine() << "\n";
    return 0;
  }
  QTextStream(stdout) << parser.helpText();
  return 0;
}

hf::ui::OpenRequest requestFrom(const hf::ui::CommandLineOptions& options, const QSettings& settings) {
  hf::ui::OpenRequest request;
  request.location = options.open;
  request.projectPath = options.project;
  request.boxesPath = options.boxes;
  request.device =
      options.device.isEmpty() ? hf::ui::settings::get(settings, hf::ui::settings::kDevice) : options.device;
  request.groundTruthPoses = options.groundTruthPoses;
  request.presetFrames = options.presetFrames;
  request.presetWidth = options.presetWidth;
  request.presetHeight = options.presetHeight;
  return request;
}

}  // namespace

int main(int argc, char** argv) {
  if (asksForTextOnly(argc, argv)) return printText(argc, argv);

  QApplication app(argc, argv);
  QApplication::setOrganizationName(QStringLiteral("HoughFusion"));
  QApplication::setApplicationName(QStringLiteral("houghfusion"));
  QTextStream out(stdout), err(stderr);

  QCommandLineParser parser;
  hf::ui::addCommandLineOptions(parser);
  hf::ui::addTrainOptions(parser);
  hf::ui::CommandLineOptions options;
  if (!parser.parse(app.arguments())) {
    err << "houghfusion: " << parser.errorText() << "\n";
    return 2;
  }
  if (const auto problem = hf::ui::readCommandLineOptions(parser, options)) {
    err << "houghfusion: " << *problem << "\n";
    return 2;
  }
  hf::ui::TrainCommandLine train;  // --train: the Train page's script (ui/train/TrainHeadless.h)
  if (const auto problem = hf::ui::readTrainOptions(parser, train)) {
    err << "houghfusion: " << *problem << "\n";
    return 2;
  }
  const bool scripted = options.scripted() || train.requested();

  // A scripted run neither reads nor changes the user's settings: it must do the same
  // on every machine.
  QTemporaryDir scratch;
  std::unique_ptr<QSettings> settings =
      scripted ? std::make_unique<QSettings>(scratch.filePath("settings.ini"), QSettings::IniFormat)
               : std::make_unique<QSettings>();

  hf::ui::EngineController engine;
  hf::ui::MainWindow window(engine, *settings, !scripted);
  window.show();
  if (train.requested()) {  // instead of the annotation and detection scripts
    window.modes()->setMode(hf::ui::Mode::Train);
    hf::ui::TrainHeadless trainRun(*window.trainPage(), train, out, err, &window);
    QObject::connect(&trainRun, &hf::ui::TrainHeadless::finished, &app, [](int code) { QCoreApplication::exit(code); });
    QTimer::singleShot(0, &trainRun, &hf::ui::TrainHeadless::start);
    return app.exec();
  }
  const hf::ui::OpenRequest request = requestFrom(options, *settings);
  if (!options.scripted()) {
    if (!request.location.isEmpty() || !request.projectPath.isEmpty()) engine.open(request);
    return app.exec();
  }
  hf::ui::HeadlessRun run(window, engine, options, request, out, err);
  QObject::connect(&run, &hf::ui::HeadlessRun::finished, &app, [](int code) { QCoreApplication::exit(code); });
  QTimer::singleShot(0, &run, &hf::ui::HeadlessRun::start);
  return app.exec();
}
