#pragma once
// BoxPanel: a side panel to type the selected box's pose, size, class and name.
//   position  x y z   metres, the box's origin (the centre of its base) in the world
//   rotation  yaw pitch roll, degrees: R = Rz(yaw) Ry(pitch) Rx(roll), the box frame's
//             intrinsic z-y'-x'' angles in the world (yaw turns about the world's z)
//   size      x y z   edge lengths, metres, > 0
// A field is applied when Return is pressed or it loses focus; a bad number is refused:
// the field turns red, its tooltip and the panel's message line say why, and the box is
// left unchanged. Every accepted field is one undo command on the document's stack.

#include <QWidget>
#include <array>
#include <optional>

#include "ui/annotation/BoxDocument.h"

class QLabel;
class QLineEdit;
class QSpinBox;

namespace hf::ui {

class BoxPanel : public QWidget {
  Q_OBJECT
 public:
  /// The fields a user types into, for tests and for focus chains.
  enum class Field { X, Y, Z, Yaw, Pitch, Roll, SizeX, SizeY, SizeZ, Name };

  explicit BoxPanel(BoxDocument* document, QWidget* parent = nullptr);

  QLineEdit* field(Field field) const;
  QSpinBox* classBox() const { return classBox_; }
  /// The message line: why the last input was refused; empty when it was accepted.
  QString message() const;

  /// Parses and validates a field's text: the value in the field's unit, or a message
  /// naming the field and the problem.
  static std::optional<double> parseField(Field field, const QString& text, QString* error);

 private:
  void refresh();
  void apply(Field field);
  void applyClass(int classId);
  void refuse(Field field, const QString& why);

  BoxDocument* document_;
  std::array<QLineEdit*, 10> fields_{};
  QSpinBox* classBox_ = nullptr;
  QLabel* message_ = nullptr;
  bool refreshing_ = false;
};

}  // namespace hf::ui
