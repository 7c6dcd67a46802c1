#include "ui/views/DepthView.h"

#include <QLabel>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>
#include <vector>

#include "ui/views/ImageCanvas.h"
#include "ui/views/ImageConversion.h"

namespace hf::ui {

namespace {

// The 2nd and 98th percentiles of the valid depth (metres): a range that a few stray
// far pixels do not flatten.
std::pair<float, float> depthRange(const Image<float>& depth) {
  std::vector<float> values;
  values.reserve(std::size_t(depth.pixelCount()));
  for (std::int64_t i = 0; i < depth.pixelCount(); ++i) {
    const float z = depth.data()[i];
    if (z > 0.0f && std::isfinite(z)) values.push_back(z);
  }
  if (values.empty()) return {0.0f, 1.0f};
  auto at = [&](double q) {
    auto it = values.begin() + std::ptrdiff_t(q * double(values.size() - 1));
    std::nth_element(values.begin(), it, values.end());
    return *it;
  };
  const float low = at(0.02), high = at(0.98);
  return {low, std::max(high, low + 0.01f)};
}

}  // namespace

QString depthReadout(const session::AnnotationSnapshot& snapshot, int u, int v, LengthUnit unit) {
  const Image<float>& depth = snapshot.depth;
  if (u < 0 || v < 0 || u >= depth.width() || v >= depth.height()) return QObject::tr("outside the image");
  const float z = depth(u, v);
  if (!(z > 0.0f) || !std::isfinite(z)) return QObject::tr("pixel (%1, %2): no depth").arg(u).arg(v);
  float x = 0, y = 0;
  snapshot.intrinsics.backProject(float(u), float(v), z, x, y);
  const Eigen::Vector3f camera(x, y, z);
  const Eigen::Vector3f world = snapshot.worldFromCamera * camera;
  const bool mm = unit == LengthUnit::Millimetres;
  const double scale = mm ? 1000.0 : 1.0;
  const int decimals = mm ? 0 : 3;
  const QString name = mm ? QStringLiteral("mm") : QStringLiteral("m");
  auto point = [&](const Eigen::Vector3f& p) {
    return QStringLiteral("(%1, %2, %3) %4")
        .arg(p.x() * scale, 0, 'f', decimals)
        .arg(p.y() * scale, 0, 'f', decimals)
        .arg(p.z() * scale, 0, 'f', decimals)
        .arg(name);
  };
  return QObject::tr("pixel (%1, %2): %3 %4 · camera %5 · world %6")
      .arg(u)
      .arg(v)
      .arg(z * scale, 0, 'f', decimals)
      .arg(name, point(camera), point(world));
}

DepthView::DepthView(QWidget* parent)
    : QWidget(parent), canvas_(new ImageCanvas(this)), range_(new QLabel(this)), readout_(new QLabel(this)) {
  canvas_->setPlaceholder(tr("no depth"));
  readout_->setText(tr("move the mouse over the depth for metres and 3D points"));
  readout_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(2, 2, 2, 2);
  layout->addWidget(canvas_, 1);
  layout->addWidget(range_);
  layout->addWidget(readout_);
  connect(canvas_, &ImageCanvas::hovered, this, &DepthView::showReadout);
}

QString DepthView::readout() const { return readout_->text(); }

void DepthView::showSnapshot(const SnapshotPtr& snapshot) {
  snapshot_ = snapshot;
  const auto [low, high] = depthRange(snapshot->depth);
  canvas_->setImage(depthToQImage(snapshot->depth, low, high));
  range_->setText(tr("colours: %1 m (red) to %2 m (blue)").arg(double(low), 0, 'f', 2).arg(double(high), 0, 'f', 2));
}

void DepthView::showReadout(std::optional<QPointF> pixel) {
  if (!snapshot_ || !pixel) return;
  readout_->setText(depthReadout(*snapshot_, int(std::lround(pixel->x())), int(std::lround(pixel->y())), unit_));
}

}  // namespace hf::ui
