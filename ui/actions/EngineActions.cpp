#include "ui/actions/EngineActions.h"

#include <QAction>
#include <QActionGroup>
#include <QMenu>
#include <QSettings>

#include "hf/core/Device.h"
#include "ui/app/Settings.h"
#include "ui/engine/EngineController.h"

namespace hf::ui {

QStringList deviceChoices() {
  QStringList choices{QStringLiteral("auto"), QStringLiteral("cpu")};
  for (int i = 0; i < cudaDeviceCount(); ++i) choices << QStringLiteral("cuda:%1").arg(i);
  return choices;
}

EngineActions::EngineActions(const ActionContext& context, QMenu* menu, QObject* parent)
    : QObject(parent), context_(context) {
  QMenu* devices = menu->addMenu(tr("&Device"));
  devices->setToolTip(tr("Used by the next source opened"));
  auto* group = new QActionGroup(this);
  const QString current = settings::get(*context_.settings, settings::kDevice);
  for (const QString& device : deviceChoices()) {
    QAction* action = devices->addAction(device);
    action->setCheckable(true);
    action->setChecked(device == current);
    group->addAction(action);
    connect(action, &QAction::triggered, this,
            [this, device] { settings::set(*context_.settings, settings::kDevice, device); });
  }
  QAction* groundTruth = menu->addAction(tr("Use &ground-truth poses"));
  groundTruth->setCheckable(true);
  groundTruth->setChecked(settings::get(*context_.settings, settings::kGroundTruthPoses));
  groundTruth->setToolTip(
      tr("Integrate at the source's ground-truth camera poses instead of tracking "
         "(for the next source opened)"));
  connect(groundTruth, &QAction::toggled, this,
          [this](bool on) { settings::set(*context_.settings, settings::kGroundTruthPoses, on); });
  menu->addSeparator();
  QAction* reset = menu->addAction(tr("&Reset reconstruction"), context_.engine, &EngineController::reset);
  reset->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_R));
  reset->setToolTip(tr("Clear the model; the next frame starts it again (after tracking is lost)"));
}

}  // namespace hf::ui
