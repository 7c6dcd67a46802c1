#include "ui/review/ReviewPanel.h"

#include <QButtonGroup>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QRadioButton>
#include <QSignalBlocker>
#include <QSlider>
#include <QVBoxLayout>
#include <algorithm>

#include "ui/engine/EngineController.h"
#include "ui/review/RefinePanel.h"
#include "ui/views/ImageCanvas.h"
#include "ui/views/ImageConversion.h"
#include "ui/views/Timeline.h"

namespace hf::ui {

namespace {
constexpr float kMaskOpacity = 0.6f;  // as the mask dock
}

ReviewPanel::ReviewPanel(EngineController& engine, Timeline* timeline, BoxDocument& document, QWidget* parent)
    : QWidget(parent),
      engine_(engine),
      timeline_(timeline),
      live_(new QRadioButton(tr("Live frames"), this)),
      written_(new QRadioButton(tr("Written frames"), this)),
      threshold_(new QDoubleSpinBox(this)),
      canvas_(new ImageCanvas(this)),
      info_(new QLabel(this)),
      writtenSlider_(new QSlider(Qt::Horizontal, this)),
      writtenLabel_(new QLabel(this)),
      scope_(new QComboBox(this)),
      rewrite_(new QPushButton(tr("Re-write"), this)),
      cancel_(new QPushButton(tr("Cancel"), this)),
      progress_(new QProgressBar(this)),
      rewriteLabel_(new QLabel(this)),
      refine_(new RefinePanel(engine, document, this)) {
  live_->setChecked(true);
  auto* group = new QButtonGroup(this);
  group->addButton(live_);
  group->addButton(written_);
  threshold_->setRange(0.0, 1.0);
  threshold_->setSingleStep(0.05);
  threshold_->setDecimals(2);
  threshold_->setValue(double(track_.threshold()));
  threshold_->setToolTip(tr("Frames whose lowest box agreement is below this are flagged (red on the timeline)"));
  auto* top = new QHBoxLayout;
  top->addWidget(live_);
  top->addWidget(written_);
  top->addStretch(1);
  top->addWidget(new QLabel(tr("flag below"), this));
  top->addWidget(threshold_);

  canvas_->setPlaceholder(tr("no frame to review yet"));
  info_->setWordWrap(true);
  writtenSlider_->setTracking(true);  // reading a written frame is cheap: scrub as it moves
  writtenSlider_->setEnabled(false);
  writtenLabel_->setMinimumWidth(110);
  auto* scrub = new QHBoxLayout;
  scrub->addWidget(writtenSlider_, 1);
  scrub->addWidget(writtenLabel_);

  scope_->addItem(tr("This frame"), int(Scope::ThisFrame));
  scope_->addItem(tr("Flagged frames"), int(Scope::Flagged));
  scope_->addItem(tr("All written frames"), int(Scope::AllWritten));
  rewrite_->setToolTip(tr("Write the chosen frames again with the boxes as they are now"));
  cancel_->setToolTip(tr("Stop after the frame being written; the frames done stay written"));
  progress_->setTextVisible(true);
  progress_->setFormat(tr("%v / %m frames"));
  progress_->setRange(0, 1);
  progress_->setValue(0);
  auto* rewriteRow = new QHBoxLayout;
  rewriteRow->addWidget(scope_);
  rewriteRow->addWidget(rewrite_);
  rewriteRow->addWidget(progress_, 1);
  rewriteRow->addWidget(cancel_);
  auto* rewriteBox = new QGroupBox(tr("Re-write with the edited boxes"), this);
  auto* rewriteLayout = new QVBoxLayout(rewriteBox);
  rewriteLayout->addLayout(rewriteRow);
  rewriteLayout->addWidget(rewriteLabel_);
  auto* refineBox = new QGroupBox(tr("Refine"), this);
  auto* refineLayout = new QVBoxLayout(refineBox);
  refineLayout->addWidget(refine_);

  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(2, 2, 2, 2);
  layout->addLayout(top);
  layout->addWidget(canvas_, 4);
  layout->addWidget(info_);
  layout->addLayout(scrub);
  layout->addWidget(rewriteBox);
  layout->addWidget(refineBox, 2);

  connect(live_, &QRadioButton::toggled, this, [this](bool on) {
    if (on) showLive();
  });
  connect(written_, &QRadioButton::toggled, this, [this](bool on) {
    if (on) showWritten(writtenSlider_->value());
  });
  connect(writtenSlider_, &QSlider::valueChanged, this, [this](int value) {
    if (written_->isChecked()) showWritten(value);
  });
  connect(threshold_, &QDoubleSpinBox::valueChanged, this, &ReviewPanel::setThreshold);
  connect(rewrite_, &QPushButton::clicked, this, [this] { rewrite(Scope(scope_->currentData().toInt())); });
  connect(cancel_, &QPushButton::clicked, &engine_, &EngineController::cancelRewrite);
  connect(scope_, &QComboBox::currentIndexChanged, this, [this] { updateControls(); });
  connect(&engine_, &EngineController::snapshotReady, this,
          [this](const SnapshotPtr& snapshot, const PlaybackStats&) { onSnapshot(snapshot); });
  connect(&engine_, &EngineController::writerChanged, this, &ReviewPanel::onWriter);
  connect(&engine_, &EngineController::opened, this, [this] {
    track_.clear();
    writtenSources_.clear();
    if (timeline_) timeline_->clearMarks();
    updateControls();
  });
  connect(&engine_, &EngineController::rewriteProgress, this, [this](const RewriteProgress& p) {
    rewriting_ = true;
    progress_->setRange(0, int(std::max<qint64>(p.total, 1)));
    progress_->setValue(int(p.done));
    rewriteLabel_->setText(p.frame >= 0 ? tr("re-wrote frame %1 (%2 of %3)").arg(p.frame).arg(p.done).arg(p.total)
                                        : tr("re-writing %1 frames…").arg(p.total));
    updateControls();
  });
  connect(&engine_, &EngineController::rewriteFinished, this, [this](qint64 done, qint64 total, bool cancelled) {
    rewriting_ = false;
    progress_->setRange(0, int(std::max<qint64>(total, 1)));
    progress_->setValue(int(done));
    rewriteLabel_->setText(cancelled ? tr("stopped: %1 of %2 frames re-written").arg(done).arg(total)
                                     : tr("%1 frames re-written").arg(done));
    updateControls();
    engine_.listWrittenFrames();
    if (written_->isChecked()) showWritten(writtenSlider_->value());  // it may have changed on disk
    emit rewriteDone(done, total, cancelled);
  });
  connect(&reader_, &WrittenFrames::frameRead, this, &ReviewPanel::onWrittenFrame);
  connect(&engine_, &EngineController::writtenFramesListed, this, [this](const QList<qint64>& frames) {
    writtenSources_ = frames;
    updateControls();
  });
  updateControls();
}

QString ReviewPanel::infoText() const { return info_->text(); }

bool ReviewPanel::showingWritten() const { return written_->isChecked(); }

void ReviewPanel::setThreshold(double threshold) {
  threshold = std::clamp(threshold, 0.0, 1.0);
  track_.setThreshold(float(threshold));
  if (threshold_->value() != threshold) {
    const QSignalBlocker quiet(threshold_);
    threshold_->setValue(threshold);
  }
  for (qint64 frame : track_.frames()) remark(frame);
  updateControls();
}

void ReviewPanel::remark(std::int64_t frame) {
  if (timeline_) timeline_->setMark(frame, track_.markColour(frame));
}

void ReviewPanel::onSnapshot(const SnapshotPtr& snapshot) {
  track_.record(*snapshot);
  remark(snapshot->frameIndex);
  if (snapshot->written) engine_.listWrittenFrames();
  if (live_->isChecked()) showSnapshotFrame(snapshot);
  updateControls();
}

void ReviewPanel::showSnapshotFrame(const SnapshotPtr& snapshot) {
  const annotate::MaskResult& mask = snapshot->mask;
  canvas_->setImage(mask.mask.empty() ? toQImage(snapshot->color)
                                      : maskOverlay(snapshot->color, mask.mask, kMaskOpacity));
  const FrameAgreement agreement = agreementOf(*snapshot);
  QStringList parts;
  for (const auto& [id, value] : agreement.boxes)
    parts << tr("box %1: %2%").arg(id).arg(double(value) * 100.0, 0, 'f', 1);
  QString text = tr("frame %1").arg(snapshot->frameIndex);
  if (!snapshot->annotated)
    text += tr(" · not annotated (no ready box, or not tracked)");
  else if (!agreement.known())
    text += tr(" · no agreement: no box has mask pixels");
  else
    text += tr(" · agreement %1% (%2)")
                .arg(double(*agreement.minimum) * 100.0, 0, 'f', 1)
                .arg(parts.join(QStringLiteral(", ")));
  if (track_.flagged(snapshot->frameIndex)) text += tr(" · flagged: the masks drift");
  if (snapshot->written) text += tr(" · written");
  info_->setText(text);
}

void ReviewPanel::showLive() {
  live_->setChecked(true);
  if (engine_.current()) showSnapshotFrame(engine_.current());
}

void ReviewPanel::showWritten(qint64 index) {
  if (!written_->isChecked()) {
    const QSignalBlocker quiet(written_);  // toggled would read the slider's frame as well
    written_->setChecked(true);
  }
  if (folder_.isEmpty()) {
    canvas_->setImage({});
    info_->setText(tr("nothing written yet: File ▸ Write training data…"));
    emit writtenShown();
    return;
  }
  reader_.read(folder_, index);
}

void ReviewPanel::onWrittenFrame(const WrittenFramePtr& frame) {
  if (!written_->isChecked()) return;
  if (!frame->error.isEmpty()) {
    canvas_->setImage({});
    info_->setText(tr("cannot show written frame %1: %2").arg(frame->index).arg(frame->error));
    emit writtenShown();
    return;
  }
  canvas_->setImage(frame->overlay);
  QStringList objects;
  for (const io::ObjectAnnotation& object : frame->objects)
    objects << tr("object %1 · class %2").arg(object.id).arg(object.classId);
  // The written frames are numbered in writing order, which is the source's when playing forwards.
  const QString source = frame->index < writtenSources_.size()
                             ? tr(" (source frame %1)").arg(writtenSources_[frame->index])
                             : QString();
  info_->setText(tr("written frame %1 of %2%3 · %4")
                     .arg(frame->index)
                     .arg(frame->count)
                     .arg(source)
                     .arg(objects.isEmpty() ? tr("no objects") : objects.join(QStringLiteral("; "))));
  emit writtenShown();
}

void ReviewPanel::onWriter(const session::WriterStatus& status) {
  if (!status.folder.empty()) folder_ = QString::fromStdString(status.folder.string());
  writtenCount_ = status.written;
  writtenSlider_->setRange(0, int(std::max<qint64>(writtenCount_ - 1, 0)));
  writtenSlider_->setEnabled(writtenCount_ > 0);
  writtenLabel_->setText(tr("written %1").arg(writtenCount_));
  engine_.listWrittenFrames();
  updateControls();
}

QList<qint64> ReviewPanel::framesFor(Scope scope) const {
  switch (scope) {
    case Scope::ThisFrame: {
      if (written_->isChecked()) {
        const int i = writtenSlider_->value();
        return i < writtenSources_.size() ? QList<qint64>{writtenSources_[i]} : QList<qint64>{};
      }
      return engine_.current() ? QList<qint64>{engine_.current()->frameIndex} : QList<qint64>{};
    }
    case Scope::Flagged: {
      // Only written frames can be written again.
      QList<qint64> frames;
      for (qint64 frame : track_.flaggedFrames())
        if (writtenSources_.contains(frame)) frames << frame;
      return frames;
    }
    case Scope::AllWritten:
      return writtenSources_;
  }
  return {};
}

void ReviewPanel::rewrite(Scope scope) {
  const QList<qint64> frames = framesFor(scope);
  if (frames.isEmpty() || rewriting_ || !engine_.current()) return;
  RewriteRequest request;
  request.frames = frames;
  // The session's boxes at the current frame are the edited ones: make them hold from
  // the first frame to write on (setBoxFrom takes frames up to the current one), then write.
  request.boxes = engine_.current()->boxes;
  request.fromFrame = std::min<qint64>(*std::min_element(frames.begin(), frames.end()), engine_.current()->frameIndex);
  rewriting_ = true;
  progress_->setRange(0, int(frames.size()));
  progress_->setValue(0);
  rewriteLabel_->setText(tr("re-writing %1 frames…").arg(frames.size()));
  updateControls();
  engine_.rewriteFrames(request);
}

void ReviewPanel::updateControls() {
  const Scope scope = Scope(scope_->currentData().toInt());
  const qint64 count = framesFor(scope).size();
  rewrite_->setEnabled(!rewriting_ && count > 0 && engine_.current());
  rewrite_->setText(count > 0 ? tr("Re-write %1").arg(count) : tr("Re-write"));
  cancel_->setEnabled(rewriting_);
  scope_->setItemText(1, tr("Flagged frames (%1)").arg(framesFor(Scope::Flagged).size()));
  scope_->setItemText(2, tr("All written frames (%1)").arg(writtenSources_.size()));
}

}  // namespace hf::ui
