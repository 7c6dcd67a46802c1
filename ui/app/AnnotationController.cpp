#include "ui/app/AnnotationController.h"

#include <QKeyEvent>
#include <QMenu>

#include "ui/annotation/BoxPanel.h"
#include "ui/annotation/GizmoPainter.h"
#include "ui/engine/EngineController.h"
#include "ui/engine/SourceOpening.h"
#include "ui/views/ModelView.h"
#include "ui/views/RgbView.h"

namespace hf::ui {

namespace {

Eigen::Vector2f toEigen(QPointF p) { return {float(p.x()), float(p.y())}; }

}  // namespace

AnnotationController::AnnotationController(EngineController& engine, const Docks& docks, QWidget* window,
                                           bool interactive)
    : engine_(engine), docks_(docks), window_(window), input_(&document_), panel_(new BoxPanel(&document_)) {
  if (interactive) {
    project_.setPrompt(ProjectStore::messageBoxPrompt(window));
    project_.setPathPrompt(ProjectStore::fileDialogPathPrompt(window));
  } else {
    project_.setPrompt([](const QString&) { return UnsavedChoice::Discard; });
    project_.setPathPrompt([] { return std::optional<std::filesystem::path>(); });
  }
  docks_.rgb->setTool(this);
  docks_.model->canvas()->setTool(this);

  connect(&document_, &BoxDocument::changed, this, &AnnotationController::repaintViews);
  connect(&document_, &BoxDocument::selectionChanged, this, &AnnotationController::repaintViews);
  connect(&document_, &BoxDocument::sessionEdit, this, &AnnotationController::onSessionEdit);
  connect(&input_, &AnnotationInput::gizmoChanged, this, &AnnotationController::repaintViews);
  connect(&input_, &AnnotationInput::cursorChanged, this, &AnnotationController::setViewCursors);
  connect(&input_, &AnnotationInput::placeRequested, this, &AnnotationController::onPlaceRequested);
  connect(&input_, &AnnotationInput::viewRotateRequested, docks_.model, &ModelView::rotateView);
  connect(docks_.model->canvas(), &ImageCanvas::contextMenuRequested, this, &AnnotationController::showMenu);
  connect(docks_.rgb, &ImageCanvas::contextMenuRequested, this, &AnnotationController::showMenu);
  connect(&engine_, &EngineController::opened, this, &AnnotationController::onOpened);
  connect(&engine_, &EngineController::snapshotReady, this, &AnnotationController::onSnapshot);
  connect(&engine_, &EngineController::editApplied, this, [this] { editsInFlight_ = std::max(0, editsInFlight_ - 1); });
  connect(&engine_, &EngineController::placementFound, this,
          [this](const annotate::PlacementResult& placement) { document_.addBox(placement.box, false); });
}

AnnotationController::~AnnotationController() {
  docks_.rgb->setTool(nullptr);
  docks_.model->canvas()->setTool(nullptr);
  project_.flush();
}

void AnnotationController::onOpened(const SourceInfo& info) {
  // A new source: its boxes come with its first snapshot; drafts of the old one go.
  std::vector<int> drafts;
  for (const DocumentBox& box : document_.boxes())
    if (!box.ready) drafts.push_back(box.box.id);
  for (int id : drafts) document_.removeBox(id);
  document_.syncReadyBoxes({});
  document_.undoStack()->clear();
  editsInFlight_ = 0;
  interimPending_ = false;
  projectStarted_ = false;
  if (!info.request.projectPath.isEmpty()) {
    QString error;
    projectStarted_ = project_.open(info.request.projectPath.toStdString(), &error);
    if (projectStarted_) return;
  }
  try {
    pendingProject_ = projectForRequest(info.request);
  } catch (const Error&) {
    // The worker opened this very request, so it reads; nothing to keep otherwise.
    pendingProject_ = annotate::AnnotationProject{};
  }
}

bool AnnotationController::mayClose() { return !projectStarted_ || project_.maybeClose(); }

void AnnotationController::startProject() {
  if (projectStarted_ || pendingProject_.source.empty()) return;
  project_.setNew(pendingProject_);
  projectStarted_ = true;
}

void AnnotationController::onSnapshot(const SnapshotPtr& snapshot) {
  current_ = snapshot;
  // While an edit travels to the worker (or a drag is on), the document is ahead of the
  // session: take the session's boxes only when both agree on what was sent.
  if (editsInFlight_ == 0 && !interimPending_) document_.syncReadyBoxes(snapshot->boxes);
}

void AnnotationController::onSessionEdit(const SessionEdit& edit, bool interim) {
  if (interim) {
    interimPending_ = true;
    return;
  }
  interimPending_ = false;
  ++editsInFlight_;
  if (edit.kind == SessionEdit::Kind::Set)
    engine_.setBox(edit.box);
  else
    engine_.removeBox(edit.box.id);
  startProject();
  project_.recordEdit(edit, current_ ? current_->frameIndex : 0);
}

void AnnotationController::onPlaceRequested(QPointF pixel, int classId) {
  if (!pressCamera_) return;
  PlaceInViewRequest request;
  request.worldFromCamera = pressCamera_->worldFromCamera;
  request.intrinsics = pressCamera_->intrinsics;
  request.u = float(pixel.x());
  request.v = float(pixel.y());
  request.classId = classId;
  request.id = document_.nextFreeId();
  engine_.placeInView(request);
}

bool AnnotationController::keyPress(const QKeyEvent& event) {
  return input_.keyPress(event.key(), event.modifiers(), event.isAutoRepeat());
}

void AnnotationController::keyRelease(const QKeyEvent& event) { input_.keyRelease(event.key(), event.isAutoRepeat()); }

void AnnotationController::showMenu(const QPoint& globalPosition) {
  QMenu menu(window_);
  const std::initializer_list<std::pair<AnnotationAction, const char*>> items{
      {AnnotationAction::ClassUp, "Class + (+)"},           {AnnotationAction::ClassDown, "Class - (-)"},
      {AnnotationAction::NewObject, "New object (n)"},      {AnnotationAction::ObjectReady, "Object ready (r)"},
      {AnnotationAction::NextObject, "Next object (o)"},    {AnnotationAction::PreviousObject, "Previous object (O)"},
      {AnnotationAction::DeleteObject, "Delete object (x)"}};
  for (const auto& [action, text] : items) {
    const AnnotationAction chosen = action;
    menu.addAction(tr(text), this, [this, chosen] { input_.trigger(chosen); });
  }
  menu.addSeparator();
  menu.addAction(tr("Class %1").arg(document_.currentClass()))->setEnabled(false);
  menu.exec(globalPosition);
}

bool AnnotationController::press(const ImageCanvas& canvas, QPointF pixel, Qt::MouseButton button,
                                 Qt::KeyboardModifiers modifiers) {
  if (!canvas.camera()) return false;
  pressCamera_ = canvas.camera();
  return input_.mousePress(*canvas.camera(), toEigen(pixel), button, modifiers);
}

bool AnnotationController::move(const ImageCanvas& canvas, QPointF pixel, Qt::MouseButtons buttons) {
  return canvas.camera() && input_.mouseMove(*canvas.camera(), toEigen(pixel), buttons);
}

bool AnnotationController::release(const ImageCanvas& canvas, QPointF pixel, Qt::MouseButton button) {
  return canvas.camera() && input_.mouseRelease(*canvas.camera(), toEigen(pixel), button);
}

void AnnotationController::paint(const ImageCanvas& canvas, QPainter& painter) {
  if (!canvas.camera()) return;
  paintBoxes(painter, *canvas.camera(), document_);
  paintGizmo(painter, *canvas.camera(), input_.gizmo());
}

void AnnotationController::repaintViews() {
  docks_.rgb->update();
  docks_.model->canvas()->update();
}

void AnnotationController::setViewCursors(Qt::CursorShape shape) {
  docks_.rgb->setCursor(shape);
  docks_.model->canvas()->setCursor(shape);
}

}  // namespace hf::ui
