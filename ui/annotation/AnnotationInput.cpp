#include "ui/annotation/AnnotationInput.h"

#include <cmath>

namespace hf::ui {

namespace {
constexpr float kDegree = 3.14159265358979f / 180.0f;

// The unit direction in the plane with normal n closest to v; zero when v is along n.
Eigen::Vector3f inPlane(const Eigen::Vector3f& v, const Eigen::Vector3f& n) {
  const Eigen::Vector3f p = v - v.dot(n) * n;
  return p.norm() > 1e-4f ? Eigen::Vector3f(p.normalized()) : Eigen::Vector3f::Zero();
}
}  // namespace

BoxShape applyMouseDrag(MouseMode mode, const BoxShape& start, const PinholeCamera& camera,
                        const Eigen::Vector2f& deltaPixels) {
  BoxShape result = start;
  const float right = deltaPixels.x(), up = -deltaPixels.y();
  const Eigen::Vector3f z = shapeAxis(start, 2);
  switch (mode) {
    case MouseMode::TranslateXY: {
      const Eigen::Matrix3f camera3 = camera.worldFromCamera.linear();
      Eigen::Vector3f screenRight = inPlane(camera3.col(0), z), away = inPlane(camera3.col(2), z);
      // Looking straight down the box's z, "away" is the screen's up direction.
      if (away.isZero()) away = inPlane(-camera3.col(1), z);
      result.worldFromObject.translation() += kTranslateMetresPerPixel * (right * screenRight + up * away);
      break;
    }
    case MouseMode::TranslateZ: result.worldFromObject.translation() += kTranslateMetresPerPixel * up * z; break;
    case MouseMode::ScaleXY:
      result.size.x() = std::max(kMinBoxEdge, start.size.x() + kScaleMetresPerPixel * right);
      result.size.y() = std::max(kMinBoxEdge, start.size.y() + kScaleMetresPerPixel * up);
      break;
    case MouseMode::ScaleZ: result.size.z() = std::max(kMinBoxEdge, start.size.z() + kScaleMetresPerPixel * up); break;
    case MouseMode::None:
    case MouseMode::PlaceObject: break;
  }
  return result;
}

AnnotationInput::AnnotationInput(BoxDocument* document, QObject* parent) : QObject(parent), document_(document) {
  connect(document_, &BoxDocument::changed, this, [this] { syncGizmo(); });
  connect(document_, &BoxDocument::selectionChanged, this, [this] { syncGizmo(); });
}

void AnnotationInput::syncGizmo() {
  const DocumentBox* selected = document_->selected();
  if (gizmo_.dragging() && (!selected || selected->box.id != dragBox_)) {
    gizmo_.endDrag();
    finishDrag();
  }
  if (!gizmo_.dragging()) {
    gizmo_.setShape(selected ? std::optional<BoxShape>(BoxShape::of(selected->box)) : std::nullopt);
    if (!selected) gizmo_.setHover({});
  }
  emit gizmoChanged();
}

void AnnotationInput::setMode(MouseMode mode) {
  if (mode == mode_) return;
  mode_ = mode;
  emit cursorChanged(cursorFor(mode));
}

void AnnotationInput::trigger(AnnotationAction action, bool autoRepeat) {
  const int selected = document_->selectedId();
  if (auto rotation = rotationOf(action)) {
    if (!selected) return;
    if (!autoRepeat || heldDragId_ == 0) {
      document_->endDrag(heldDragId_);
      heldDragId_ = document_->beginDrag();
    }
    document_->rotate(selected, rotation->first, rotation->second * kDegree, heldDragId_);
    return;
  }
  switch (action) {
    case AnnotationAction::ClassUp: document_->incrementClass(); break;
    case AnnotationAction::ClassDown: document_->decrementClass(); break;
    case AnnotationAction::NewObject: setMode(MouseMode::PlaceObject); break;
    case AnnotationAction::ObjectReady: document_->markReady(selected); break;
    case AnnotationAction::NextObject: document_->selectNext(); break;
    case AnnotationAction::PreviousObject: document_->selectPrevious(); break;
    case AnnotationAction::DeleteObject: document_->removeBox(selected); break;
    case AnnotationAction::ViewLeft: emit viewRotateRequested(-kViewRotationStepDegrees, 0.0f); break;
    case AnnotationAction::ViewRight: emit viewRotateRequested(kViewRotationStepDegrees, 0.0f); break;
    case AnnotationAction::ViewUp: emit viewRotateRequested(0.0f, kViewRotationStepDegrees); break;
    case AnnotationAction::ViewDown: emit viewRotateRequested(0.0f, -kViewRotationStepDegrees); break;
    default: break;
  }
}

bool AnnotationInput::keyPress(int key, Qt::KeyboardModifiers modifiers, bool autoRepeat) {
  const auto action = actionForKey(key, modifiers);
  if (!action) return false;
  if (key != heldKey_) {
    document_->endDrag(heldDragId_);
    heldDragId_ = 0;
  }
  heldKey_ = key;
  trigger(*action, autoRepeat);
  return true;
}

void AnnotationInput::keyRelease(int key, bool autoRepeat) {
  if (autoRepeat || key != heldKey_) return;
  document_->endDrag(heldDragId_);
  heldDragId_ = 0;
  heldKey_ = 0;
}

bool AnnotationInput::mousePress(const PinholeCamera& camera, const Eigen::Vector2f& pixel, Qt::MouseButton button,
                                 Qt::KeyboardModifiers modifiers) {
  if (mode_ == MouseMode::PlaceObject) {
    if (button != Qt::LeftButton) {
      setMode(MouseMode::None);  // any other button cancels placing
      return true;
    }
    setMode(MouseMode::None);
    emit placeRequested(QPointF(pixel.x(), pixel.y()), document_->currentClass());
    return true;
  }
  const DocumentBox* selected = document_->selected();
  if (!selected || dragId_ != 0) return false;
  dragBox_ = selected->box.id;
  dragStart_ = BoxShape::of(selected->box);
  pressPixel_ = pixel;
  dragCamera_ = camera;
  if (button == Qt::LeftButton && !(modifiers & Qt::ControlModifier)) {
    const GizmoHandle handle = gizmo_.hitTest(camera, pixel);
    if (handle.valid() && gizmo_.beginDrag(camera, handle, pixel)) {
      dragId_ = document_->beginDrag();
      emit gizmoChanged();
      return true;
    }
  }
  const MouseMode mode = mouseModeFor(button, modifiers);
  if (mode == MouseMode::None) return false;
  dragMode_ = mode;
  dragId_ = document_->beginDrag();
  emit cursorChanged(cursorFor(mode));
  return true;
}

bool AnnotationInput::mouseMove(const PinholeCamera& camera, const Eigen::Vector2f& pixel, Qt::MouseButtons buttons) {
  if (dragId_ == 0) {
    if (buttons != Qt::NoButton || mode_ == MouseMode::PlaceObject) return false;
    const GizmoHandle hover = gizmo_.hitTest(camera, pixel);
    if (hover == gizmo_.hover()) return false;
    gizmo_.setHover(hover);
    emit gizmoChanged();
    return true;
  }
  std::optional<BoxShape> shape;
  if (gizmo_.dragging())
    shape = gizmo_.dragTo(pixel);
  else
    shape = applyMouseDrag(dragMode_, dragStart_, dragCamera_, pixel - pressPixel_);
  if (shape) document_->setShape(dragBox_, *shape, dragId_);
  return true;
}

bool AnnotationInput::mouseRelease(const PinholeCamera& camera, const Eigen::Vector2f& pixel, Qt::MouseButton button) {
  (void)button;
  if (dragId_ == 0) return false;
  mouseMove(camera, pixel, Qt::NoButton);
  gizmo_.endDrag();
  finishDrag();
  syncGizmo();
  return true;
}

void AnnotationInput::finishDrag() {
  const int dragId = dragId_;
  dragId_ = 0;
  const bool thesisMode = dragMode_ != MouseMode::None;
  dragMode_ = MouseMode::None;
  document_->endDrag(dragId);
  if (thesisMode) emit cursorChanged(cursorFor(mode_));
}

}  // namespace hf::ui
