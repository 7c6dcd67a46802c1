#include "ui/actions/ViewActions.h"

#include <QAction>
#include <QDockWidget>
#include <QMenu>
#include <QSettings>

#include "ui/app/MainWindow.h"
#include "ui/app/Settings.h"
#include "ui/views/DepthView.h"
#include "ui/views/ModelView.h"

namespace hf::ui {

ViewActions::ViewActions(const ActionContext& context, QMenu* menu, QObject* parent)
    : QObject(parent), context_(context), defaultLayout_(context.window->saveState()) {
  MainWindow* window = context_.window;
  for (QDockWidget* dock : window->docks().all) menu->addAction(dock->toggleViewAction());
  menu->addSeparator();

  ModelView* model = window->docks().model;
  QMenu* camera = menu->addMenu(tr("Model &camera"));
  QAction* follow = camera->addAction(tr("&Follow the live camera"), model, [model] { model->setFollowing(true); });
  follow->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_0));
  camera->addAction(tr("F&it to the model"), model, &ModelView::fitToModel)->setShortcut(QKeySequence(Qt::Key_F));
  camera->addAction(tr("&Top view"), model, [model] { model->showStandardView(StandardView::Top); })
      ->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_1));
  camera->addAction(tr("F&ront view"), model, [model] { model->showStandardView(StandardView::Front); })
      ->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_2));
  camera->addAction(tr("&Side view"), model, [model] { model->showStandardView(StandardView::Side); })
      ->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_3));
  QAction* millimetres = menu->addAction(tr("Lengths in &millimetres"));
  millimetres->setCheckable(true);
  millimetres->setToolTip(tr("The depth readout in millimetres instead of metres"));
  auto applyUnit = [this](bool mm) {
    settings::set(*context_.settings, settings::kLengthUnit, mm ? QStringLiteral("mm") : QStringLiteral("m"));
    context_.window->docks().depth->setLengthUnit(mm ? LengthUnit::Millimetres : LengthUnit::Metres);
  };
  millimetres->setChecked(settings::get(*context_.settings, settings::kLengthUnit) == QLatin1String("mm"));
  applyUnit(millimetres->isChecked());
  connect(millimetres, &QAction::toggled, this, applyUnit);
  menu->addSeparator();
  menu->addAction(tr("&Default layout"), this, [this] { context_.window->restoreState(defaultLayout_); });
}

}  // namespace hf::ui
