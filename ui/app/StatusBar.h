#pragma once
// The status bar: source, frame i/N, engine frame rate, tracking state, device, and the
// writer's queue and frames written.

#include <QStatusBar>

#include "ui/engine/EngineTypes.h"

class QLabel;

namespace hf::ui {

class StatusBar : public QStatusBar {
  Q_OBJECT

 public:
  explicit StatusBar(QWidget* parent = nullptr);
  QString sourceText() const;
  QString frameText() const;
  QString fpsText() const;
  QString trackingText() const;
  QString deviceText() const;
  QString writerText() const;

 public slots:
  void showSource(const hf::ui::SourceInfo& info);
  void showSnapshot(const hf::ui::SnapshotPtr& snapshot, const hf::ui::PlaybackStats& stats);
  void showWriter(const hf::session::WriterStatus& status);
  void clear();

 private:
  QLabel* addField(const QString& tip);

  QLabel *source_, *frame_, *fps_, *tracking_, *device_, *writer_;
  std::optional<std::int64_t> frameCount_;
};

}  // namespace hf::ui
