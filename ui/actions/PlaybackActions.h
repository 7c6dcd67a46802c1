#pragma once
// Playback menu and toolbar: play / pause (Space), step one frame (.), back to the first
// frame (Home), and the speed (x real time, or as fast as the engine goes).

#include <QObject>

#include "ui/actions/ActionContext.h"

class QAction;
class QComboBox;
class QMenu;
class QToolBar;

namespace hf::ui {

class PlaybackActions : public QObject {
  Q_OBJECT

 public:
  PlaybackActions(const ActionContext& context, QMenu* menu, QToolBar* toolbar, QObject* parent = nullptr);
  QAction* playPause() const { return play_; }
  QComboBox* speed() const { return speed_; }

 private:
  ActionContext context_;
  QAction* play_;
  QComboBox* speed_;
};

}  // namespace hf::ui
