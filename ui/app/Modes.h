#pragma once
// Modes: what each mode of the window shows, and how the modes hand work on. Annotate
// shows the annotation docks; Train the TrainPage; Detect the detection docks (DetectMode);
// Evaluate the EvaluatePage. Switching hides the other modes' docks and shows the new
// mode's, except those the user closed while in it. The hand-overs: a dataset the
// annotation wrote is suggested to Train; a forest Train wrote goes to Detect (with the
// dataset for its box sizes) and to Evaluate. In Detect, Space and `v` are Appendix C's,
// so the Playback menu's keys rest there.

#include <QHash>
#include <QList>
#include <QObject>
#include <QSet>

class QAction;
class QDockWidget;
class QKeySequence;
class QMainWindow;
class QMenu;
class QToolBar;

namespace hf::ui {

class DetectMode;
class EngineController;
class EvaluatePage;
class ModeBar;
class TrainPage;

enum class Mode { Annotate, Train, Detect, Evaluate };

/// "annotate", "train", "detect", "evaluate".
QString modeName(Mode mode);
/// The mode named so; false when `name` is none.
bool parseMode(const QString& name, Mode& mode);

struct ModeParts {
  QMainWindow* window = nullptr;
  ModeBar* bar = nullptr;
  EngineController* engine = nullptr;  ///< the annotation engine (its writer feeds Train)
  QList<QDockWidget*> annotateDocks;
  QMenu* playbackMenu = nullptr;  ///< Annotate's playback keys
  QToolBar* playbackBar = nullptr;
  DetectMode* detect = nullptr;
  TrainPage* train = nullptr;
  EvaluatePage* evaluate = nullptr;
  QDockWidget* trainDock = nullptr;
  QDockWidget* evaluateDock = nullptr;
};

class Modes : public QObject {
  Q_OBJECT

 public:
  explicit Modes(const ModeParts& parts, QObject* parent = nullptr);
  Mode mode() const { return mode_; }
  /// The docks `mode` shows.
  QList<QDockWidget*> docksOf(Mode mode) const;

 public slots:
  void setMode(hf::ui::Mode mode);

 signals:
  void modeChanged(hf::ui::Mode mode);

 private:
  void connectHandOvers();
  void setPlaybackKeys(bool on);

  ModeParts parts_;
  Mode mode_ = Mode::Annotate;
  bool applied_ = false;
  QHash<int, QSet<QDockWidget*>> closedByUser_;  // per mode: its docks hidden when it was left
  QHash<QAction*, QList<QKeySequence>> restingKeys_;
};

}  // namespace hf::ui
