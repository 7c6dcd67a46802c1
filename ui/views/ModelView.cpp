#include "ui/views/ModelView.h"

#include <QContextMenuEvent>
#include <QHBoxLayout>
#include <QKeyEvent>
#include <QMouseEvent>
#include <QPainter>
#include <QToolButton>
#include <QVBoxLayout>
#include <QWheelEvent>
#include <cmath>

#include "ui/annotation/AnnotationKeyMap.h"
#include "ui/engine/EngineController.h"
#include "ui/views/ImageConversion.h"
#include "ui/views/RgbView.h"

namespace hf::ui {

namespace {

constexpr int kMaxRenderPixels = 320 * 240;
constexpr float kOrbitRadiansPerPixel = 0.01f;
constexpr float kZoomPerWheelStep = 0.85f;  // one wheel notch (120 units) towards the pivot
constexpr float kPi = 3.14159265358979f;
constexpr int kClickSlopPixels = 3;  // a right press moving less is a click, not an orbit

}  // namespace

ModelCanvas::ModelCanvas(QWidget* parent) : ImageCanvas(parent) {
  setFocusPolicy(Qt::StrongFocus);
  setPlaceholder(tr("no model yet: play a few frames"));
}

void ModelCanvas::setOverlay(const std::vector<annotate::WorldBox>& boxes, const Pose& renderPose,
                             const Intrinsics& renderIntrinsics, const Eigen::Vector3f& pivot) {
  boxes_ = boxes;
  renderPose_ = renderPose;
  renderIntrinsics_ = renderIntrinsics;
  pivot_ = pivot;
  setCamera(PinholeCamera{renderIntrinsics, renderPose});
  update();
}

void ModelCanvas::paintOverlay(QPainter& painter) {
  const double scale = painter.transform().m11();
  if (!tool()) paintBoxWireframes(painter, boxes_, renderPose_, renderIntrinsics_, scale);
  const Eigen::Vector3f p = renderPose_.inverse() * pivot_;
  if (p.z() > 0) {
    float u = 0, v = 0;
    renderIntrinsics_.project(p.x(), p.y(), p.z(), u, v);
    const double r = 5.0 / std::max(scale, 1e-6);
    painter.setPen(QPen(QColor(255, 255, 255, 200), 1.0 / std::max(scale, 1e-6)));
    painter.drawLine(QPointF(u - r, v), QPointF(u + r, v));
    painter.drawLine(QPointF(u, v - r), QPointF(u, v + r));
  }
}

void ModelCanvas::mousePressEvent(QMouseEvent* event) {
  if (event->button() == Qt::RightButton) {
    dragFrom_ = event->position();
    pressedAt_ = event->position();
    dragged_ = false;
    panning_ = event->modifiers() & Qt::ShiftModifier;
    setCursor(panning_ ? Qt::ClosedHandCursor : Qt::SizeAllCursor);
    return;
  }
  ImageCanvas::mousePressEvent(event);
}

void ModelCanvas::mouseMoveEvent(QMouseEvent* event) {
  if (dragFrom_ && (event->buttons() & Qt::RightButton)) {
    const QPointF delta = event->position() - *dragFrom_;
    dragFrom_ = event->position();
    if ((event->position() - pressedAt_).manhattanLength() > kClickSlopPixels) dragged_ = true;
    if (panning_) {
      const double scale = imageToWidget().m11();
      if (scale > 0) emit panBy(float(delta.x() / scale), float(delta.y() / scale));
    } else {
      emit orbitBy(-float(delta.x()) * kOrbitRadiansPerPixel, -float(delta.y()) * kOrbitRadiansPerPixel);
    }
    return;
  }
  ImageCanvas::mouseMoveEvent(event);
}

void ModelCanvas::mouseReleaseEvent(QMouseEvent* event) {
  if (event->button() == Qt::RightButton && dragFrom_) {
    dragFrom_.reset();
    unsetCursor();
    // A right click that did not drag opens the tool's menu (Appendix A's right-click menu).
    if (!dragged_) emit contextMenuRequested(event->globalPosition().toPoint());
    return;
  }
  ImageCanvas::mouseReleaseEvent(event);
}

void ModelCanvas::contextMenuEvent(QContextMenuEvent* event) { event->accept(); }

void ModelCanvas::mouseDoubleClickEvent(QMouseEvent* event) {
  if (const auto pixel = widgetToImage(event->position())) emit pickAt(*pixel);
}

void ModelCanvas::wheelEvent(QWheelEvent* event) {
  const float steps = float(event->angleDelta().y()) / 120.0f;
  if (steps != 0.0f) emit zoomBy(std::pow(kZoomPerWheelStep, steps));
}

void ModelCanvas::keyPressEvent(QKeyEvent* event) {
  if (tool()) {  // the annotation keys (arrows included) are the window's
    event->ignore();
    return;
  }
  const float step = kViewRotationStepDegrees * kPi / 180.0f;
  switch (event->key()) {
    case Qt::Key_Left:
      emit orbitBy(step, 0);
      return;
    case Qt::Key_Right:
      emit orbitBy(-step, 0);
      return;
    case Qt::Key_Up:
      emit orbitBy(0, step);
      return;
    case Qt::Key_Down:
      emit orbitBy(0, -step);
      return;
    default:
      ImageCanvas::keyPressEvent(event);
  }
}

ModelView::ModelView(EngineController* engine, QWidget* parent)
    : QWidget(parent), engine_(engine), canvas_(new ModelCanvas(this)) {
  auto* buttons = new QHBoxLayout;
  buttons->setContentsMargins(0, 0, 0, 0);
  follow_ = addButton(tr("Follow"), tr("Show the model from the live camera"));
  follow_->setCheckable(true);
  follow_->setChecked(true);
  buttons->addWidget(follow_);
  QToolButton* fit = addButton(tr("Fit"), tr("Frame the whole reconstruction volume"));
  QToolButton* top = addButton(tr("Top"), tr("Look down on the volume (far camera, narrow field of view)"));
  QToolButton* front = addButton(tr("Front"), tr("Look along the first camera's direction (nearly orthographic)"));
  QToolButton* side = addButton(tr("Side"), tr("Look from the right of the front view (nearly orthographic)"));
  for (QToolButton* b : {fit, top, front, side}) buttons->addWidget(b);
  buttons->addStretch(1);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(2, 2, 2, 2);
  layout->addLayout(buttons);
  layout->addWidget(canvas_, 1);

  connect(follow_, &QToolButton::toggled, this, &ModelView::setFollowing);
  connect(fit, &QToolButton::clicked, this, &ModelView::fitToModel);
  connect(top, &QToolButton::clicked, this, [this] { showStandardView(StandardView::Top); });
  connect(front, &QToolButton::clicked, this, [this] { showStandardView(StandardView::Front); });
  connect(side, &QToolButton::clicked, this, [this] { showStandardView(StandardView::Side); });
  connect(canvas_, &ModelCanvas::orbitBy, this,
          [this](float yaw, float pitch) { moveCamera(orbit(camera_, yaw, pitch)); });
  connect(canvas_, &ModelCanvas::panBy, this, [this](float dx, float dy) {
    if (shown_) moveCamera(pan(camera_, shown_->intrinsics, dx, dy));
  });
  connect(canvas_, &ModelCanvas::zoomBy, this, [this](float factor) { moveCamera(zoom(camera_, factor)); });
  connect(canvas_, &ModelCanvas::pickAt, this, [this](QPointF pixel) {
    if (!shown_ || shown_->vertices.empty()) return;
    const int u = int(std::lround(pixel.x())), v = int(std::lround(pixel.y()));
    if (u < 0 || v < 0 || u >= shown_->vertices.width() || v >= shown_->vertices.height()) return;
    const fusion::Float3 hit = shown_->vertices(u, v);
    if (std::isnan(hit.x)) return;  // no surface there: the pivot stays
    moveCamera(withPivot(camera_, Eigen::Vector3f(hit.x, hit.y, hit.z)));
  });
  connect(engine_, &EngineController::rendered, this, &ModelView::showRender);
}

QToolButton* ModelView::addButton(const QString& text, const QString& tip) {
  auto* button = new QToolButton(this);
  button->setText(text);
  button->setToolTip(tip);
  return button;
}

QSize ModelView::renderSize(int width, int height) {
  width = std::max(width, 16);
  height = std::max(height, 16);
  const double pixels = double(width) * height;
  const double scale = pixels > kMaxRenderPixels ? std::sqrt(kMaxRenderPixels / pixels) : 1.0;
  return {std::max(16, int(width * scale)), std::max(16, int(height * scale))};
}

void ModelView::rotateView(float yawDegrees, float pitchDegrees) {
  moveCamera(orbit(camera_, yawDegrees * kPi / 180.0f, pitchDegrees * kPi / 180.0f));
}

void ModelView::setFollowing(bool follow) {
  following_ = follow;
  if (follow_->isChecked() != follow) follow_->setChecked(follow);
  if (follow && snapshot_) {
    camera_.fovYDegrees = kPerspectiveFovDegrees;
    showSnapshot(snapshot_);
  }
}

void ModelView::moveCamera(const ViewCamera& camera) {
  camera_ = camera;
  setFollowing(false);
  requestRender();
}

void ModelView::showSnapshot(const SnapshotPtr& snapshot) {
  snapshot_ = snapshot;
  if (!haveUp_) {
    camera_.up = imageUp(snapshot->worldFromCamera);
    forward_ = snapshot->worldFromCamera.linear().col(2);
    haveUp_ = true;
  }
  // A box's z axis is the normal of the plane it stands on: the world's up, better than
  // the first camera's image up, which tilts with the camera.
  if (!snapshot->boxes.empty()) camera_.up = snapshot->boxes.front().worldFromObject.linear().col(2).normalized();
  if (following_) {
    camera_.worldFromCamera = snapshot->worldFromCamera;
    camera_.fovYDegrees = kPerspectiveFovDegrees;
    // Orbit about the volume's centre until the user picks a point.
    if (const auto& volume = engine_->volume())
      camera_.pivot = volume->worldFromVolume * Eigen::Vector3f::Constant(0.5f * volume->size);
  }
  requestRender();
}

void ModelView::fitToModel() {
  const auto& volume = engine_->volume();
  if (!volume) return;
  const QSize size = renderSize(canvas_->width(), canvas_->height());
  camera_.fovYDegrees = kPerspectiveFovDegrees;
  moveCamera(fitToVolume(camera_, volume->worldFromVolume, volume->size, size.width(), size.height()));
}

void ModelView::showStandardView(StandardView view) {
  const auto& volume = engine_->volume();
  if (!volume) return;
  const QSize size = renderSize(canvas_->width(), canvas_->height());
  moveCamera(standardView(view, camera_, volume->worldFromVolume, volume->size, forward_, size.width(), size.height()));
}

void ModelView::requestRender() {
  if (!snapshot_) return;
  if (inFlight_ != 0) {
    dirty_ = true;  // asked again when the one in flight comes back
    return;
  }
  const QSize size = renderSize(canvas_->width(), canvas_->height());
  inFlight_ = engine_->render(camera_.worldFromCamera, viewIntrinsics(camera_, size.width(), size.height()));
  dirty_ = false;
}

void ModelView::showRender(const RenderPtr& images, quint64 requestId) {
  if (requestId != inFlight_) return;  // an answer to another view, or superseded
  inFlight_ = 0;
  if (images) {  // null: no model yet, or the render failed (reported through failed())
    shown_ = images;
    canvas_->setImage(toQImage(images->shaded));
    canvas_->setOverlay(snapshot_ ? snapshot_->boxes : std::vector<annotate::WorldBox>{}, images->pose,
                        images->intrinsics, camera_.pivot);
  }
  if (dirty_) {
    requestRender();  // the camera or the model changed meanwhile: its answer comes next
    return;
  }
  emit renderShown();
}

}  // namespace hf::ui
