#pragma once
// CanvasTool: what an image view hands its mouse and painting to when a tool is attached
// (the annotation editing: boxes, gizmo, Appendix A drags). Pixels are the image's (the
// canvas's camera), so one tool works on every view with its own camera.

#include <QPointF>
#include <Qt>

class QPainter;

namespace hf::ui {

class ImageCanvas;

class CanvasTool {
 public:
  virtual ~CanvasTool() = default;
  /// A press at image pixel `pixel`; true when the tool used it.
  virtual bool press(const ImageCanvas& canvas, QPointF pixel, Qt::MouseButton button,
                     Qt::KeyboardModifiers modifiers) = 0;
  virtual bool move(const ImageCanvas& canvas, QPointF pixel, Qt::MouseButtons buttons) = 0;
  virtual bool release(const ImageCanvas& canvas, QPointF pixel, Qt::MouseButton button) = 0;
  /// Draws over the image; the painter maps image pixels.
  virtual void paint(const ImageCanvas& canvas, QPainter& painter) = 0;
};

}  // namespace hf::ui
