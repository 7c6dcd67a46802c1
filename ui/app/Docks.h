#pragma once
// The window's docks, made in one place: each view in a QDockWidget with a stable
// object name ("dock-<name>", what saveState() records) and a short name for the
// command line's --dock (rgb, depth, model, mask, timeline, source, boxes; the modes add
// theirs: detect, detect-rgb, detect-mask, hough, and the Train and Evaluate pages).

#include <QList>
#include <QString>
#include <QStringList>
#include <Qt>

class QDockWidget;
class QMainWindow;
class QWidget;

namespace hf::ui {

class DepthView;
class EngineController;
class MaskView;
class ModelView;
class RgbView;
class SourcePanel;
class Timeline;

struct Docks {
  RgbView* rgb = nullptr;
  DepthView* depth = nullptr;
  ModelView* model = nullptr;
  MaskView* mask = nullptr;
  Timeline* timeline = nullptr;
  SourcePanel* source = nullptr;
  QList<QDockWidget*> all;  ///< every dock of the window, in the order they are made

  /// The dock with short name `name`, nullptr for none.
  QDockWidget* byName(const QString& name) const;
  /// The short names of `all`, in order.
  QStringList names() const;
};

/// The short names of the Annotate mode's docks, in the order they are made.
QStringList dockNames();
/// The short name of a dock ("dock-<name>" without the prefix).
QString dockName(const QDockWidget* dock);
/// Makes a dock for `view` with object name "dock-<name>" in `area` of `window`.
QDockWidget* makeDock(QMainWindow& window, const QString& name, const QString& title, QWidget* view,
                      Qt::DockWidgetArea area);
/// Makes the views and their docks in `window`, in the default layout (all but "boxes").
Docks createDocks(QMainWindow& window, EngineController& engine);
/// Adds the "boxes" dock with the annotation's side panel (made by its owner, which needs
/// the other docks first), tabbed with the source dock.
void addBoxesDock(QMainWindow& window, Docks& docks, QWidget* boxPanel);

}  // namespace hf::ui
