#include "ui/app/Docks.h"

#include <QDockWidget>
#include <QMainWindow>

#include "ui/views/DepthView.h"
#include "ui/views/MaskView.h"
#include "ui/views/ModelView.h"
#include "ui/views/RgbView.h"
#include "ui/views/SourcePanel.h"
#include "ui/views/Timeline.h"

namespace hf::ui {

QStringList dockNames() {
  return {QStringLiteral("rgb"),      QStringLiteral("depth"),  QStringLiteral("model"), QStringLiteral("mask"),
          QStringLiteral("timeline"), QStringLiteral("source"), QStringLiteral("boxes")};
}

QString dockName(const QDockWidget* dock) { return dock->objectName().mid(int(qstrlen("dock-"))); }

QDockWidget* Docks::byName(const QString& name) const {
  for (QDockWidget* dock : all)
    if (dockName(dock) == name) return dock;
  return nullptr;
}

QStringList Docks::names() const {
  QStringList out;
  for (const QDockWidget* dock : all) out << dockName(dock);
  return out;
}

QDockWidget* makeDock(QMainWindow& window, const QString& name, const QString& title, QWidget* view,
                      Qt::DockWidgetArea area) {
  auto* dock = new QDockWidget(title, &window);
  dock->setObjectName(QStringLiteral("dock-") + name);
  dock->setFeatures(QDockWidget::DockWidgetMovable | QDockWidget::DockWidgetClosable |
                    QDockWidget::DockWidgetFloatable);
  dock->setWidget(view);
  window.addDockWidget(area, dock);
  return dock;
}

namespace {

QDockWidget* addDock(QMainWindow& window, const char* name, const QString& title, QWidget* view,
                     Qt::DockWidgetArea area) {
  return makeDock(window, QLatin1String(name), title, view, area);
}

}  // namespace

Docks createDocks(QMainWindow& window, EngineController& engine) {
  Docks docks;
  docks.rgb = new RgbView;
  docks.depth = new DepthView;
  docks.model = new ModelView(&engine);
  docks.mask = new MaskView;
  docks.timeline = new Timeline;
  docks.source = new SourcePanel;
  QDockWidget* rgb = addDock(window, "rgb", QObject::tr("RGB"), docks.rgb, Qt::LeftDockWidgetArea);
  QDockWidget* depth = addDock(window, "depth", QObject::tr("Depth"), docks.depth, Qt::LeftDockWidgetArea);
  QDockWidget* model = addDock(window, "model", QObject::tr("Model render"), docks.model, Qt::RightDockWidgetArea);
  QDockWidget* mask = addDock(window, "mask", QObject::tr("Object mask"), docks.mask, Qt::RightDockWidgetArea);
  QDockWidget* timeline =
      addDock(window, "timeline", QObject::tr("Timeline"), docks.timeline, Qt::BottomDockWidgetArea);
  QDockWidget* source = addDock(window, "source", QObject::tr("Source"), docks.source, Qt::RightDockWidgetArea);
  docks.all = {rgb, depth, model, mask, timeline, source};
  window.splitDockWidget(rgb, depth, Qt::Vertical);
  window.splitDockWidget(model, mask, Qt::Horizontal);
  window.tabifyDockWidget(mask, source);
  mask->raise();
  return docks;
}

void addBoxesDock(QMainWindow& window, Docks& docks, QWidget* boxPanel) {
  QDockWidget* boxes = addDock(window, "boxes", QObject::tr("Box"), boxPanel, Qt::RightDockWidgetArea);
  window.tabifyDockWidget(docks.byName("source"), boxes);
  docks.all.append(boxes);
  docks.byName("mask")->raise();
}

}  // namespace hf::ui
