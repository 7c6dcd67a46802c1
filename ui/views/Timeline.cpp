#include "ui/views/Timeline.h"

#include <QHBoxLayout>
#include <QLabel>
#include <QSlider>
#include <algorithm>

namespace hf::ui {

Timeline::Timeline(QWidget* parent)
    : QWidget(parent), slider_(new QSlider(Qt::Horizontal, this)), label_(new QLabel(this)) {
  // Seek on release only: every seek makes the engine process a frame.
  slider_->setTracking(false);
  slider_->setEnabled(false);
  label_->setMinimumWidth(110);
  // A strip, not a pane: the dock keeps its height when the window grows.
  setSizePolicy(QSizePolicy::Preferred, QSizePolicy::Fixed);
  auto* layout = new QHBoxLayout(this);
  layout->setContentsMargins(4, 2, 4, 2);
  layout->addWidget(slider_, 1);
  layout->addWidget(label_);
  connect(slider_, &QSlider::valueChanged, this, [this](int value) {
    updateLabel();
    if (!updating_) emit seekRequested(value);
  });
  connect(slider_, &QSlider::sliderMoved, this, [this](int) { updateLabel(); });
  updateLabel();
}

void Timeline::setFrameCount(std::optional<std::int64_t> frames) {
  frames_ = frames;
  updating_ = true;
  slider_->setEnabled(frames.has_value() && *frames > 0);
  slider_->setRange(0, frames ? int(std::max<std::int64_t>(*frames - 1, 0)) : 0);
  slider_->setPageStep(frames ? std::max(1, int(*frames / 20)) : 1);
  updating_ = false;
  updateLabel();
}

void Timeline::setFrame(std::int64_t frame) {
  if (slider_->isSliderDown()) return;  // the user is dragging
  updating_ = true;
  slider_->setValue(int(frame));
  updating_ = false;
  updateLabel();
}

int Timeline::frame() const { return slider_->value(); }

void Timeline::updateLabel() {
  const int shown = slider_->isSliderDown() ? slider_->sliderPosition() : slider_->value();
  label_->setText(frames_ ? tr("frame %1 / %2").arg(shown).arg(*frames_) : tr("live"));
}

}  // namespace hf::ui
