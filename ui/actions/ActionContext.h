#pragma once
// What the themed action sets (File, Playback, View, Engine) work on: the window, the
// engine's controller and the settings store. Each set adds its actions to the menus and
// toolbars it is given, so MainWindow only assembles.

class QSettings;

namespace hf::ui {

class EngineController;
class MainWindow;

struct ActionContext {
  MainWindow* window = nullptr;
  EngineController* engine = nullptr;
  QSettings* settings = nullptr;
};

}  // namespace hf::ui
