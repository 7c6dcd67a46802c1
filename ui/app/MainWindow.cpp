#include "ui/app/MainWindow.h"

#include <QCloseEvent>
#include <QIcon>
#include <QKeyEvent>
#include <QMenuBar>
#include <QSettings>
#include <QToolBar>
#include <QUndoStack>
#include <QVBoxLayout>

#include "ui/actions/EngineActions.h"
#include "ui/actions/FileActions.h"
#include "ui/actions/PlaybackActions.h"
#include "ui/actions/ViewActions.h"
#include "ui/annotation/BoxDocument.h"
#include "ui/annotation/BoxPanel.h"
#include "ui/annotation/ProjectStore.h"
#include "ui/app/AnnotationController.h"
#include "ui/app/Banner.h"
#include "ui/app/ModeBar.h"
#include "ui/app/Modes.h"
#include "ui/app/Resources.h"
#include "ui/app/Settings.h"
#include "ui/app/StatusBar.h"
#include "ui/detect/DetectMode.h"
#include "ui/detect/DetectionController.h"
#include "ui/engine/EngineController.h"
#include "ui/evaluate/EvaluatePage.h"
#include "ui/review/ReviewDock.h"
#include "ui/train/TrainPage.h"
#include "ui/views/DepthView.h"
#include "ui/views/MaskView.h"
#include "ui/views/ModelView.h"
#include "ui/views/RgbView.h"
#include "ui/views/SourcePanel.h"
#include "ui/views/Timeline.h"

namespace hf::ui {

MainWindow::MainWindow(EngineController& engine, QSettings& settings, bool interactive, QWidget* parent)
    : QMainWindow(parent), engine_(engine), settings_(settings), interactive_(interactive) {
  initResources();
  setWindowTitle(tr("HoughFusion"));
  setWindowIcon(QIcon(QStringLiteral(":/houghfusion/icons/houghfusion.svg")));
  setObjectName(QStringLiteral("houghfusion"));
  setDockNestingEnabled(true);

  // The banner sits under the menu bar, above the docks, so it never covers a view.
  auto* top = new QWidget(this);
  auto* topLayout = new QVBoxLayout(top);
  topLayout->setContentsMargins(0, 0, 0, 0);
  topLayout->setSpacing(0);
  auto* menus = new QMenuBar(top);
  banner_ = new Banner(top);
  topLayout->addWidget(menus);
  topLayout->addWidget(banner_);
  setMenuWidget(top);

  modeBar_ = new ModeBar(this);
  addToolBar(Qt::TopToolBarArea, modeBar_);
  auto* playbackBar = new QToolBar(tr("Playback"), this);
  playbackBar->setObjectName(QStringLiteral("toolbar-playback"));
  addToolBar(Qt::TopToolBarArea, playbackBar);

  docks_ = createDocks(*this, engine_);
  // The annotation editing (ui/annotation/): the box document with its undo stack, the
  // Appendix A keys and drags, the gizmos on the RGB and model views, the side panel and
  // the autosaved project.
  annotation_ = new AnnotationController(engine_, docks_, this, interactive_);
  annotation_->setParent(this);
  addBoxesDock(*this, docks_, annotation_->panel());
  addReviewDock(*this, docks_, engine_, *annotation_->document());  // Review and Refine (ui/review/)
  status_ = new StatusBar(this);
  setStatusBar(status_);

  const ActionContext context{this, &engine_, &settings_};
  fileActions_ = new FileActions(context, menus->addMenu(tr("&File")), this);
  QMenu* edit = menus->addMenu(tr("&Edit"));
  QAction* undo = annotation_->document()->undoStack()->createUndoAction(this, tr("&Undo"));
  undo->setShortcut(QKeySequence::Undo);
  QAction* redo = annotation_->document()->undoStack()->createRedoAction(this, tr("&Redo"));
  redo->setShortcut(QKeySequence::Redo);
  edit->addAction(undo);
  edit->addAction(redo);
  QMenu* playbackMenu = menus->addMenu(tr("&Playback"));
  playbackActions_ = new PlaybackActions(context, playbackMenu, playbackBar, this);
  addModes(playbackMenu, playbackBar);
  viewActions_ = new ViewActions(context, menus->addMenu(tr("&View")), this);
  engineActions_ = new EngineActions(context, menus->addMenu(tr("&Engine")), this);

  connectEngine();
  resize(1280, 860);
  if (interactive_) restoreLayout();
}

MainWindow::~MainWindow() {
  delete annotation_;  // before the views it is the tool of
}

void MainWindow::addModes(QMenu* playbackMenu, QToolBar* playbackBar) {
  ModeParts parts;
  parts.window = this;
  parts.bar = modeBar_;
  parts.engine = &engine_;
  parts.annotateDocks = docks_.all;
  parts.playbackMenu = playbackMenu;
  parts.playbackBar = playbackBar;
  detect_ = new DetectMode(*this, interactive_, this);
  train_ = new TrainPage;
  evaluate_ = new EvaluatePage;
  parts.detect = detect_;
  parts.train = train_;
  parts.evaluate = evaluate_;
  parts.trainDock = makeDock(*this, QStringLiteral("train"), tr("Train"), train_, Qt::LeftDockWidgetArea);
  parts.evaluateDock = makeDock(*this, QStringLiteral("evaluate"), tr("Evaluate"), evaluate_, Qt::LeftDockWidgetArea);
  docks_.all << detect_->docks() << parts.trainDock << parts.evaluateDock;
  modes_ = new Modes(parts, this);
  connect(detect_->controller(), &DetectionController::failed, banner_, &Banner::showError);
  connect(train_, &TrainPage::failed, banner_, &Banner::showError);
  connect(evaluate_, &EvaluatePage::failed, banner_, &Banner::showError);
}

void MainWindow::connectEngine() {
  connect(&engine_, &EngineController::opened, this, [this](const SourceInfo& info) {
    status_->showSource(info);
    docks_.source->showSource(info);
    docks_.timeline->setFrameCount(info.frameCount);
    banner_->clearTrackingLost();
    setWindowTitle(tr("HoughFusion — %1").arg(info.location));
  });
  connect(&engine_, &EngineController::closed, this, [this] {
    status_->clear();
    docks_.source->clear();
    docks_.timeline->setFrameCount(std::nullopt);
  });
  connect(&engine_, &EngineController::snapshotReady, this, &MainWindow::showSnapshot);
  connect(&engine_, &EngineController::writerChanged, status_, &StatusBar::showWriter);
  connect(&engine_, &EngineController::failed, banner_, &Banner::showError);
  connect(banner_, &Banner::resetRequested, &engine_, &EngineController::reset);
  connect(docks_.timeline, &Timeline::seekRequested, &engine_, &EngineController::seek);
  connect(docks_.source, &SourcePanel::intrinsicsEdited, this, [this](std::optional<Intrinsics> intrinsics) {
    if (!engine_.source()) return;
    OpenRequest request = engine_.source()->request;
    request.intrinsics = intrinsics;
    engine_.open(request);
  });
}

void MainWindow::showSnapshot(const SnapshotPtr& snapshot, const PlaybackStats& stats) {
  status_->showSnapshot(snapshot, stats);
  docks_.rgb->showSnapshot(snapshot);
  docks_.depth->showSnapshot(snapshot);
  docks_.mask->showSnapshot(snapshot);
  docks_.model->showSnapshot(snapshot);
  docks_.source->showSnapshot(snapshot);
  docks_.timeline->setFrame(snapshot->frameIndex);
  if (!snapshot->tracking.good())
    banner_->showTrackingLost(QString::fromStdString(snapshot->tracking.message));
  else
    banner_->clearTrackingLost();
}

void MainWindow::saveLayout() {
  settings::set(settings_, settings::kWindowState, saveState());
  settings::set(settings_, settings::kWindowGeometry, saveGeometry());
}

bool MainWindow::restoreLayout() {
  const QByteArray state = settings::get(settings_, settings::kWindowState);
  if (state.isEmpty()) return false;
  restoreGeometry(settings::get(settings_, settings::kWindowGeometry));
  return restoreState(state);
}

void MainWindow::closeEvent(QCloseEvent* event) {
  if (!annotation_->mayClose()) {  // the user cancelled at the unsaved-changes prompt
    event->ignore();
    return;
  }
  if (interactive_) saveLayout();
  engine_.close();
  detect_->controller()->close();
  event->accept();
}

void MainWindow::keyPressEvent(QKeyEvent* event) {
  // Appendix A's keys are the Annotate mode's; Detect's (Appendix C) are actions of DetectMode.
  if (modes_->mode() == Mode::Annotate && annotation_->keyPress(*event)) return;
  QMainWindow::keyPressEvent(event);
}

void MainWindow::keyReleaseEvent(QKeyEvent* event) {
  if (modes_->mode() == Mode::Annotate) annotation_->keyRelease(*event);
  QMainWindow::keyReleaseEvent(event);
}

}  // namespace hf::ui
