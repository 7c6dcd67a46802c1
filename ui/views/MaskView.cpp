#include "ui/views/MaskView.h"

#include <QListWidget>
#include <QPixmap>
#include <QVBoxLayout>

#include "ui/views/ImageCanvas.h"
#include "ui/views/ImageConversion.h"

namespace hf::ui {

namespace {
constexpr float kMaskOpacity = 0.6f;
}

MaskView::MaskView(QWidget* parent) : QWidget(parent), canvas_(new ImageCanvas(this)), objects_(new QListWidget(this)) {
  canvas_->setPlaceholder(tr("no mask: no box holds at this frame"));
  objects_->setMaximumHeight(110);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(2, 2, 2, 2);
  layout->addWidget(canvas_, 1);
  layout->addWidget(objects_);
}

QStringList MaskView::objectLines() const {
  QStringList lines;
  for (int i = 0; i < objects_->count(); ++i) lines << objects_->item(i)->text();
  return lines;
}

void MaskView::showSnapshot(const SnapshotPtr& snapshot) {
  const annotate::MaskResult& mask = snapshot->mask;
  canvas_->setImage(mask.mask.empty() ? QImage() : maskOverlay(snapshot->color, mask.mask, kMaskOpacity));
  objects_->clear();
  for (std::size_t i = 0; i < mask.objects.size(); ++i) {
    const annotate::ObjectVisibility& object = mask.objects[i];
    const int classId = i < snapshot->boxes.size() ? snapshot->boxes[i].classId : 0;
    bool kept = false;
    for (const io::ObjectAnnotation& written : snapshot->objects) kept = kept || written.id == object.id;
    QPixmap swatch(12, 12);
    swatch.fill(objectColour(object.id));
    objects_->addItem(
        new QListWidgetItem(QIcon(swatch), tr("object %1 · class %2 · visible %3% · %4 px%5")
                                               .arg(object.id)
                                               .arg(classId)
                                               .arg(double(object.visibleFraction) * 100.0, 0, 'f', 1)
                                               .arg(object.maskPixels)
                                               .arg(kept ? QString() : tr(" · left out (seen too little)"))));
  }
  if (mask.objects.empty()) objects_->addItem(tr("no objects at this frame"));
}

}  // namespace hf::ui
