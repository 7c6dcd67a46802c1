#include "ui/app/StatusBar.h"

#include <QFileInfo>
#include <QLabel>

namespace hf::ui {

StatusBar::StatusBar(QWidget* parent) : QStatusBar(parent) {
  source_ = addField(tr("The open source"));
  frame_ = addField(tr("The frame shown / frames in the source"));
  fps_ = addField(tr("Frames the engine processes per second, and frames the display skipped"));
  tracking_ = addField(tr("KinectFusion's tracking state at the frame shown"));
  device_ = addField(tr("The engine's compute device"));
  writer_ = addField(tr("Training data: frames queued for the writer and frames on disk"));
  clear();
}

QLabel* StatusBar::addField(const QString& tip) {
  auto* label = new QLabel(this);
  label->setToolTip(tip);
  addPermanentWidget(label);
  return label;
}

QString StatusBar::sourceText() const { return source_->text(); }
QString StatusBar::frameText() const { return frame_->text(); }
QString StatusBar::fpsText() const { return fps_->text(); }
QString StatusBar::trackingText() const { return tracking_->text(); }
QString StatusBar::deviceText() const { return device_->text(); }
QString StatusBar::writerText() const { return writer_->text(); }

void StatusBar::clear() {
  source_->setText(tr("no source"));
  frame_->setText(tr("frame -"));
  fps_->setText(tr("- fps"));
  tracking_->setText(tr("tracking -"));
  device_->setText(tr("device -"));
  writer_->setText(tr("not writing"));
  frameCount_.reset();
}

void StatusBar::showSource(const SourceInfo& info) {
  clear();
  const QString name = QFileInfo(info.location).fileName();
  source_->setText(QStringLiteral("%1 (%2)").arg(name.isEmpty() ? info.location : name, info.kind));
  source_->setToolTip(info.location);
  device_->setText(info.device);
  device_->setToolTip(info.deviceDescription);
  frameCount_ = info.frameCount;
}

void StatusBar::showSnapshot(const SnapshotPtr& snapshot, const PlaybackStats& stats) {
  const std::optional<std::int64_t> count = snapshot->frameCount ? snapshot->frameCount : frameCount_;
  frame_->setText(count ? tr("frame %1/%2").arg(snapshot->frameIndex).arg(*count)
                        : tr("frame %1").arg(snapshot->frameIndex));
  fps_->setText(stats.dropped > 0 ? tr("%1 fps (%2 not shown)").arg(stats.framesPerSecond, 0, 'f', 1).arg(stats.dropped)
                                  : tr("%1 fps").arg(stats.framesPerSecond, 0, 'f', 1));
  tracking_->setText(tr("tracking %1").arg(QString::fromStdString(fusion::toString(snapshot->tracking.state))));
  tracking_->setToolTip(QString::fromStdString(snapshot->tracking.message));
  showWriter(snapshot->writer);
}

void StatusBar::showWriter(const session::WriterStatus& status) {
  if (!status.active && status.written == 0) {
    writer_->setText(tr("not writing"));
    return;
  }
  writer_->setText(status.active ? tr("writing: %1 queued, %2 written").arg(status.queued).arg(status.written)
                                 : tr("wrote %1 frames").arg(status.written));
  writer_->setToolTip(QString::fromStdString(status.folder.string()));
}

}  // namespace hf::ui
