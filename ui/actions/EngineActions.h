#pragma once
// Engine menu: the compute device, whether to integrate at ground-truth poses (for the
// next source opened), and resetting the reconstruction.

#include <QObject>

#include "ui/actions/ActionContext.h"

class QMenu;

namespace hf::ui {

/// The devices to offer: "auto", "cpu" and "cuda:N" for each GPU this build can use.
QStringList deviceChoices();

class EngineActions : public QObject {
  Q_OBJECT

 public:
  EngineActions(const ActionContext& context, QMenu* menu, QObject* parent = nullptr);

 private:
  ActionContext context_;
};

}  // namespace hf::ui
