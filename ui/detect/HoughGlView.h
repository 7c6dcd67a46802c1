#pragma once
// The Hough-space view in 3D (OpenGL): the frame's cells above a threshold
// (Detector::houghCellsAbove, compacted on the device) as point sprites coloured by
// their mass, and the detections' centres as larger sprites in their class colours, in
// the camera frame; drag to orbit about the middle of the grid, wheel to zoom. The
// shaders are shaders/hough_cells.{vert,frag} (qrc). GL resources are released when the
// context goes (undocking a widget recreates its context) and made again in the new one.
// Only made where OpenGL exists (ModelGlView::glAvailable()); HoughProjectionView is the
// QPainter view for everywhere else.

#include <QOpenGLBuffer>
#include <QOpenGLFunctions>
#include <QOpenGLShaderProgram>
#include <QOpenGLVertexArrayObject>
#include <QOpenGLWidget>
#include <glm/mat4x4.hpp>
#include <memory>
#include <vector>

#include "ui/detect/DetectionTypes.h"

namespace hf::ui {

/// One point sprite: camera-frame position (metres), RGBA colour, size (pixels at 1 m).
struct HoughSprite {
  float x, y, z;
  float r, g, b, a;
  float size;
};

/// The sprites of a frame: its cells (heat colour by mass relative to the heaviest) and
/// then one per detection (class colour, larger). Pure, so tests can check it.
std::vector<HoughSprite> houghSprites(const std::vector<detect::HoughCell>& cells,
                                      const std::vector<detect::Detection>& detections);

class HoughGlView : public QOpenGLWidget, protected QOpenGLFunctions {
  Q_OBJECT

 public:
  explicit HoughGlView(QWidget* parent = nullptr);
  ~HoughGlView() override;

  /// Camera-frame points (metres) to clip space for the current orbit and widget size.
  glm::mat4 viewProjection() const;
  glm::mat4 viewMatrix() const;
  /// The widget pixel (device-independent, origin top left) where a camera-frame point is drawn.
  QPointF toWidget(const Eigen::Vector3f& point) const;
  /// Sprites uploaded for the last frame (cells and detection markers).
  std::size_t spriteCount() const { return sprites_.size(); }
  std::size_t cellCount() const { return cellCount_; }
  /// Orbit angles (radians) about the grid's middle; 0, 0 looks along the camera's z.
  void setOrbit(float yaw, float pitch);
  QSize sizeHint() const override { return {480, 360}; }

 public slots:
  void showFrame(const hf::ui::DetectionFramePtr& frame);
  void clear();

 signals:
  /// A frame was drawn (paintGL finished with it); for tests and screenshots.
  void frameDrawn();

 protected:
  void initializeGL() override;
  void paintGL() override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void wheelEvent(QWheelEvent* event) override;

 private:
  void releaseGl();

  std::vector<HoughSprite> sprites_;
  std::size_t cellCount_ = 0;
  bool dirty_ = false;
  float zNear_ = 0.5f, zFar_ = 5.0f;  // the grid's depth range, metres
  float yaw_ = 0.0f, pitch_ = 0.0f, distance_ = 3.5f;
  QPointF lastMouse_;
  std::unique_ptr<QOpenGLShaderProgram> program_;
  QOpenGLBuffer buffer_{QOpenGLBuffer::VertexBuffer};
  QOpenGLVertexArrayObject vao_;
  bool glReady_ = false;
};

}  // namespace hf::ui
