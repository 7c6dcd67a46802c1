#include "ui/actions/PlaybackActions.h"

#include <QAction>
#include <QComboBox>
#include <QMenu>
#include <QSettings>
#include <QToolBar>

#include "ui/app/Settings.h"
#include "ui/engine/EngineController.h"
#include "ui/engine/PlaybackClock.h"

namespace hf::ui {

PlaybackActions::PlaybackActions(const ActionContext& context, QMenu* menu, QToolBar* toolbar, QObject* parent)
    : QObject(parent), context_(context), play_(new QAction(tr("Play"), this)), speed_(new QComboBox) {
  EngineController* engine = context_.engine;
  play_->setShortcut(Qt::Key_Space);
  play_->setToolTip(tr("Play or pause (Space)"));
  connect(play_, &QAction::triggered, engine, [engine] { engine->isPlaying() ? engine->pause() : engine->play(); });
  auto* step = new QAction(tr("Step"), this);
  step->setShortcut(Qt::Key_Period);
  step->setToolTip(tr("Process one frame (.)"));
  connect(step, &QAction::triggered, engine, &EngineController::step);
  auto* first = new QAction(tr("First frame"), this);
  first->setShortcut(Qt::Key_Home);
  connect(first, &QAction::triggered, engine, [engine] { engine->seek(0); });
  for (QAction* action : {play_, step, first}) {
    action->setEnabled(false);
    menu->addAction(action);
    toolbar->addAction(action);
  }

  for (const auto& [label, value] : std::initializer_list<std::pair<const char*, double>>{
           {"0.25x", 0.25}, {"0.5x", 0.5}, {"1x", 1.0}, {"2x", 2.0}, {"4x", 4.0}, {"fastest", kFastestSpeed}})
    speed_->addItem(tr(label), value);
  speed_->setToolTip(tr("Playback speed: x the source's frame rate, or as fast as the engine goes"));
  const int saved = speed_->findData(settings::get(*context_.settings, settings::kPlaybackSpeed));
  speed_->setCurrentIndex(saved >= 0 ? saved : 2);
  toolbar->addWidget(speed_);
  connect(speed_, &QComboBox::currentIndexChanged, this, [this](int) {
    const double value = speed_->currentData().toDouble();
    settings::set(*context_.settings, settings::kPlaybackSpeed, value);
    context_.engine->setSpeed(value);
  });

  connect(engine, &EngineController::opened, this, [this, step, first] {
    for (QAction* action : {play_, step, first}) action->setEnabled(true);
    context_.engine->setSpeed(speed_->currentData().toDouble());
  });
  connect(engine, &EngineController::closed, this, [this, step, first] {
    for (QAction* action : {play_, step, first}) action->setEnabled(false);
  });
  connect(engine, &EngineController::playbackChanged, this,
          [this](bool playing) { play_->setText(playing ? tr("Pause") : tr("Play")); });
}

}  // namespace hf::ui
