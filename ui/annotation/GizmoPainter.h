#pragma once
// Drawing boxes and the gizmo with QPainter over any view, given its camera: world
// segments are clipped at the camera's near plane and projected. The painter works in
// the camera image's pixel coordinates (scale it when the widget shows the image at
// another size). Works without OpenGL (the offscreen platform).

#include <QColor>
#include <QPainter>

#include "ui/annotation/BoxDocument.h"
#include "ui/annotation/BoxGizmo.h"
#include "ui/annotation/PinholeCamera.h"

namespace hf::ui {

/// The colour of a class (the same hue for a class everywhere, as the mask view's).
QColor classColour(int classId);

/// Draws a box's 12 edges (dashed for drafts, thicker when selected) and its front
/// face marker (the +x face crossed by its diagonals).
void paintBox(QPainter& painter, const PinholeCamera& camera, const DocumentBox& box, bool selected);
/// Draws every box of the document, the selected one last.
void paintBoxes(QPainter& painter, const PinholeCamera& camera, const BoxDocument& document);
/// Draws the gizmo's handles (x red, y green, z blue; the hovered or dragged one bright).
void paintGizmo(QPainter& painter, const PinholeCamera& camera, const BoxGizmo& gizmo);

}  // namespace hf::ui
