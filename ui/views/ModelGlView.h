#pragma once
// ModelGlView: the OpenGL path of the model view (DESIGN.md, "GUI shape"). It draws the
// engine's raycast image (the shaded model from a free viewpoint, rendered on the engine
// worker) as a texture, and the boxes, the selected box's gizmo and the pivot as GL
// lines through the render's own pinhole camera (GlProjection.h, GLSL in shaders/
// through resources/houghfusion.qrc), so the lines land on the pixels the CPU
// projection gives. Mouse and keys are the model view's (ModelCanvas): right drag
// orbits, Shift + right drag pans, the wheel zooms, a double click picks the pivot,
// arrow keys orbit.
//
// Used where a GL context can be created (glAvailable()); the QPainter ModelCanvas stays
// the path of -platform offscreen, which has no OpenGL. GL resources are released when
// the context is about to be destroyed: undocking a dock recreates it (Qt's hellogl2).

#include <QImage>
#include <QOpenGLBuffer>
#include <QOpenGLFunctions>
#include <QOpenGLVertexArrayObject>
#include <QOpenGLWidget>
#include <QColor>
#include <QTransform>
#include <memory>
#include <optional>
#include <vector>

#include "hf/annotate/BoxesFile.h"
#include "hf/core/Intrinsics.h"
#include "hf/core/Pose.h"

class QOpenGLShaderProgram;

namespace hf::ui {

class ModelGlView : public QOpenGLWidget, protected QOpenGLFunctions {
  Q_OBJECT

 public:
  explicit ModelGlView(QWidget* parent = nullptr);
  ~ModelGlView() override;

  /// True when this platform can create an OpenGL context (never under offscreen or
  /// minimal, whose QOpenGLWidget is unsupported or crashes).
  static bool glAvailable();

  /// The render to show: its shaded image and the camera it was rendered with.
  void showRender(const QImage& shaded, const Pose& worldFromCamera, const Intrinsics& intrinsics);
  /// The boxes drawn over it, `selectedId` with its gizmo (0: none).
  void setBoxes(const std::vector<annotate::WorldBox>& boxes, int selectedId = 0);
  /// The orbit centre, drawn as a small cross (world, metres).
  void setPivot(const Eigen::Vector3f& pivot);

  const QImage& image() const { return image_; }
  /// Image pixels (centres at integers) to widget coordinates, as ImageCanvas maps them.
  QTransform imageToWidget() const;
  /// The image pixel under widget point `p`; nullopt outside the image.
  std::optional<QPointF> widgetToImage(const QPointF& p) const;
  /// The GL version the context reported ("" before initializeGL).
  QString glVersion() const { return glVersion_; }
  /// Whether the shaders compiled and linked (false: nothing but the clear colour is drawn).
  bool ready() const { return ready_; }
  QSize sizeHint() const override { return {320, 240}; }

 signals:
  void orbitBy(float yawRadians, float pitchRadians);
  void panBy(float dx, float dy);  ///< image pixels of the render
  void zoomBy(float factor);
  void pickAt(QPointF pixel);  ///< image pixels of the render

 protected:
  void initializeGL() override;
  void resizeGL(int width, int height) override;
  void paintGL() override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void mouseDoubleClickEvent(QMouseEvent* event) override;
  void wheelEvent(QWheelEvent* event) override;
  void keyPressEvent(QKeyEvent* event) override;

 private:
  struct LineBatch {
    std::vector<float> points;  // x y z per vertex, world metres, GL_LINES pairs
    QColor colour;
    float width = 1.0f;
  };
  void onContextDestroyed();
  void releaseGl();
  std::vector<LineBatch> lineBatches() const;
  void drawLines(const LineBatch& batch);

  QImage image_;
  bool imageDirty_ = false;
  Pose pose_ = Pose::Identity();
  Intrinsics intrinsics_;
  std::vector<annotate::WorldBox> boxes_;
  int selectedId_ = 0;
  std::optional<Eigen::Vector3f> pivot_;

  std::unique_ptr<QOpenGLShaderProgram> imageProgram_, lineProgram_;
  GLuint texture_ = 0;
  QOpenGLVertexArrayObject vao_;
  QOpenGLBuffer quad_{QOpenGLBuffer::VertexBuffer}, lines_{QOpenGLBuffer::VertexBuffer};
  QString glVersion_;
  bool ready_ = false;

  std::optional<QPointF> dragFrom_;
  bool panning_ = false;
};

}  // namespace hf::ui
