#include "ui/annotation/AnnotationKeyMap.h"

namespace hf::ui {

namespace {
using A = AnnotationAction;
constexpr Qt::KeyboardModifiers kNone = Qt::NoModifier;
constexpr Qt::KeyboardModifiers kShift = Qt::ShiftModifier;
constexpr const char* kClassSentence =
    "the class type (denoted by an integer) can be incremented and decremented (or by using the + and - keys)";
constexpr const char* kRotateSentence =
    "Rotating an object is performed with the w,a,s,d keys; a,d for the y-axis, w,s for the x-axis, and "
    "Shift-w,Shift-a for the z-axis.";
constexpr const char* kCycleSentence =
    "the o and O keys allow users to cycle through object bounding boxes and edit them, or delete them with the x key";
}  // namespace

const std::vector<KeyBinding>& annotationKeyBindings() {
  static const std::vector<KeyBinding> bindings = {
      {Qt::Key_Plus, kNone, A::ClassUp, kClassSentence},
      {Qt::Key_Minus, kNone, A::ClassDown, kClassSentence},
      {Qt::Key_N, kNone, A::NewObject,
       "Selecting a new object will produce a cross-hair cursor which allows a bounding box to be specified by "
       "clicking a point located on the 'Model Render' sub-window. (Appendix A gives the menu entry only; n is "
       "this tool's key for it.)"},
      {Qt::Key_R, kNone, A::ObjectReady, "specifying the object as 'ready' either by pressing r"},
      {Qt::Key_O, kNone, A::NextObject, kCycleSentence},
      {Qt::Key_O, kShift, A::PreviousObject, kCycleSentence},
      {Qt::Key_X, kNone, A::DeleteObject, kCycleSentence},
      {Qt::Key_W, kNone, A::RotateXMinus, kRotateSentence},
      {Qt::Key_S, kNone, A::RotateXPlus, kRotateSentence},
      {Qt::Key_A, kNone, A::RotateYPlus, kRotateSentence},
      {Qt::Key_D, kNone, A::RotateYMinus, kRotateSentence},
      {Qt::Key_W, kShift, A::RotateZMinus, kRotateSentence},
      {Qt::Key_A, kShift, A::RotateZPlus, kRotateSentence},
      {Qt::Key_S, kShift, A::RotateZPlus, "(added: Shift-s mirrors Shift-w, as s mirrors w)"},
      {Qt::Key_D, kShift, A::RotateZMinus, "(added: Shift-d mirrors Shift-a, as d mirrors a)"},
      {Qt::Key_Left, kNone, A::ViewLeft, "Arrow keys allow a user to rotate the viewpoint in the Model Render."},
      {Qt::Key_Right, kNone, A::ViewRight, "Arrow keys allow a user to rotate the viewpoint in the Model Render."},
      {Qt::Key_Up, kNone, A::ViewUp, "Arrow keys allow a user to rotate the viewpoint in the Model Render."},
      {Qt::Key_Down, kNone, A::ViewDown, "Arrow keys allow a user to rotate the viewpoint in the Model Render."},
  };
  return bindings;
}

const std::vector<MouseBinding>& annotationMouseBindings() {
  static const std::vector<MouseBinding> bindings = {
      {Qt::LeftButton, kNone, MouseMode::TranslateXY, "Left click drag translates the bounding box in the x & y-axis"},
      {Qt::LeftButton, Qt::ControlModifier, MouseMode::TranslateZ, "Ctrl-left click drag translates along the z-axis"},
      {Qt::MiddleButton, kNone, MouseMode::ScaleXY,
       "Middle click, and Ctrl-middle click operates in the same way, but for scale"},
      {Qt::MiddleButton, Qt::ControlModifier, MouseMode::ScaleZ,
       "Middle click, and Ctrl-middle click operates in the same way, but for scale"},
  };
  return bindings;
}

std::optional<AnnotationAction> actionForKey(int key, Qt::KeyboardModifiers modifiers) {
  modifiers &= ~Qt::KeypadModifier;
  if (modifiers & (Qt::ControlModifier | Qt::AltModifier | Qt::MetaModifier)) return std::nullopt;
  // '+' needs Shift on most layouts; the key itself says what was meant.
  if (key == Qt::Key_Plus || key == Qt::Key_Minus) modifiers &= ~Qt::ShiftModifier;
  // Arrow keys turn the view whatever Shift says.
  if (key == Qt::Key_Left || key == Qt::Key_Right || key == Qt::Key_Up || key == Qt::Key_Down)
    modifiers &= ~Qt::ShiftModifier;
  for (const KeyBinding& binding : annotationKeyBindings())
    if (binding.key == key && binding.modifiers == modifiers) return binding.action;
  return std::nullopt;
}

MouseMode mouseModeFor(Qt::MouseButton button, Qt::KeyboardModifiers modifiers) {
  const bool control = modifiers & Qt::ControlModifier;
  for (const MouseBinding& binding : annotationMouseBindings())
    if (binding.button == button && bool(binding.modifiers & Qt::ControlModifier) == control) return binding.mode;
  return MouseMode::None;
}

Qt::CursorShape cursorFor(MouseMode mode) {
  switch (mode) {
    case MouseMode::None: return Qt::ArrowCursor;
    case MouseMode::TranslateXY: return Qt::SizeAllCursor;
    case MouseMode::TranslateZ: return Qt::SizeVerCursor;
    case MouseMode::ScaleXY: return Qt::SizeFDiagCursor;
    case MouseMode::ScaleZ: return Qt::SplitVCursor;
    case MouseMode::PlaceObject: return Qt::CrossCursor;
  }
  return Qt::ArrowCursor;
}

std::optional<std::pair<int, float>> rotationOf(AnnotationAction action) {
  switch (action) {
    case A::RotateXPlus: return std::pair{0, kRotationStepDegrees};
    case A::RotateXMinus: return std::pair{0, -kRotationStepDegrees};
    case A::RotateYPlus: return std::pair{1, kRotationStepDegrees};
    case A::RotateYMinus: return std::pair{1, -kRotationStepDegrees};
    case A::RotateZPlus: return std::pair{2, kRotationStepDegrees};
    case A::RotateZMinus: return std::pair{2, -kRotationStepDegrees};
    default: return std::nullopt;
  }
}

}  // namespace hf::ui
