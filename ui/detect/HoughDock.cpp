#include "ui/detect/HoughDock.h"

#include <QDoubleSpinBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QTabWidget>
#include <QVBoxLayout>

#include "ui/detect/HoughGlView.h"
#include "ui/detect/HoughProjectionView.h"

namespace hf::ui {

HoughDock::HoughDock(bool withGl, QWidget* parent)
    : QWidget(parent), projections_(new HoughProjectionView), readout_(new QLabel) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(2, 2, 2, 2);
  readout_->setText(tr("no frame yet"));
  readout_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  if (!withGl) {
    layout->addWidget(projections_, 1);
    layout->addWidget(readout_);
    return;
  }
  gl_ = new HoughGlView;
  tabs_ = new QTabWidget;
  tabs_->addTab(projections_, tr("Projections"));
  tabs_->addTab(gl_, tr("3D cells"));
  cellThreshold_ = new QDoubleSpinBox;
  cellThreshold_->setDecimals(5);
  cellThreshold_->setRange(0.00001, 0.1);
  cellThreshold_->setSingleStep(0.0001);
  cellThreshold_->setValue(HoughCellRequest{}.threshold);
  cellThreshold_->setToolTip(tr("The 3D view draws the cells holding at least this share of the frame's votes"));
  auto* row = new QHBoxLayout;
  row->addWidget(new QLabel(tr("3D cells above")));
  row->addWidget(cellThreshold_);
  row->addStretch(1);
  layout->addWidget(tabs_, 1);
  layout->addLayout(row);
  layout->addWidget(readout_);
  connect(tabs_, &QTabWidget::currentChanged, this, [this] { emit cellRequestChanged(cellRequest()); });
  connect(cellThreshold_, &QDoubleSpinBox::valueChanged, this, [this] { emit cellRequestChanged(cellRequest()); });
}

void HoughDock::showThreeD(bool on) {
  if (tabs_) tabs_->setCurrentIndex(on ? 1 : 0);
}

bool HoughDock::threeDShown() const { return tabs_ && tabs_->currentIndex() == 1; }

HoughCellRequest HoughDock::cellRequest() const {
  HoughCellRequest request;
  request.on = threeDShown();
  if (cellThreshold_) request.threshold = float(cellThreshold_->value());
  return request;
}

QString HoughDock::readout() const { return readout_->text(); }

void HoughDock::showFrame(const DetectionFramePtr& frame) {
  projections_->showFrame(frame);
  if (gl_) gl_->showFrame(frame);
  const session::DetectionSnapshot& s = frame->snapshot;
  QString text = tr("frame %1 · %2 votes from %3 pixels · %4 detections")
                     .arg(s.frameIndex)
                     .arg(s.found.totalVotes, 0, 'g', 4)
                     .arg(s.found.validPixels)
                     .arg(s.found.detections.size());
  if (threeDShown())
    text += tr(" · %1 of %2 cells above %3 drawn")
                .arg(frame->cells.size())
                .arg(frame->cellsAbove)
                .arg(double(frame->cellThreshold), 0, 'g', 3);
  if (!s.houghAlongZ) text += tr(" · no projections in this frame (the dock was hidden)");
  readout_->setText(text);
}

void HoughDock::clear() {
  projections_->clear();
  if (gl_) gl_->clear();
  readout_->setText(tr("no frame yet"));
}

}  // namespace hf::ui
