#include "ui/views/ModelGlView.h"

#include <QGuiApplication>
#include <QKeyEvent>
#include <QMouseEvent>
#include <QOffscreenSurface>
#include <QOpenGLContext>
#include <QOpenGLShaderProgram>
#include <QWheelEvent>
#include <cmath>
#include <glm/gtc/type_ptr.hpp>

#include "ui/annotation/AnnotationKeyMap.h"
#include "ui/annotation/BoxGizmo.h"
#include "ui/views/BoxProjection.h"
#include "ui/views/GlProjection.h"
#include "ui/views/ImageConversion.h"

namespace hf::ui {

namespace {

constexpr float kNear = 0.02f, kFar = 200.0f;  // metres: the clip range of the overlay lines
constexpr float kOrbitRadiansPerPixel = 0.01f;   // as ModelCanvas
constexpr float kZoomPerWheelStep = 0.85f;
constexpr float kPi = 3.14159265358979f;
constexpr float kPivotPixels = 5.0f;       // half the pivot cross, on screen
constexpr float kFaceHandlePixels = 4.0f;  // half a face handle's cross, on screen

const QColor kBackground(24, 24, 24);
const QColor kAxisColours[3] = {QColor(230, 60, 60), QColor(60, 200, 60), QColor(70, 110, 240)};

void addSegment(std::vector<float>& out, const Eigen::Vector3f& a, const Eigen::Vector3f& b) {
  out.insert(out.end(), {a.x(), a.y(), a.z(), b.x(), b.y(), b.z()});
}

// World metres that `pixels` span at world point `p`'s depth in the render's camera.
float worldPerPixels(const Pose& worldFromCamera, const Intrinsics& k, const Eigen::Vector3f& p, float pixels) {
  const float z = (worldFromCamera.inverse() * p).z();
  return z > 0 ? pixels * z / k.fx : 0.0f;
}

}  // namespace

ModelGlView::ModelGlView(QWidget* parent) : QOpenGLWidget(parent) {
  setFocusPolicy(Qt::StrongFocus);
  setMinimumSize(80, 60);
  setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Expanding);
}

ModelGlView::~ModelGlView() {
  // The context may still be alive (no undock happened): release while it is current,
  // and not again from its aboutToBeDestroyed, which QOpenGLWidget's destructor emits
  // when this object's members are gone.
  if (context()) {
    disconnect(context(), &QOpenGLContext::aboutToBeDestroyed, this, &ModelGlView::onContextDestroyed);
    makeCurrent();
    releaseGl();
    doneCurrent();
  }
}

bool ModelGlView::glAvailable() {
  static const bool available = [] {
    const QString platform = QGuiApplication::platformName();
    // Qt 6.4's offscreen platform has no OpenGL (and QOpenGLWidget crashes there).
    if (platform == QLatin1String("offscreen") || platform == QLatin1String("minimal") || platform.isEmpty())
      return false;
    QOpenGLContext context;
    if (!context.create()) return false;
    QOffscreenSurface surface;
    surface.setFormat(context.format());
    surface.create();
    if (!surface.isValid() || !context.makeCurrent(&surface)) return false;
    context.doneCurrent();
    return true;
  }();
  return available;
}

void ModelGlView::showRender(const QImage& shaded, const Pose& worldFromCamera, const Intrinsics& intrinsics) {
  image_ = shaded.convertToFormat(QImage::Format_RGBA8888);
  imageDirty_ = true;
  pose_ = worldFromCamera;
  intrinsics_ = intrinsics;
  update();
}

void ModelGlView::setBoxes(const std::vector<annotate::WorldBox>& boxes, int selectedId) {
  boxes_ = boxes;
  selectedId_ = selectedId;
  update();
}

void ModelGlView::setPivot(const Eigen::Vector3f& pivot) {
  pivot_ = pivot;
  update();
}

QTransform ModelGlView::imageToWidget() const {
  if (image_.isNull()) return {};
  const QRect r = letterbox(image_.size(), size());
  const double sx = double(r.width()) / image_.width(), sy = double(r.height()) / image_.height();
  // Pixel centres sit at integers: pixel (0, 0) covers [-0.5, 0.5]^2.
  return QTransform(sx, 0, 0, sy, r.left() + 0.5 * sx, r.top() + 0.5 * sy);
}

std::optional<QPointF> ModelGlView::widgetToImage(const QPointF& p) const {
  if (image_.isNull()) return std::nullopt;
  const QPointF q = imageToWidget().inverted().map(p);
  if (q.x() < -0.5 || q.y() < -0.5 || q.x() >= image_.width() - 0.5 || q.y() >= image_.height() - 0.5)
    return std::nullopt;
  return q;
}

void ModelGlView::initializeGL() {
  initializeOpenGLFunctions();
  // Undocking or re-parenting destroys the context: free what lives in it first, and
  // initializeGL() builds it again in the new one.
  connect(context(), &QOpenGLContext::aboutToBeDestroyed, this, &ModelGlView::onContextDestroyed,
          Qt::UniqueConnection);
  glVersion_ = QString::fromLatin1(reinterpret_cast<const char*>(glGetString(GL_VERSION)));

  imageProgram_ = std::make_unique<QOpenGLShaderProgram>();
  lineProgram_ = std::make_unique<QOpenGLShaderProgram>();
  ready_ = imageProgram_->addShaderFromSourceFile(QOpenGLShader::Vertex, QStringLiteral(":/houghfusion/shaders/model_image.vert")) &&
           imageProgram_->addShaderFromSourceFile(QOpenGLShader::Fragment, QStringLiteral(":/houghfusion/shaders/model_image.frag")) &&
           imageProgram_->link() &&
           lineProgram_->addShaderFromSourceFile(QOpenGLShader::Vertex, QStringLiteral(":/houghfusion/shaders/model_lines.vert")) &&
           lineProgram_->addShaderFromSourceFile(QOpenGLShader::Fragment, QStringLiteral(":/houghfusion/shaders/model_lines.frag")) &&
           lineProgram_->link();
  if (!ready_) {
    qWarning("model view: the GL shaders did not build: %s%s", qPrintable(imageProgram_->log()),
             qPrintable(lineProgram_->log()));
    return;
  }
  vao_.create();
  const float quad[] = {-1, -1, 1, -1, -1, 1, 1, 1};  // a triangle strip over the viewport
  quad_.create();
  quad_.bind();
  quad_.allocate(quad, sizeof(quad));
  quad_.release();
  lines_.create();
  lines_.setUsagePattern(QOpenGLBuffer::DynamicDraw);
  glGenTextures(1, &texture_);
  glBindTexture(GL_TEXTURE_2D, texture_);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  imageDirty_ = true;  // a new context has no copy of the image yet
}

void ModelGlView::onContextDestroyed() {
  makeCurrent();
  releaseGl();
  doneCurrent();
}

void ModelGlView::releaseGl() {
  if (texture_ != 0) glDeleteTextures(1, &texture_);
  texture_ = 0;
  quad_.destroy();
  lines_.destroy();
  vao_.destroy();
  imageProgram_.reset();
  lineProgram_.reset();
  ready_ = false;
}

void ModelGlView::resizeGL(int, int) {}

std::vector<ModelGlView::LineBatch> ModelGlView::lineBatches() const {
  std::vector<LineBatch> batches;
  const PinholeCamera camera{intrinsics_, pose_};
  for (const annotate::WorldBox& box : boxes_) {
    LineBatch batch;
    batch.colour = objectColour(box.id);
    batch.width = box.id == selectedId_ ? 3.0f : 2.0f;
    const auto corners = boxCorners(box);
    for (const auto& edge : boxEdges()) addSegment(batch.points, corners[edge[0]], corners[edge[1]]);
    batches.push_back(std::move(batch));
    if (box.id != selectedId_) continue;
    // The selected box's gizmo: arrows and rings in the axis colours, face handles as crosses.
    BoxGizmo gizmo;
    gizmo.setShape(BoxShape::of(box));
    for (const GizmoHandle& handle : allGizmoHandles()) {
      const std::vector<Eigen::Vector3f> line = gizmo.handlePolyline(camera, handle);
      LineBatch part;
      part.colour = kAxisColours[handle.axis];
      part.width = 2.0f;
      if (line.size() == 1) {
        const float r = worldPerPixels(pose_, intrinsics_, line[0], kFaceHandlePixels);
        for (int axis = 0; axis < 2; ++axis) {  // along the render camera's x and y
          const Eigen::Vector3f d = pose_.linear().col(axis) * r;
          addSegment(part.points, line[0] - d, line[0] + d);
        }
      } else {
        for (std::size_t i = 0; i + 1 < line.size(); ++i) addSegment(part.points, line[i], line[i + 1]);
        if (handle.kind == HandleKind::Rotate && line.size() > 2) addSegment(part.points, line.back(), line.front());
      }
      if (!part.points.empty()) batches.push_back(std::move(part));
    }
  }
  if (pivot_) {
    LineBatch cross;
    cross.colour = QColor(255, 255, 255, 200);
    const float r = worldPerPixels(pose_, intrinsics_, *pivot_, kPivotPixels);
    if (r > 0) {
      // Along the render camera's x and y: an upright cross on screen.
      addSegment(cross.points, *pivot_ - pose_.linear().col(0) * r, *pivot_ + pose_.linear().col(0) * r);
      addSegment(cross.points, *pivot_ - pose_.linear().col(1) * r, *pivot_ + pose_.linear().col(1) * r);
      batches.push_back(std::move(cross));
    }
  }
  return batches;
}

void ModelGlView::drawLines(const LineBatch& batch) {
  lines_.bind();
  lines_.allocate(batch.points.data(), int(batch.points.size() * sizeof(float)));
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 3 * sizeof(float), nullptr);
  lineProgram_->setUniformValue("lineColour", batch.colour);
  glLineWidth(batch.width);
  glDrawArrays(GL_LINES, 0, GLsizei(batch.points.size() / 3));
  glDisableVertexAttribArray(0);
  lines_.release();
}

void ModelGlView::paintGL() {
  glClearColor(kBackground.redF(), kBackground.greenF(), kBackground.blueF(), 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  if (!ready_ || image_.isNull()) return;
  if (imageDirty_) {
    glBindTexture(GL_TEXTURE_2D, texture_);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);  // RGBA8888 rows are whole words
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, image_.width(), image_.height(), 0, GL_RGBA, GL_UNSIGNED_BYTE,
                 image_.constBits());
    imageDirty_ = false;
  }
  // The image's letterboxed rectangle in device pixels; GL counts rows from the bottom.
  const qreal ratio = devicePixelRatioF();
  const QRect r = letterbox(image_.size(), size() * ratio);
  const int deviceHeight = int(std::lround(height() * ratio));
  const QRect viewport(r.left(), deviceHeight - r.top() - r.height(), r.width(), r.height());
  glViewport(viewport.x(), viewport.y(), viewport.width(), viewport.height());
  glDisable(GL_DEPTH_TEST);  // overlays are drawn over the image, as in the QPainter path

  QOpenGLVertexArrayObject::Binder bindVao(&vao_);
  imageProgram_->bind();
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, texture_);
  imageProgram_->setUniformValue("image", 0);
  quad_.bind();
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 2 * sizeof(float), nullptr);
  glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
  glDisableVertexAttribArray(0);
  quad_.release();
  imageProgram_->release();

  if (intrinsics_.width <= 0 || intrinsics_.height <= 0) return;
  const glm::mat4 clip = worldToClip(pose_, intrinsics_, kNear, kFar);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  lineProgram_->bind();
  glUniformMatrix4fv(lineProgram_->uniformLocation("worldToClip"), 1, GL_FALSE, glm::value_ptr(clip));
  for (const LineBatch& batch : lineBatches()) drawLines(batch);
  lineProgram_->release();
  glDisable(GL_BLEND);
}

void ModelGlView::mousePressEvent(QMouseEvent* event) {
  if (event->button() != Qt::RightButton) return QOpenGLWidget::mousePressEvent(event);
  dragFrom_ = event->position();
  panning_ = event->modifiers() & Qt::ShiftModifier;
  setCursor(panning_ ? Qt::ClosedHandCursor : Qt::SizeAllCursor);
}

void ModelGlView::mouseMoveEvent(QMouseEvent* event) {
  if (!dragFrom_ || !(event->buttons() & Qt::RightButton)) return QOpenGLWidget::mouseMoveEvent(event);
  const QPointF delta = event->position() - *dragFrom_;
  dragFrom_ = event->position();
  if (panning_) {
    const double scale = imageToWidget().m11();
    if (scale > 0) emit panBy(float(delta.x() / scale), float(delta.y() / scale));
  } else {
    emit orbitBy(-float(delta.x()) * kOrbitRadiansPerPixel, -float(delta.y()) * kOrbitRadiansPerPixel);
  }
}

void ModelGlView::mouseReleaseEvent(QMouseEvent* event) {
  if (event->button() == Qt::RightButton && dragFrom_) {
    dragFrom_.reset();
    unsetCursor();
    return;
  }
  QOpenGLWidget::mouseReleaseEvent(event);
}

void ModelGlView::mouseDoubleClickEvent(QMouseEvent* event) {
  if (const auto pixel = widgetToImage(event->position())) emit pickAt(*pixel);
}

void ModelGlView::wheelEvent(QWheelEvent* event) {
  const float steps = float(event->angleDelta().y()) / 120.0f;
  if (steps != 0.0f) emit zoomBy(std::pow(kZoomPerWheelStep, steps));
}

void ModelGlView::keyPressEvent(QKeyEvent* event) {
  const float step = kViewRotationStepDegrees * kPi / 180.0f;  // Appendix A's arrow keys
  switch (event->key()) {
    case Qt::Key_Left: emit orbitBy(step, 0); return;
    case Qt::Key_Right: emit orbitBy(-step, 0); return;
    case Qt::Key_Up: emit orbitBy(0, step); return;
    case Qt::Key_Down: emit orbitBy(0, -step); return;
    default: QOpenGLWidget::keyPressEvent(event);
  }
}

}  // namespace hf::ui
