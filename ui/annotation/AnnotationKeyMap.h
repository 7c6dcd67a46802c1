#pragma once
// The keys and mouse of the thesis's annotation tool (Appendix A, "GUI Annotation Tool"),
// as data: annotationKeyBindings() and annotationMouseBindings() list them with the
// sentence of the appendix each one comes from, and the lookups below dispatch on them.
//
// Rotation directions (the appendix names the key pairs, not their directions): the
// keys a, s, Shift-a and Shift-s turn the box by +kRotationStepDegrees about its axis
// (right-hand rule: counterclockwise looking from +axis at the box), w, d, Shift-w and
// Shift-d by -kRotationStepDegrees. So w/s are the x pair and a/d the y pair, Shift-w and
// Shift-a are the appendix's z pair, and Shift-s / Shift-d repeat that pair on the other
// fingers (Shift-a = Shift-s = +z, Shift-w = Shift-d = -z: seen from above, Shift-a turns
// the box left). Arrow keys turn the model view's viewpoint.

#include <Qt>
#include <optional>
#include <vector>

namespace hf::ui {

/// Degrees one rotation key press turns the selected box.
inline constexpr float kRotationStepDegrees = 2.0f;
/// Metres the box moves per pixel of a left drag (x, y: in its base plane, z: vertical).
inline constexpr float kTranslateMetresPerPixel = 0.002f;
/// Metres an edge grows per pixel of a middle drag.
inline constexpr float kScaleMetresPerPixel = 0.002f;
/// Degrees the model view's viewpoint turns per arrow key press.
inline constexpr float kViewRotationStepDegrees = 5.0f;

enum class AnnotationAction {
  ClassUp,         ///< +
  ClassDown,       ///< -
  NewObject,       ///< the next click on the model render places a box
  ObjectReady,     ///< r
  NextObject,      ///< o
  PreviousObject,  ///< O
  DeleteObject,    ///< x
  RotateXPlus, RotateXMinus,  ///< s, w
  RotateYPlus, RotateYMinus,  ///< a, d
  RotateZPlus, RotateZMinus,  ///< Shift-a / Shift-s, Shift-w / Shift-d
  ViewLeft, ViewRight, ViewUp, ViewDown,  ///< arrow keys: the model view's viewpoint
};

/// One key of the tool: Qt key, the modifiers it needs (Shift only for letters whose
/// shifted form is meant), the action and the appendix's words for it.
struct KeyBinding {
  int key;
  Qt::KeyboardModifiers modifiers;
  AnnotationAction action;
  const char* appendix;
};

/// What a mouse drag does to the selected box (or, PlaceObject, what a click does).
enum class MouseMode { None, TranslateXY, TranslateZ, ScaleXY, ScaleZ, PlaceObject };

struct MouseBinding {
  Qt::MouseButton button;
  Qt::KeyboardModifiers modifiers;
  MouseMode mode;
  const char* appendix;
};

/// Every key of Appendix A and the few added above (Shift-s, Shift-d, the arrow keys).
const std::vector<KeyBinding>& annotationKeyBindings();
/// Left drag: x & y, Ctrl-left: z, middle: scale x & y, Ctrl-middle: scale z.
const std::vector<MouseBinding>& annotationMouseBindings();

/// The action of a key press (keypad and Shift-for-'+'/'O' handled); nullopt for any
/// other key and for keys with Ctrl, Alt or Meta (left to the window's shortcuts).
std::optional<AnnotationAction> actionForKey(int key, Qt::KeyboardModifiers modifiers);
/// The drag mode of a button press with these modifiers (None for other buttons).
MouseMode mouseModeFor(Qt::MouseButton button, Qt::KeyboardModifiers modifiers);
/// The cursor shown while a mode is active (crosshair for placing, as in the appendix).
Qt::CursorShape cursorFor(MouseMode mode);
/// For a rotation action: the object axis (0 x, 1 y, 2 z) and the signed step (degrees).
std::optional<std::pair<int, float>> rotationOf(AnnotationAction action);

}  // namespace hf::ui
