#include "ui/app/Modes.h"

#include <QAction>
#include <QDockWidget>
#include <QKeySequence>
#include <QMainWindow>
#include <QMenu>
#include <QToolBar>

#include "ui/app/ModeBar.h"
#include "ui/detect/DetectMode.h"
#include "ui/engine/EngineController.h"
#include "ui/evaluate/EvaluatePage.h"
#include "ui/train/TrainPage.h"

namespace hf::ui {

QString modeName(Mode mode) {
  switch (mode) {
    case Mode::Annotate: return QStringLiteral("annotate");
    case Mode::Train: return QStringLiteral("train");
    case Mode::Detect: return QStringLiteral("detect");
    case Mode::Evaluate: return QStringLiteral("evaluate");
  }
  return {};
}

bool parseMode(const QString& name, Mode& mode) {
  for (Mode m : {Mode::Annotate, Mode::Train, Mode::Detect, Mode::Evaluate})
    if (modeName(m) == name) {
      mode = m;
      return true;
    }
  return false;
}

Modes::Modes(const ModeParts& parts, QObject* parent) : QObject(parent), parts_(parts) {
  ModeBar* bar = parts_.bar;
  connect(bar->annotate(), &QAction::triggered, this, [this] { setMode(Mode::Annotate); });
  connect(bar->train(), &QAction::triggered, this, [this] { setMode(Mode::Train); });
  connect(bar->detect(), &QAction::triggered, this, [this] { setMode(Mode::Detect); });
  connect(bar->evaluate(), &QAction::triggered, this, [this] { setMode(Mode::Evaluate); });
  connectHandOvers();
  setMode(Mode::Annotate);
}

QList<QDockWidget*> Modes::docksOf(Mode mode) const {
  switch (mode) {
    case Mode::Annotate: return parts_.annotateDocks;
    case Mode::Train: return {parts_.trainDock};
    case Mode::Detect: return parts_.detect->docks();
    case Mode::Evaluate: return {parts_.evaluateDock};
  }
  return {};
}

void Modes::setMode(Mode mode) {
  if (applied_ && mode == mode_) return;
  if (applied_) {
    QSet<QDockWidget*>& closed = closedByUser_[int(mode_)];
    closed.clear();
    for (QDockWidget* dock : docksOf(mode_))
      if (dock->isHidden()) closed.insert(dock);
  }
  const QSet<QDockWidget*> closed = closedByUser_.value(int(mode));
  const QList<QDockWidget*> shown = docksOf(mode);
  for (Mode other : {Mode::Annotate, Mode::Train, Mode::Detect, Mode::Evaluate})
    if (other != mode)
      for (QDockWidget* dock : docksOf(other)) dock->hide();
  for (QDockWidget* dock : shown)
    if (!closed.contains(dock)) dock->show();
  mode_ = mode;
  applied_ = true;

  setPlaybackKeys(mode == Mode::Annotate);
  parts_.playbackBar->setVisible(mode == Mode::Annotate);
  parts_.detect->setKeysEnabled(mode == Mode::Detect);
  ModeBar* bar = parts_.bar;
  QAction* action = mode == Mode::Annotate ? bar->annotate()
                    : mode == Mode::Train  ? bar->train()
                    : mode == Mode::Detect ? bar->detect()
                                           : bar->evaluate();
  action->setChecked(true);
  emit modeChanged(mode);
}

void Modes::setPlaybackKeys(bool on) {
  // Space is Play in Annotate and the Hough view in Detect (Appendix C): the playback
  // keys rest outside Annotate, so no key means two things.
  if (!on && restingKeys_.isEmpty()) {
    for (QAction* action : parts_.playbackMenu->actions()) {
      if (action->shortcuts().isEmpty()) continue;
      restingKeys_.insert(action, action->shortcuts());
      action->setShortcuts({});
    }
  } else if (on) {
    for (auto it = restingKeys_.cbegin(); it != restingKeys_.cend(); ++it) it.key()->setShortcuts(it.value());
    restingKeys_.clear();
  }
}

void Modes::connectHandOvers() {
  // The annotation's dataset, once written, is what Train trains on by default.
  connect(parts_.engine, &EngineController::writerChanged, parts_.train, [this](const session::WriterStatus& status) {
    if (!status.active && status.written > 0 && !status.folder.empty())
      parts_.train->setSuggestedDataset(QString::fromStdString(status.folder.string()));
  });
  // A forest just trained is what Detect and Evaluate use.
  connect(parts_.train, &TrainPage::forestReady, this, [this](const QString& folder) {
    parts_.detect->useForest(folder, parts_.train->dataset());
    parts_.evaluate->setForest(folder);
  });
}

}  // namespace hf::ui
