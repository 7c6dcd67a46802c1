#include "ui/review/ReviewDock.h"

#include <QDockWidget>
#include <QMainWindow>

#include "ui/app/Docks.h"
#include "ui/review/ReviewPanel.h"

namespace hf::ui {

ReviewPanel* addReviewDock(QMainWindow& window, Docks& docks, EngineController& engine, BoxDocument& document) {
  auto* panel = new ReviewPanel(engine, docks.timeline, document);
  auto* dock = new QDockWidget(QObject::tr("Review"), &window);
  dock->setObjectName(QStringLiteral("dock-review"));
  dock->setFeatures(QDockWidget::DockWidgetMovable | QDockWidget::DockWidgetClosable |
                    QDockWidget::DockWidgetFloatable);
  dock->setWidget(panel);
  window.addDockWidget(Qt::RightDockWidgetArea, dock);
  if (QDockWidget* mask = docks.byName(QStringLiteral("mask"))) {
    window.tabifyDockWidget(mask, dock);
    mask->raise();
  }
  docks.all.append(dock);
  return panel;
}

}  // namespace hf::ui
