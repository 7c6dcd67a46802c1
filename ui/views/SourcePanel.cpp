#include "ui/views/SourcePanel.h"

#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>
#include <vector>

#include "ui/engine/SourceOpening.h"

namespace hf::ui {

namespace {

constexpr int kPreviewWindow = 5;  // pixels each side of the centre for the median depth

io::SourceKind kindFromName(const QString& name) {
  for (io::SourceKind kind : {io::SourceKind::Tum, io::SourceKind::SevenScenes, io::SourceKind::Dataset,
                              io::SourceKind::Oni, io::SourceKind::OpenNIDevice, io::SourceKind::Synthetic})
    if (QString::fromStdString(io::toString(kind)) == name) return kind;
  return io::SourceKind::Dataset;
}

}  // namespace

QString metricPreview(const session::AnnotationSnapshot& snapshot) {
  const Image<float>& depth = snapshot.depth;
  std::vector<float> values;
  const int cx = depth.width() / 2, cy = depth.height() / 2;
  for (int y = cy - kPreviewWindow; y <= cy + kPreviewWindow; ++y)
    for (int x = cx - kPreviewWindow; x <= cx + kPreviewWindow; ++x)
      if (x >= 0 && y >= 0 && x < depth.width() && y < depth.height() && depth(x, y) > 0 && std::isfinite(depth(x, y)))
        values.push_back(depth(x, y));
  if (values.empty()) return QObject::tr("no depth at the image centre");
  std::nth_element(values.begin(), values.begin() + std::ptrdiff_t(values.size() / 2), values.end());
  const double z = values[values.size() / 2];
  const Intrinsics& k = snapshot.intrinsics;
  const double width = z * k.width / k.fx, height = z * k.height / k.fy;
  return QObject::tr("centre %1 m away; the image spans %2 x %3 m there; view %4° x %5°")
      .arg(z, 0, 'f', 3)
      .arg(width, 0, 'f', 2)
      .arg(height, 0, 'f', 2)
      .arg(2.0 * std::atan(0.5 * k.width / k.fx) * 180.0 / M_PI, 0, 'f', 1)
      .arg(2.0 * std::atan(0.5 * k.height / k.fy) * 180.0 / M_PI, 0, 'f', 1);
}

SourcePanel::SourcePanel(QWidget* parent)
    : QWidget(parent),
      summary_(new QLabel(this)),
      kind_(new QLabel(this)),
      depthUnit_(new QLabel(this)),
      size_(new QLabel(this)),
      preview_(new QLabel(this)),
      form_(new QFormLayout) {
  summary_->setWordWrap(true);
  kind_->setWordWrap(true);
  preview_->setWordWrap(true);
  form_->addRow(tr("Source"), summary_);
  form_->addRow(tr("Kind"), kind_);
  form_->addRow(tr("Depth"), depthUnit_);
  form_->addRow(tr("Image"), size_);
  fx_ = addSpin(tr("fx (px)"), 5000);
  fy_ = addSpin(tr("fy (px)"), 5000);
  cx_ = addSpin(tr("cx (px)"), 5000);
  cy_ = addSpin(tr("cy (px)"), 5000);
  form_->addRow(tr("Preview"), preview_);
  apply_ = new QPushButton(tr("Apply intrinsics"), this);
  apply_->setToolTip(tr("Use these intrinsics for the project and open the source again"));
  useSource_ = new QPushButton(tr("Use the source's"), this);
  auto* buttons = new QHBoxLayout;
  buttons->addWidget(apply_);
  buttons->addWidget(useSource_);
  buttons->addStretch(1);
  auto* layout = new QVBoxLayout(this);
  layout->addLayout(form_);
  layout->addLayout(buttons);
  layout->addStretch(1);
  connect(apply_, &QPushButton::clicked, this, [this] { emit intrinsicsEdited(editedIntrinsics()); });
  connect(useSource_, &QPushButton::clicked, this, [this] { emit intrinsicsEdited(std::nullopt); });
  clear();
}

QDoubleSpinBox* SourcePanel::addSpin(const QString& name, double maximum) {
  auto* spin = new QDoubleSpinBox(this);
  spin->setRange(0.0, maximum);
  spin->setDecimals(3);
  form_->addRow(name, spin);
  return spin;
}

Intrinsics SourcePanel::editedIntrinsics() const {
  Intrinsics k = info_ ? info_->intrinsics : Intrinsics{};
  k.fx = float(fx_->value());
  k.fy = float(fy_->value());
  k.cx = float(cx_->value());
  k.cy = float(cy_->value());
  return k;
}

QString SourcePanel::previewText() const { return preview_->text(); }

void SourcePanel::clear() {
  info_.reset();
  summary_->setText(tr("nothing open"));
  kind_->clear();
  depthUnit_->clear();
  size_->clear();
  preview_->clear();
  for (QWidget* w : std::initializer_list<QWidget*>{fx_, fy_, cx_, cy_, apply_, useSource_}) w->setEnabled(false);
}

void SourcePanel::showSource(const SourceInfo& info) {
  info_ = info;
  summary_->setText(info.location);
  kind_->setText(tr("%1 · %2 · ground truth %3 · poses %4 · %5")
                     .arg(info.kind, info.frameCount ? tr("%1 frames").arg(*info.frameCount) : tr("live"),
                          info.hasGroundTruth ? tr("yes") : tr("no"),
                          info.groundTruthPoses ? tr("ground truth") : tr("tracked"), info.deviceDescription));
  depthUnit_->setText(tr("metres in the engine; stored as %1").arg(depthStorageDescription(kindFromName(info.kind))));
  const Intrinsics& k = info.intrinsics;
  size_->setText(tr("%1 x %2 px · intrinsics %3")
                     .arg(k.width)
                     .arg(k.height)
                     .arg(info.projectIntrinsics ? tr("from the project") : tr("from the source")));
  fx_->setValue(k.fx);
  fy_->setValue(k.fy);
  cx_->setValue(k.cx);
  cy_->setValue(k.cy);
  for (QWidget* w : std::initializer_list<QWidget*>{fx_, fy_, cx_, cy_, apply_}) w->setEnabled(true);
  useSource_->setEnabled(info.projectIntrinsics);
}

void SourcePanel::showSnapshot(const SnapshotPtr& snapshot) { preview_->setText(metricPreview(*snapshot)); }

}  // namespace hf::ui
