#pragma once
// HeadlessRun: a scripted session over the same window, for `-platform offscreen` runs
// (CI, scripted annotation): open the source, start writing, play N frames, stop
// writing, wait for the model view's render, write the screenshots, and finish with an
// exit code (0 done, 1 an engine error, printed as "houghfusion: <kind> error: ...").
// With --detect N it runs the Detect mode instead: open the forest and source, apply
// the threshold, depth and stride, detect in N frames (printing each frame's detections
// with --detect-verbose), write the screenshots.

#include <QObject>
#include <QString>
#include <QTextStream>

#include "ui/app/CommandLine.h"
#include "ui/engine/EngineTypes.h"

class QTimer;

namespace hf::ui {

class EngineController;
class MainWindow;

class HeadlessRun : public QObject {
  Q_OBJECT

 public:
  HeadlessRun(MainWindow& window, EngineController& engine, CommandLineOptions options, OpenRequest request,
              QTextStream& out, QTextStream& err, QObject* parent = nullptr);
  /// Sends the script's commands; finished() comes when it is done.
  void start();
  /// Milliseconds the model render for the screenshots may take at most.
  static constexpr int kRenderTimeoutMs = 60000;

 signals:
  void finished(int exitCode);

 private:
  void played(qint64 frames, bool atEnd);
  void writerStopped(const session::WriterStatus& status);
  void startDetection();
  void detected(qint64 frames, bool atEnd);
  void takeScreenshots();
  void shootNow();
  bool grabTo(QWidget* widget, const QString& path);
  void fail(const QString& message);
  void done(int exitCode);

  MainWindow& window_;
  EngineController& engine_;
  CommandLineOptions options_;
  OpenRequest request_;
  QTextStream& out_;
  QTextStream& err_;
  bool stopping_ = false;  // stopWriting() sent, waiting for the writer's final status
  bool shot_ = false;      // the screenshots were taken (render shown or timed out)
  bool finished_ = false;
};

}  // namespace hf::ui
