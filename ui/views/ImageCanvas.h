#pragma once
// ImageCanvas: a widget that paints one image scaled to fit (aspect kept, centred) and
// maps between widget and image pixels, so views can draw overlays in image pixels and
// report the pixel under the mouse. Painted with QPainter only: it works on every Qt
// platform, the offscreen one included (which has no OpenGL).

#include <QImage>
#include <QPointF>
#include <QString>
#include <QTransform>
#include <QWidget>
#include <optional>

#include "ui/annotation/PinholeCamera.h"

namespace hf::ui {

class CanvasTool;

class ImageCanvas : public QWidget {
  Q_OBJECT

 public:
  explicit ImageCanvas(QWidget* parent = nullptr);

  /// Shows `image` (an empty one shows the placeholder text).
  void setImage(const QImage& image);
  const QImage& image() const { return image_; }
  /// Text shown while there is no image.
  void setPlaceholder(const QString& text);
  /// The camera the image was seen with (pixels of the image), when it has one.
  void setCamera(const std::optional<PinholeCamera>& camera) { camera_ = camera; }
  const std::optional<PinholeCamera>& camera() const { return camera_; }
  /// Hands mouse presses, drags and overlay painting to `tool` (nullptr: none); not owned.
  void setTool(CanvasTool* tool);
  CanvasTool* tool() const { return tool_; }
  /// Maps image pixels (pixel centres at integers) to widget coordinates.
  QTransform imageToWidget() const;
  /// The image pixel under widget point `p`, nullopt outside the image.
  std::optional<QPointF> widgetToImage(const QPointF& p) const;
  QSize sizeHint() const override { return {320, 240}; }

 signals:
  /// The pixel under the mouse (image pixels), nullopt when it left the image.
  void hovered(std::optional<QPointF> pixel);
  /// A right click (context menu) at this screen position.
  void contextMenuRequested(QPoint globalPosition);
  /// A left click on the image (image pixels) with its modifiers, when no tool took it.
  void clicked(QPointF pixel, Qt::KeyboardModifiers modifiers);

 protected:
  void paintEvent(QPaintEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void leaveEvent(QEvent* event) override;
  void contextMenuEvent(QContextMenuEvent* event) override;
  /// Draws on top of the image; the painter's transform maps image pixels.
  virtual void paintOverlay(QPainter& painter);

 private:
  QImage image_;
  QString placeholder_;
  std::optional<PinholeCamera> camera_;
  CanvasTool* tool_ = nullptr;
  bool toolDragging_ = false;  // the tool took the press: moves and the release go to it
};

}  // namespace hf::ui
