#pragma once
// The timeline dock: a slider over the source's frames that follows playback and seeks
// when released, with the frame counter beside it. Live devices have no timeline.

#include <QColor>
#include <QMap>
#include <QWidget>
#include <cstdint>
#include <optional>

class QLabel;
class QSlider;

namespace hf::ui {

class MarkStrip;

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

  // Per-frame marks (the review's agreement flags): a coloured tick under the slider at
  // each marked frame. They are kept until cleared or the frame count changes.
  /// Marks `frame` with `colour` (replacing its mark); an invalid colour removes it.
  void setMark(std::int64_t frame, const QColor& colour);
  void clearMarks();
  const QMap<std::int64_t, QColor>& marks() const;
  /// The x (widget pixels of the timeline) of `frame`'s tick.
  int markX(std::int64_t frame) const;

 signals:
  void seekRequested(qint64 frame);

 private:
  void updateLabel();

  QSlider* slider_;
  QLabel* label_;
  MarkStrip* marks_ = nullptr;  // paints the ticks under the slider
  std::optional<std::int64_t> frames_;
  bool updating_ = false;
};

}  // namespace hf::ui
