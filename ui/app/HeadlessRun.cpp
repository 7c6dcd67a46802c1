#include "ui/app/HeadlessRun.h"

#include <QCoreApplication>
#include <QDockWidget>
#include <QFileInfo>
#include <QTimer>

#include "ui/annotation/BoxDocument.h"
#include "ui/app/AnnotationController.h"
#include "ui/app/Docks.h"
#include "ui/app/MainWindow.h"
#include "ui/app/Modes.h"
#include "ui/detect/DetectMode.h"
#include "ui/detect/DetectPanel.h"
#include "ui/detect/DetectionController.h"
#include "ui/detect/HoughDock.h"
#include "ui/engine/EngineController.h"
#include "ui/engine/PlaybackClock.h"
#include "ui/views/ModelView.h"

namespace hf::ui {

HeadlessRun::HeadlessRun(MainWindow& window, EngineController& engine, CommandLineOptions options, OpenRequest request,
                         QTextStream& out, QTextStream& err, QObject* parent)
    : QObject(parent),
      window_(window),
      engine_(engine),
      options_(std::move(options)),
      request_(std::move(request)),
      out_(out),
      err_(err) {}

void HeadlessRun::start() {
  if (!options_.mode.isEmpty()) {
    Mode mode = Mode::Annotate;
    if (parseMode(options_.mode, mode)) window_.modes()->setMode(mode);
  }
  if (options_.detecting()) {
    startDetection();
    return;
  }
  connect(&engine_, &EngineController::failed, this, [this](ErrorKind kind, const QString& message) {
    fail(QStringLiteral("%1 error: %2").arg(QLatin1String(toString(kind)), message));
  });
  connect(&engine_, &EngineController::opened, this, [this](const SourceInfo& info) {
    out_ << "opened " << info.location << " (" << info.kind << ", "
         << (info.frameCount ? QString::number(*info.frameCount) + " frames" : QStringLiteral("live")) << ", "
         << info.intrinsics.width << "x" << info.intrinsics.height << ", poses "
         << (info.groundTruthPoses ? "ground truth" : "tracked") << ", device " << info.device << ")\n";
    out_.flush();
    engine_.setSpeed(kFastestSpeed);  // after the window's own speed setting
  });
  connect(&engine_, &EngineController::playbackStopped, this, &HeadlessRun::played);
  connect(&engine_, &EngineController::writerChanged, this, [this](const session::WriterStatus& status) {
    if (stopping_ && !status.active) writerStopped(status);
  });

  // Commands reach the worker in order, so the whole script can be sent at once; the
  // first error ends the run.
  engine_.setSpeed(kFastestSpeed);
  engine_.open(request_);
  if (!options_.writeTrainingData.isEmpty()) engine_.startWriting(options_.writeTrainingData);
  // Without --play: the whole source when writing, else one frame to show.
  engine_.play(options_.play.value_or(options_.writeTrainingData.isEmpty() ? 1 : 0));
}

void HeadlessRun::startDetection() {
  window_.modes()->setMode(Mode::Detect);
  DetectMode* detect = window_.detectMode();
  DetectionController* detection = detect->controller();
  if (options_.hough3d) detect->hough()->showThreeD(true);
  connect(detection, &DetectionController::failed, this, [this](ErrorKind kind, const QString& message) {
    fail(QStringLiteral("%1 error: %2").arg(QLatin1String(toString(kind)), message));
  });
  connect(detection, &DetectionController::opened, this, [this](const DetectionInfo& info) {
    out_ << "opened " << info.location << " for detection (" << info.kind << ", "
         << (info.frameCount ? QString::number(*info.frameCount) + " frames" : QStringLiteral("live")) << ") with "
         << info.trees << " trees from " << info.forest << ", device " << info.device << "\n";
    out_.flush();
  });
  connect(detection, &DetectionController::frameReady, this, [this](const DetectionFramePtr& frame) {
    if (!options_.detectVerbose) return;
    out_ << verboseLines(frame->snapshot).join('\n') << "\n";
    out_.flush();
  });
  connect(detection, &DetectionController::playbackStopped, this, &HeadlessRun::detected);

  DetectPanel* panel = detect->panel();
  panel->setForest(options_.detectForest);
  panel->setSource(options_.detectSource);
  panel->setDevice(request_.device);
  panel->setPresetSize(options_.presetFrames, options_.presetWidth, options_.presetHeight);
  if (!options_.detectBoxes.isEmpty()) panel->setBoxesDataset(options_.detectBoxes);
  // Commands reach the worker in order: the options hold from the first frame on.
  detection->setSpeed(kFastestSpeed);
  panel->openNow();
  if (options_.detectThreshold) detection->setThreshold(*options_.detectThreshold);
  if (options_.detectDepth) detection->setDepth(*options_.detectDepth);
  if (options_.detectStride) detection->setStride(*options_.detectStride);
  detection->play(*options_.detectFrames);
}

void HeadlessRun::detected(qint64 frames, bool atEnd) {
  if (finished_) return;
  DetectionController* detection = window_.detectMode()->controller();
  const DetectionFramePtr& last = detection->current();
  out_ << "detected in " << frames << " frames" << (atEnd ? " (end of source)" : "");
  if (last)
    out_ << ", last frame " << last->snapshot.frameIndex << ", " << last->snapshot.found.detections.size()
         << " detections";
  out_ << ", " << QString::number(detection->stats().framesPerSecond, 'f', 1) << " fps\n";
  out_.flush();
  if (options_.screenshot.isEmpty()) {
    done(0);
    return;
  }
  shot_ = true;
  shootNow();
}

void HeadlessRun::played(qint64 frames, bool atEnd) {
  if (finished_) return;
  const SnapshotPtr& last = engine_.current();
  out_ << "played " << frames << " frames" << (atEnd ? " (end of source)" : "");
  if (last)
    out_ << ", last frame " << last->frameIndex << ", tracking "
         << QString::fromStdString(fusion::toString(last->tracking.state));
  out_ << ", " << QString::number(engine_.stats().framesPerSecond, 'f', 1) << " fps\n";
  out_.flush();
  if (!options_.writeTrainingData.isEmpty()) {
    stopping_ = true;
    engine_.stopWriting();
    return;
  }
  takeScreenshots();
}

void HeadlessRun::writerStopped(const session::WriterStatus& status) {
  stopping_ = false;
  out_ << "wrote " << status.written << " frames to " << QString::fromStdString(status.folder.string()) << "\n";
  out_.flush();
  takeScreenshots();
}

void HeadlessRun::takeScreenshots() {
  if (finished_) return;
  if (options_.screenshot.isEmpty()) {
    done(0);
    return;
  }
  // The model view paints the engine's render of the newest frame: wait for it.
  ModelView* model = window_.docks().model;
  auto* timeout = new QTimer(this);
  timeout->setSingleShot(true);
  auto shoot = [this, timeout] {
    if (finished_ || shot_) return;
    shot_ = true;
    timeout->stop();
    disconnect(window_.docks().model, &ModelView::renderShown, this, nullptr);
    shootNow();
  };
  connect(model, &ModelView::renderShown, this, shoot);
  connect(timeout, &QTimer::timeout, this, [this, shoot] {
    err_ << "houghfusion: the model render took over " << kRenderTimeoutMs / 1000 << " s; screenshots without it\n";
    err_.flush();
    shoot();
  });
  timeout->start(kRenderTimeoutMs);
  if (options_.select > 0) window_.annotation()->document()->select(options_.select);
  const QString& view = options_.modelView;
  if (view == QLatin1String("fit"))
    model->fitToModel();
  else if (view == QLatin1String("top"))
    model->showStandardView(StandardView::Top);
  else if (view == QLatin1String("front"))
    model->showStandardView(StandardView::Front);
  else if (view == QLatin1String("side"))
    model->showStandardView(StandardView::Side);
  model->requestRender();
  if (!engine_.current()) shoot();  // nothing played: nothing to render
}

void HeadlessRun::shootNow() {
  QCoreApplication::processEvents();
  bool ok = true;
  if (options_.dock.isEmpty()) {
    ok = grabTo(&window_, options_.screenshot);
  } else if (options_.dock == QLatin1String("all")) {
    // The docks of the mode shown (all of them outside a chosen mode's script).
    const QFileInfo file(options_.screenshot);
    const QString stem = file.path() + "/" + file.completeBaseName();
    const QList<QDockWidget*> docks = window_.modes()->docksOf(window_.modes()->mode());
    for (QDockWidget* dock : docks) ok = grabTo(dock, stem + "-" + dockName(dock) + ".png") && ok;
  } else if (QDockWidget* dock = window_.docks().byName(options_.dock)) {
    ok = grabTo(dock, options_.screenshot);
  } else {
    fail(QStringLiteral("--dock: '%1' is not a dock (%2, all)").arg(options_.dock, window_.docks().names().join(", ")));
    return;
  }
  done(ok ? 0 : 1);
}

bool HeadlessRun::grabTo(QWidget* widget, const QString& path) {
  if (!widget->grab().save(path, "PNG")) {
    err_ << "houghfusion: cannot write the screenshot " << path << "\n";
    err_.flush();
    return false;
  }
  out_ << "screenshot " << path << "\n";
  out_.flush();
  return true;
}

void HeadlessRun::fail(const QString& message) {
  if (finished_) return;
  err_ << "houghfusion: " << message << "\n";
  err_.flush();
  done(1);
}

void HeadlessRun::done(int exitCode) {
  finished_ = true;
  emit finished(exitCode);
}

}  // namespace hf::ui
