#pragma once
// View menu: show or hide each dock, the model view's camera (follow the live camera,
// fit to the model, top / front / side views), the readout's length unit and the
// default layout.

#include <QObject>

#include "ui/actions/ActionContext.h"

class QMenu;

namespace hf::ui {

class ViewActions : public QObject {
  Q_OBJECT

 public:
  ViewActions(const ActionContext& context, QMenu* menu, QObject* parent = nullptr);

 private:
  ActionContext context_;
  QByteArray defaultLayout_;
};

}  // namespace hf::ui
