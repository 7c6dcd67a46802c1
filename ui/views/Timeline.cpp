#include "ui/views/Timeline.h"

#include <QHBoxLayout>
#include <QLabel>
#include <QPainter>
#include <QSlider>
#include <QStyle>
#include <QStyleOptionSlider>
#include <QVBoxLayout>
#include <algorithm>

namespace hf::ui {

// The strip of per-frame ticks under the slider, aligned with the slider's handle positions.
class MarkStrip : public QWidget {
 public:
  MarkStrip(QSlider* slider, QWidget* parent) : QWidget(parent), slider_(slider) {
    setFixedHeight(6);
    setAttribute(Qt::WA_TransparentForMouseEvents);
  }
  QMap<std::int64_t, QColor> marks;

  // The x (this strip's pixels, which share the slider's left edge) of `frame`.
  int xOf(std::int64_t frame) const {
    QStyleOptionSlider option;
    option.initFrom(slider_);
    option.orientation = Qt::Horizontal;
    option.minimum = slider_->minimum();
    option.maximum = slider_->maximum();
    const QRect handle = slider_->style()->subControlRect(QStyle::CC_Slider, &option, QStyle::SC_SliderHandle, slider_);
    const int span = std::max(1, slider_->width() - handle.width());
    return handle.width() / 2 + QStyle::sliderPositionFromValue(slider_->minimum(), slider_->maximum(), int(frame), span);
  }

 protected:
  void paintEvent(QPaintEvent*) override {
    QPainter painter(this);
    for (auto it = marks.cbegin(); it != marks.cend(); ++it) {
      const int x = xOf(it.key());
      painter.fillRect(QRect(x - 1, 0, 3, height()), it.value());
    }
  }

 private:
  QSlider* slider_;
};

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
  marks_ = new MarkStrip(slider_, this);
  auto* track = new QVBoxLayout;
  track->setContentsMargins(0, 0, 0, 0);
  track->setSpacing(0);
  track->addWidget(slider_);
  track->addWidget(marks_);
  layout->addLayout(track, 1);
  layout->addWidget(label_);
  connect(slider_, &QSlider::valueChanged, this, [this](int value) {
    updateLabel();
    if (!updating_) emit seekRequested(value);
  });
  connect(slider_, &QSlider::sliderMoved, this, [this](int) { updateLabel(); });
  updateLabel();
}

void Timeline::setFrameCount(std::optional<std::int64_t> frames) {
  if (frames != frames_) clearMarks();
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

void Timeline::setMark(std::int64_t frame, const QColor& colour) {
  if (colour.isValid())
    marks_->marks.insert(frame, colour);
  else
    marks_->marks.remove(frame);
  marks_->update();
}

void Timeline::clearMarks() {
  marks_->marks.clear();
  marks_->update();
}

const QMap<std::int64_t, QColor>& Timeline::marks() const { return marks_->marks; }

int Timeline::markX(std::int64_t frame) const { return marks_->x() + marks_->xOf(frame); }

void Timeline::updateLabel() {
  const int shown = slider_->isSliderDown() ? slider_->sliderPosition() : slider_->value();
  label_->setText(frames_ ? tr("frame %1 / %2").arg(shown).arg(*frames_) : tr("live"));
}

}  // namespace hf::ui
