#pragma once
// BoxGizmo: the handles on the selected box, as geometry and picking, free of Qt
// widgets so the model view and the RGB view share it (each with its own camera).
//   translate arrows  from the centres of the +x, +y, +z faces outwards
//   rotation rings    around the centre, one in the plane normal to each axis
//   face handles      at the six face centres; dragging one resizes along its axis with
//                     the opposite face fixed
// Handle sizes are in pixels (the same size on screen at any distance). Drags:
//   translate: the box moves by the change of the closest point on the axis to the
//              mouse ray;
//   rotate:    by the angle the mouse sweeps around the ring's projected centre (sign
//              from whether the axis faces the camera);
//   resize:    the face moves by the change of the closest point on its normal line.

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "ui/annotation/BoxGeometry.h"
#include "ui/annotation/PinholeCamera.h"

namespace hf::ui {

enum class HandleKind { None, Translate, Rotate, Resize };

/// One handle: kind, object axis (0 x, 1 y, 2 z) and, for Resize, the face side (+1/-1).
struct GizmoHandle {
  HandleKind kind = HandleKind::None;
  int axis = 0;
  int side = +1;

  bool valid() const { return kind != HandleKind::None; }
  friend bool operator==(const GizmoHandle&, const GizmoHandle&) = default;
};

/// Every handle of a gizmo (3 arrows, 3 rings, 6 faces).
std::vector<GizmoHandle> allGizmoHandles();

struct GizmoStyle {
  float arrowPixels = 80.0f;    ///< arrow length on screen
  float ringPixels = 60.0f;     ///< ring radius on screen
  float pickPixels = 8.0f;      ///< how near the mouse must be to an arrow or ring
  float facePickPixels = 10.0f; ///< ... to a face handle
  int ringSegments = 48;        ///< polyline segments of a drawn ring
};

/// A handle's projected shape: a polyline (arrow: 2 points; ring: closed loop; face: 1).
struct ProjectedHandle {
  GizmoHandle handle;
  std::vector<Eigen::Vector2f> points;
  bool closed = false;
};

class BoxGizmo {
 public:
  explicit BoxGizmo(GizmoStyle style = {}) : style_(style) {}

  const GizmoStyle& style() const { return style_; }
  /// The box the handles sit on (nullopt: no gizmo).
  void setShape(const std::optional<BoxShape>& shape) { shape_ = shape; }
  const std::optional<BoxShape>& shape() const { return shape_; }

  /// World metres that `pixels` span at the box centre's depth in this camera.
  float worldLength(const PinholeCamera& camera, float pixels) const;
  /// A handle as a world polyline (arrow: base, tip; ring: loop; face: its centre).
  std::vector<Eigen::Vector3f> handlePolyline(const PinholeCamera& camera, const GizmoHandle& handle) const;
  /// Every handle projected (parts behind the camera left out).
  std::vector<ProjectedHandle> project(const PinholeCamera& camera) const;
  /// A pixel that lies on the handle (arrow: 3/4 along; ring: 45 degrees into its plane;
  /// face: its centre); nullopt when behind the camera.
  std::optional<Eigen::Vector2f> anchorPixel(const PinholeCamera& camera, const GizmoHandle& handle) const;
  /// The handle under `pixel`: the nearest within the pick distance, face handles
  /// first on a tie; kind None when none.
  GizmoHandle hitTest(const PinholeCamera& camera, const Eigen::Vector2f& pixel) const;

  /// The highlighted handle (hover or drag), for drawing.
  void setHover(const GizmoHandle& handle) { hover_ = handle; }
  const GizmoHandle& hover() const { return hover_; }

  /// Starts dragging `handle` at `pixel`; false (no drag) when there is no box or the
  /// handle cannot be dragged from this viewpoint (an axis pointing at the camera).
  bool beginDrag(const PinholeCamera& camera, const GizmoHandle& handle, const Eigen::Vector2f& pixel);
  /// The box shape for the mouse at `pixel`; nullopt when not dragging (or a degenerate
  /// ray). A ring drag follows the mouse round and round (the angle is unwrapped).
  std::optional<BoxShape> dragTo(const Eigen::Vector2f& pixel);
  bool dragging() const { return drag_.has_value(); }
  const GizmoHandle& dragHandle() const;
  void endDrag() { drag_.reset(); }

 private:
  struct Drag {
    PinholeCamera camera;
    GizmoHandle handle;
    BoxShape start;
    float startParameter = 0.0f;  // translate / resize: line parameter at the press
    float lastAngle = 0.0f;       // rotate: screen angle at the last move
    float swept = 0.0f;           // rotate: unwrapped screen angle swept since the press
    Eigen::Vector2f pivot = Eigen::Vector2f::Zero();  // rotate: the ring's projected centre
    float rotationSign = 1.0f;
  };

  GizmoStyle style_;
  std::optional<BoxShape> shape_;
  GizmoHandle hover_;
  std::optional<Drag> drag_;
};

}  // namespace hf::ui
