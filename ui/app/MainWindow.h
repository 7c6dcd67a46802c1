#pragma once
// MainWindow: assembles the window (STYLE.md: it only assembles). The docks come from
// createDocks(), the actions from the themed sets in ui/actions/, the engine from an
// EngineController owned by the caller; the Train and Evaluate pages and the Detect mode
// (ui/train, ui/evaluate, ui/detect) are switched by Modes (ui/app/Modes.h). This class
// wires the engine's results to the views, the status bar and the banner, and keeps the
// layout in the settings.

#include <QMainWindow>

#include "ui/actions/ActionContext.h"
#include "ui/app/Docks.h"
#include "ui/engine/EngineTypes.h"

class QMenu;
class QSettings;
class QToolBar;

namespace hf::ui {

class AnnotationController;
class Banner;
class DetectMode;
class EvaluatePage;
class Modes;
class TrainPage;
class EngineActions;
class FileActions;
class ModeBar;
class PlaybackActions;
class StatusBar;
class ViewActions;

class MainWindow : public QMainWindow {
  Q_OBJECT

 public:
  /// `interactive` off (scripted runs): the default layout, nothing saved on close, no
  /// dialogs (unsaved annotation changes are discarded).
  MainWindow(EngineController& engine, QSettings& settings, bool interactive = true, QWidget* parent = nullptr);
  ~MainWindow() override;

  const Docks& docks() const { return docks_; }
  StatusBar* statusBarWidget() const { return status_; }
  Banner* banner() const { return banner_; }
  ModeBar* modeBar() const { return modeBar_; }
  FileActions* fileActions() const { return fileActions_; }
  AnnotationController* annotation() const { return annotation_; }
  /// The modes (Annotate, Train, Detect, Evaluate) and their parts.
  Modes* modes() const { return modes_; }
  DetectMode* detectMode() const { return detect_; }
  TrainPage* trainPage() const { return train_; }
  EvaluatePage* evaluatePage() const { return evaluate_; }
  /// Writes the dock layout and geometry to the settings.
  void saveLayout();
  /// Restores the layout saved by saveLayout(); false when there is none or it does not fit.
  bool restoreLayout();

 protected:
  void closeEvent(QCloseEvent* event) override;
  /// Appendix A's keys, from whichever view has the focus (text fields keep theirs).
  void keyPressEvent(QKeyEvent* event) override;
  void keyReleaseEvent(QKeyEvent* event) override;

 private:
  void connectEngine();
  void addModes(QMenu* playbackMenu, QToolBar* playbackBar);
  void showSnapshot(const SnapshotPtr& snapshot, const PlaybackStats& stats);

  EngineController& engine_;
  QSettings& settings_;
  bool interactive_;
  Docks docks_;
  StatusBar* status_ = nullptr;
  Banner* banner_ = nullptr;
  ModeBar* modeBar_ = nullptr;
  AnnotationController* annotation_ = nullptr;
  DetectMode* detect_ = nullptr;
  TrainPage* train_ = nullptr;
  EvaluatePage* evaluate_ = nullptr;
  Modes* modes_ = nullptr;
  FileActions* fileActions_ = nullptr;
  PlaybackActions* playbackActions_ = nullptr;
  ViewActions* viewActions_ = nullptr;
  EngineActions* engineActions_ = nullptr;
};

}  // namespace hf::ui
