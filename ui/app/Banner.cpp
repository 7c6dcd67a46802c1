#include "ui/app/Banner.h"

#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>

namespace hf::ui {

Banner::Banner(QWidget* parent)
    : QFrame(parent),
      label_(new QLabel(this)),
      reset_(new QPushButton(tr("Reset"), this)),
      dismiss_(new QPushButton(tr("Dismiss"), this)) {
  setObjectName(QStringLiteral("banner"));
  label_->setWordWrap(true);
  label_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  reset_->setToolTip(tr("Clear the reconstruction and start it again at the next frame"));
  auto* layout = new QHBoxLayout(this);
  layout->setContentsMargins(8, 4, 8, 4);
  layout->addWidget(label_, 1);
  layout->addWidget(reset_);
  layout->addWidget(dismiss_);
  connect(reset_, &QPushButton::clicked, this, [this] {
    emit resetRequested();
    clearTrackingLost();
  });
  connect(dismiss_, &QPushButton::clicked, this, [this] {
    trackingLost_ = false;
    hide();
  });
  hide();
}

void Banner::showMessage(const QString& text, const QString& colour, bool withReset) {
  label_->setText(text);
  setStyleSheet(QStringLiteral("#banner { background: %1; } #banner QLabel { color: black; }").arg(colour));
  reset_->setVisible(withReset);
  show();
}

void Banner::showError(ErrorKind kind, const QString& message) {
  trackingLost_ = false;
  showMessage(tr("%1 error: %2").arg(QLatin1String(toString(kind)), message), QStringLiteral("#f4b6b6"), false);
}

void Banner::showTrackingLost(const QString& message) {
  trackingLost_ = true;
  showMessage(
      tr("Tracking lost: %1. Move back to where tracking was good, or Reset to start the model again.").arg(message),
      QStringLiteral("#f6dc8c"), true);
}

void Banner::clearTrackingLost() {
  if (!trackingLost_) return;
  trackingLost_ = false;
  hide();
}

QString Banner::text() const { return isHidden() ? QString() : label_->text(); }

}  // namespace hf::ui
