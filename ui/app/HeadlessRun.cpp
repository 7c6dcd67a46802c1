#include "ui/app/HeadlessRun.h"

#include <QCoreApplication>
#include <QDockWidget>
#include <QFileInfo>
#include <QTimer>

#include "ui/annotation/BoxDocument.h"
#include "ui/app/AnnotationController.h"
#include "ui/app/Docks.h"
#include "ui/app/MainWindow.h"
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
    QCoreApplication::processEvents();
    bool ok = true;
    if (options_.dock.isEmpty()) {
      ok = grabTo(&window_, options_.screenshot);
    } else if (options_.dock == QLatin1String("all")) {
      const QFileInfo file(options_.screenshot);
      const QString stem = file.path() + "/" + file.completeBaseName();
      for (const QString& name : dockNames())
        ok = grabTo(window_.docks().byName(name), stem + "-" + name + ".png") && ok;
    } else if (QDockWidget* dock = window_.docks().byName(options_.dock)) {
      ok = grabTo(dock, options_.screenshot);
    } else {
      fail(QStringLiteral("--dock: '%1' is not a dock (%2, all)").arg(options_.dock, dockNames().join(", ")));
      return;
    }
    done(ok ? 0 : 1);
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
