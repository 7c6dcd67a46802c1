#include "ui/detect/DetectPanel.h"

#include <QComboBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QSlider>
#include <QVBoxLayout>
#include <cmath>

#include "ui/detect/DetectionController.h"

namespace hf::ui {

namespace {

constexpr int kMaxStride = 8;
constexpr int kMaxVerboseLines = 2000;  // the readout keeps the newest lines

QSlider* makeSlider(int minimum, int maximum) {
  auto* slider = new QSlider(Qt::Horizontal);
  slider->setRange(minimum, maximum);
  slider->setTracking(true);
  return slider;
}

QWidget* sliderRow(QSlider* slider, QLabel* label) {
  auto* row = new QWidget;
  auto* layout = new QHBoxLayout(row);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(slider, 1);
  label->setMinimumWidth(48);
  layout->addWidget(label);
  return row;
}

}  // namespace

QStringList verboseLines(const session::DetectionSnapshot& s) {
  QStringList lines;
  lines << QStringLiteral("frame %1 · %2 detection%3 · depth %4 · stride %5 · threshold %6")
               .arg(s.frameIndex)
               .arg(s.found.detections.size())
               .arg(s.found.detections.size() == 1 ? "" : "s")
               .arg(s.depth)
               .arg(s.stride)
               .arg(double(s.threshold), 0, 'f', 3);
  for (std::size_t i = 0; i < s.found.detections.size(); ++i) {
    const detect::Detection& d = s.found.detections[i];
    lines << QStringLiteral("  %1: class %2 score %3 at (%4, %5, %6) m, q (%7 %8 %9 %10)")
                 .arg(i + 1)
                 .arg(d.classId)
                 .arg(double(d.score), 0, 'f', 3)
                 .arg(double(d.centre.x()), 0, 'f', 3)
                 .arg(double(d.centre.y()), 0, 'f', 3)
                 .arg(double(d.centre.z()), 0, 'f', 3)
                 .arg(double(d.orientation.x()), 0, 'f', 3)
                 .arg(double(d.orientation.y()), 0, 'f', 3)
                 .arg(double(d.orientation.z()), 0, 'f', 3)
                 .arg(double(d.orientation.w()), 0, 'f', 3);
  }
  return lines;
}

DetectPanel::DetectPanel(DetectionController& detection, bool interactive, QWidget* parent)
    : QWidget(parent),
      detection_(detection),
      interactive_(interactive),
      forest_(new QLineEdit),
      source_(new QLineEdit(QStringLiteral("synth:tiny"))),
      device_(new QComboBox),
      open_(new QPushButton(tr("Open"))),
      play_(new QPushButton(tr("Play"))),
      step_(new QPushButton(tr("Step"))),
      threshold_(makeSlider(0, kThresholdSteps / 2)),
      depth_(makeSlider(1, 1)),
      stride_(makeSlider(1, kMaxStride)),
      thresholdLabel_(new QLabel),
      depthLabel_(new QLabel),
      strideLabel_(new QLabel),
      orientation_(new QComboBox),
      status_(new QLabel(tr("nothing open"))),
      stages_(new QLabel),
      info_(new QLabel),
      verbose_(new QPlainTextEdit) {
  forest_->setPlaceholderText(tr("a folder of tree-*.json.gz (Train writes one)"));
  forest_->setToolTip(tr("The Hough forest: the one the Train mode just wrote, or any folder of tree files"));
  source_->setToolTip(tr("A TUM, 7-Scenes or dataset folder, an .oni file, openni[:URI] for a live device, or "
                         "synth:PRESET"));
  device_->addItems({QStringLiteral("auto"), QStringLiteral("cpu"), QStringLiteral("cuda")});
  device_->setEditable(true);
  orientation_->addItem(tr("refined (kernel density + mean shift)"), int(session::OrientationMode::Refined));
  orientation_->addItem(tr("modal bin (the thesis)"), int(session::OrientationMode::Modal));
  threshold_->setToolTip(tr("Minimum normalised vote mass of a detection (from the next frame on)"));
  depth_->setToolTip(tr("Tree depth the pixels descend to (root = 1; from the next frame on, no tree upload)"));
  stride_->setToolTip(tr("Vote with every n-th pixel in x and y (from the next frame on)"));
  for (QWidget* w : {static_cast<QWidget*>(threshold_), static_cast<QWidget*>(depth_),
                     static_cast<QWidget*>(stride_), static_cast<QWidget*>(orientation_),
                     static_cast<QWidget*>(play_), static_cast<QWidget*>(step_)})
    w->setEnabled(false);
  stages_->setTextFormat(Qt::PlainText);
  stages_->setWordWrap(true);
  info_->setWordWrap(true);
  status_->setWordWrap(true);
  verbose_->setReadOnly(true);
  verbose_->setMaximumBlockCount(kMaxVerboseLines);
  verbose_->setPlaceholderText(tr("verbose readout (v): positions, orientations and classes per frame"));
  verbose_->setVisible(false);
  // Space belongs to the Hough view toggle (Appendix C), not to the focused button.
  for (QPushButton* button : {open_, play_, step_}) button->setFocusPolicy(Qt::NoFocus);

  auto* forestRow = new QHBoxLayout;
  forestRow->addWidget(forest_, 1);
  auto* chooseForest = new QPushButton(tr("…"));
  chooseForest->setToolTip(tr("Choose the forest folder"));
  chooseForest->setFocusPolicy(Qt::NoFocus);
  forestRow->addWidget(chooseForest);
  auto* sourceRow = new QHBoxLayout;
  sourceRow->addWidget(source_, 1);
  auto* chooseSource = new QPushButton(tr("…"));
  chooseSource->setToolTip(tr("Choose a source folder"));
  chooseSource->setFocusPolicy(Qt::NoFocus);
  sourceRow->addWidget(chooseSource);
  auto* live = new QPushButton(tr("Live"));
  live->setToolTip(tr("The first live OpenNI2 device"));
  live->setFocusPolicy(Qt::NoFocus);
  sourceRow->addWidget(live);
  auto* buttons = new QHBoxLayout;
  buttons->addWidget(open_);
  buttons->addWidget(play_);
  buttons->addWidget(step_);

  auto* form = new QFormLayout;
  form->addRow(tr("Forest"), forestRow);
  form->addRow(tr("Source"), sourceRow);
  form->addRow(tr("Device"), device_);
  form->addRow(buttons);
  form->addRow(tr("Threshold"), sliderRow(threshold_, thresholdLabel_));
  form->addRow(tr("Tree depth"), sliderRow(depth_, depthLabel_));
  form->addRow(tr("Stride"), sliderRow(stride_, strideLabel_));
  form->addRow(tr("Orientation"), orientation_);
  auto* layout = new QVBoxLayout(this);
  layout->addLayout(form);
  layout->addWidget(info_);
  layout->addWidget(status_);
  layout->addWidget(stages_);
  layout->addWidget(verbose_, 1);
  layout->addStretch(0);
  updateSliderLabels();

  connect(chooseForest, &QPushButton::clicked, this, [this] {
    if (!interactive_) return;
    const QString folder = QFileDialog::getExistingDirectory(this, tr("Forest folder"), forest_->text());
    if (!folder.isEmpty()) forest_->setText(folder);
  });
  connect(chooseSource, &QPushButton::clicked, this, [this] {
    if (!interactive_) return;
    const QString folder = QFileDialog::getExistingDirectory(this, tr("Source folder"));
    if (!folder.isEmpty()) source_->setText(folder);
  });
  connect(live, &QPushButton::clicked, this, [this] { source_->setText(QStringLiteral("openni")); });
  connect(open_, &QPushButton::clicked, this, &DetectPanel::openNow);
  connect(play_, &QPushButton::clicked, this, [this] {
    if (detection_.isPlaying())
      detection_.pause();
    else
      detection_.play();
  });
  connect(step_, &QPushButton::clicked, &detection_, [this] { detection_.step(); });
  connect(threshold_, &QSlider::valueChanged, this, [this](int value) {
    updateSliderLabels();
    if (!updating_) detection_.setThreshold(float(value) / float(kThresholdSteps));
  });
  connect(depth_, &QSlider::valueChanged, this, [this](int value) {
    updateSliderLabels();
    if (!updating_) detection_.setDepth(value);
  });
  connect(stride_, &QSlider::valueChanged, this, [this](int value) {
    updateSliderLabels();
    if (!updating_) detection_.setStride(value);
  });
  connect(orientation_, &QComboBox::currentIndexChanged, this, [this] {
    if (updating_) return;
    OrientationChoice choice;
    choice.mode = session::OrientationMode(orientation_->currentData().toInt());
    detection_.setOrientation(choice);
  });

  connect(&detection_, &DetectionController::opened, this, &DetectPanel::showInfo);
  connect(&detection_, &DetectionController::optionsChanged, this, &DetectPanel::showInfo);
  connect(&detection_, &DetectionController::closed, this, [this] {
    for (QWidget* w : {static_cast<QWidget*>(threshold_), static_cast<QWidget*>(depth_),
                       static_cast<QWidget*>(stride_), static_cast<QWidget*>(orientation_),
                       static_cast<QWidget*>(play_), static_cast<QWidget*>(step_)})
      w->setEnabled(false);
    status_->setText(tr("nothing open"));
  });
  connect(&detection_, &DetectionController::playbackChanged, this,
          [this](bool playing) { play_->setText(playing ? tr("Pause") : tr("Play")); });
}

void DetectPanel::setForest(const QString& folder) { forest_->setText(folder); }
QString DetectPanel::forest() const { return forest_->text(); }
void DetectPanel::setSource(const QString& location) { source_->setText(location); }
QString DetectPanel::source() const { return source_->text(); }

void DetectPanel::setDevice(const QString& device) {
  if (device_->findText(device) < 0) device_->addItem(device);
  device_->setCurrentText(device);
}

void DetectPanel::setPresetSize(int frames, int width, int height) {
  presetFrames_ = frames;
  presetWidth_ = width;
  presetHeight_ = height;
}

DetectOpenRequest DetectPanel::request() const {
  DetectOpenRequest request;
  request.forest = forest_->text().trimmed();
  request.location = source_->text().trimmed();
  request.device = device_->currentText().trimmed();
  request.presetFrames = presetFrames_;
  request.presetWidth = presetWidth_;
  request.presetHeight = presetHeight_;
  request.boxesDataset = boxesDataset_;
  return request;
}

void DetectPanel::openNow() {
  verbose_->clear();
  detection_.open(request());
}

void DetectPanel::setVerbose(bool on) { verbose_->setVisible(on); }
bool DetectPanel::verbose() const { return !verbose_->isHidden(); }
QString DetectPanel::verboseText() const { return verbose_->toPlainText(); }
QString DetectPanel::statusText() const { return status_->text(); }
QString DetectPanel::stageText() const { return stages_->text(); }

void DetectPanel::showInfo(const DetectionInfo& info) {
  updating_ = true;
  threshold_->setValue(int(std::lround(info.options.meanShift.threshold * float(kThresholdSteps))));
  depth_->setRange(1, std::max(1, info.trainedDepth));
  depth_->setValue(info.depth);
  stride_->setValue(info.options.stride);
  orientation_->setCurrentIndex(orientation_->findData(
      int(info.options.refineOrientation ? session::OrientationMode::Refined : session::OrientationMode::Modal)));
  updating_ = false;
  updateSliderLabels();
  for (QWidget* w : {static_cast<QWidget*>(threshold_), static_cast<QWidget*>(depth_),
                     static_cast<QWidget*>(stride_), static_cast<QWidget*>(orientation_),
                     static_cast<QWidget*>(play_), static_cast<QWidget*>(step_)})
    w->setEnabled(true);
  info_->setText(tr("%1 trees, %2 classes, trained to depth %3 · %4 (%5, %6) · device %7 · trees uploaded %8×")
                     .arg(info.trees)
                     .arg(info.classCount - 1)
                     .arg(info.trainedDepth)
                     .arg(info.location, info.kind,
                          info.frameCount ? tr("%1 frames").arg(*info.frameCount) : tr("live"), info.device)
                     .arg(info.treeUploads));
}

void DetectPanel::updateSliderLabels() {
  thresholdLabel_->setText(QString::number(double(threshold_->value()) / kThresholdSteps, 'f', 3));
  depthLabel_->setText(QString::number(depth_->value()));
  strideLabel_->setText(QString::number(stride_->value()));
}

void DetectPanel::showFrame(const DetectionFramePtr& frame, const PlaybackStats& stats) {
  const session::DetectionSnapshot& s = frame->snapshot;
  status_->setText(tr("frame %1%2 · %3 detections · %4 fps (detection %5 ms)%6")
                       .arg(s.frameIndex + 1)
                       .arg(s.frameCount ? QStringLiteral("/%1").arg(*s.frameCount) : QString())
                       .arg(s.found.detections.size())
                       .arg(stats.framesPerSecond, 0, 'f', 1)
                       .arg(s.detectSeconds * 1e3, 0, 'f', 1)
                       .arg(stats.dropped ? tr(" · %1 not shown").arg(stats.dropped) : QString()));
  QStringList stages;
  for (const StageTiming& stage : s.stageTimes)
    stages << QStringLiteral("%1 %2 ms").arg(QString::fromStdString(stage.name)).arg(stage.totalSeconds * 1e3, 0, 'f', 1);
  stages_->setText(stages.isEmpty() ? QString() : tr("stages: ") + stages.join(QStringLiteral(" · ")));
  if (verbose()) verbose_->appendPlainText(verboseLines(s).join('\n'));
}

}  // namespace hf::ui
