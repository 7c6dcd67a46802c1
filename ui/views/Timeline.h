#pragma once
// The timeline dock: a slider over the source's frames that follows playback and seeks
// when released, with the frame counter beside it. Live devices have no timeline.

#include <QWidget>
#include <cstdint>
#include <optional>

class QLabel;
class QSlider;

namespace hf::ui {

class Timeline : public QWidget {
  Q_OBJECT

 public:
  explicit Timeline(QWidget* parent = nullptr);
  /// Frames in the source (nullopt: a live device, no seeking).
  void setFrameCount(std::optional<std::int64_t> frames);
  /// Moves the handle to `frame` without seeking.
  void setFrame(std::int64_t frame);
  int frame() const;
  QSlider* slider() const { return slider_; }

 signals:
  void seekRequested(qint64 frame);

 private:
  void updateLabel();

  QSlider* slider_;
  QLabel* label_;
  std::optional<std::int64_t> frames_;
  bool updating_ = false;
};

}  // namespace hf::ui
