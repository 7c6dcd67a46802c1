#include "ui/detect/HoughGlView.h"

#include <QMatrix4x4>
#include <QMouseEvent>
#include <QOpenGLContext>
#include <QWheelEvent>
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "ui/detect/DetectionView.h"
#include "ui/views/ImageConversion.h"

namespace hf::ui {

namespace {

constexpr float kCellSize = 10.0f;       // sprite pixels at one metre
constexpr float kDetectionSize = 60.0f;  // detection markers: larger
constexpr float kFieldOfViewDegrees = 45.0f;
// GL_PROGRAM_POINT_SIZE and GL_POINT_SPRITE (the latter only means something in a
// compatibility context, where gl_PointCoord needs it).
constexpr GLenum kProgramPointSize = 0x8642;
constexpr GLenum kPointSprite = 0x8861;

}  // namespace

std::vector<HoughSprite> houghSprites(const std::vector<detect::HoughCell>& cells,
                                      const std::vector<detect::Detection>& detections) {
  std::vector<HoughSprite> sprites;
  sprites.reserve(cells.size() + detections.size());
  float heaviest = 0.0f;
  for (const detect::HoughCell& cell : cells) heaviest = std::max(heaviest, cell.mass);
  for (const detect::HoughCell& cell : cells) {
    // The depth colour map from cold (light) to warm (heavy), as the 2D heat maps read.
    const float t = heaviest > 0.0f ? std::sqrt(cell.mass / heaviest) : 0.0f;
    const QColor c = depthColour(1.0f - t);
    sprites.push_back({cell.centre.x(), cell.centre.y(), cell.centre.z(), float(c.redF()), float(c.greenF()),
                       float(c.blueF()), 1.0f, kCellSize});
  }
  for (const detect::Detection& d : detections) {
    const QColor c = detectionClassColour(d.classId);
    sprites.push_back({d.centre.x(), d.centre.y(), d.centre.z(), float(c.redF()), float(c.greenF()),
                       float(c.blueF()), 1.0f, kDetectionSize});
  }
  return sprites;
}

HoughGlView::HoughGlView(QWidget* parent) : QOpenGLWidget(parent) { setMinimumSize(200, 150); }

HoughGlView::~HoughGlView() {
  // The context may still be alive (no undock happened): release while it is current.
  if (context()) {
    makeCurrent();
    releaseGl();
    doneCurrent();
  }
}

void HoughGlView::releaseGl() {
  program_.reset();
  if (buffer_.isCreated()) buffer_.destroy();
  if (vao_.isCreated()) vao_.destroy();
  glReady_ = false;
  dirty_ = true;  // the new context needs the sprites again
}

void HoughGlView::initializeGL() {
  initializeOpenGLFunctions();
  // Undocking recreates the context: release with the old one, initializeGL() runs again.
  connect(context(), &QOpenGLContext::aboutToBeDestroyed, this, [this] {
    makeCurrent();
    releaseGl();
    doneCurrent();
  });
  program_ = std::make_unique<QOpenGLShaderProgram>();
  const bool ok = program_->addShaderFromSourceFile(QOpenGLShader::Vertex, ":/houghfusion/shaders/hough_cells.vert") &&
                  program_->addShaderFromSourceFile(QOpenGLShader::Fragment, ":/houghfusion/shaders/hough_cells.frag") &&
                  program_->link();
  if (!ok) {
    qWarning("the Hough-space 3D view's shaders do not build: %s", qPrintable(program_->log()));
    program_.reset();
    return;
  }
  vao_.create();
  buffer_.create();
  buffer_.setUsagePattern(QOpenGLBuffer::DynamicDraw);
  glReady_ = true;
  dirty_ = true;
}

glm::mat4 HoughGlView::viewMatrix() const {
  // Orbit about the grid's middle; at yaw = pitch = 0 the eye sits behind the camera
  // looking along +z with the image's up (-y) up, as the camera saw the scene.
  const glm::vec3 target(0.0f, 0.0f, 0.5f * (zNear_ + zFar_));
  const glm::vec3 offset(distance_ * std::sin(yaw_) * std::cos(pitch_), -distance_ * std::sin(pitch_),
                         -distance_ * std::cos(yaw_) * std::cos(pitch_));
  return glm::lookAt(target + offset, target, glm::vec3(0.0f, -1.0f, 0.0f));
}

glm::mat4 HoughGlView::viewProjection() const {
  const float aspect = height() > 0 ? float(width()) / float(height()) : 1.0f;
  const glm::mat4 projection =
      glm::perspective(glm::radians(kFieldOfViewDegrees), aspect, 0.05f, distance_ + 2.0f * zFar_);
  return projection * viewMatrix();
}

QPointF HoughGlView::toWidget(const Eigen::Vector3f& point) const {
  const glm::vec4 clip = viewProjection() * glm::vec4(point.x(), point.y(), point.z(), 1.0f);
  const float x = clip.x / clip.w, y = clip.y / clip.w;
  return QPointF((x + 1.0f) * 0.5f * float(width()), (1.0f - y) * 0.5f * float(height()));
}

void HoughGlView::setOrbit(float yaw, float pitch) {
  yaw_ = yaw;
  pitch_ = std::clamp(pitch, -1.5f, 1.5f);
  update();
}

void HoughGlView::showFrame(const DetectionFramePtr& frame) {
  const session::DetectionSnapshot& s = frame->snapshot;
  if (s.houghAlongZ) {
    zNear_ = s.houghAlongZ->geometry.zNear;
    zFar_ = s.houghAlongZ->geometry.zFar();
    distance_ = std::max(distance_, 0.6f * (zFar_ - zNear_));
  }
  sprites_ = houghSprites(frame->cells, s.found.detections);
  cellCount_ = frame->cells.size();
  dirty_ = true;
  update();
}

void HoughGlView::clear() {
  sprites_.clear();
  cellCount_ = 0;
  dirty_ = true;
  update();
}

void HoughGlView::paintGL() {
  glClearColor(0.094f, 0.094f, 0.11f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  if (!glReady_ || !program_) return;
  glEnable(GL_DEPTH_TEST);
  glEnable(kProgramPointSize);
  glEnable(kPointSprite);
  while (glGetError() != GL_NO_ERROR) {
  }  // GL_POINT_SPRITE is no enum of a core context: forget that error
  QOpenGLVertexArrayObject::Binder bindVao(&vao_);
  buffer_.bind();
  if (dirty_) {
    buffer_.allocate(sprites_.data(), int(sprites_.size() * sizeof(HoughSprite)));
    dirty_ = false;
  }
  program_->bind();
  const glm::mat4 view = viewMatrix(), viewProjection = this->viewProjection();
  program_->setUniformValue("viewProjection", QMatrix4x4(glm::value_ptr(viewProjection)).transposed());
  program_->setUniformValue("view", QMatrix4x4(glm::value_ptr(view)).transposed());
  const int stride = int(sizeof(HoughSprite));
  program_->enableAttributeArray(0);
  program_->enableAttributeArray(1);
  program_->enableAttributeArray(2);
  program_->setAttributeBuffer(0, GL_FLOAT, int(offsetof(HoughSprite, x)), 3, stride);
  program_->setAttributeBuffer(1, GL_FLOAT, int(offsetof(HoughSprite, r)), 4, stride);
  program_->setAttributeBuffer(2, GL_FLOAT, int(offsetof(HoughSprite, size)), 1, stride);
  glDrawArrays(GL_POINTS, 0, GLsizei(sprites_.size()));
  program_->release();
  buffer_.release();
  emit frameDrawn();
}

void HoughGlView::mousePressEvent(QMouseEvent* event) { lastMouse_ = event->position(); }

void HoughGlView::mouseMoveEvent(QMouseEvent* event) {
  if (!(event->buttons() & (Qt::LeftButton | Qt::RightButton))) return;
  const QPointF delta = event->position() - lastMouse_;
  lastMouse_ = event->position();
  setOrbit(yaw_ + float(delta.x()) * 0.01f, pitch_ + float(delta.y()) * 0.01f);
}

void HoughGlView::wheelEvent(QWheelEvent* event) {
  distance_ = std::clamp(distance_ * std::pow(0.999f, float(event->angleDelta().y())), 0.3f, 20.0f);
  update();
}

}  // namespace hf::ui
