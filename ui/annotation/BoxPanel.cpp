#include "ui/annotation/BoxPanel.h"

#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QLocale>
#include <QSpinBox>
#include <cmath>

namespace hf::ui {

namespace {
using Field = BoxPanel::Field;

constexpr double kMaxCoordinate = 1000.0;  // metres: no scene of this tool is larger
constexpr double kMaxEdge = 100.0;         // metres
constexpr double kMaxAngle = 360.0;        // degrees, either sign

QString fieldName(Field field) {
  static const char* names[] = {"position x", "position y", "position z", "yaw",    "pitch",
                                "roll",       "size x",     "size y",     "size z", "name"};
  return QString::fromLatin1(names[int(field)]);
}

bool isSize(Field f) { return f == Field::SizeX || f == Field::SizeY || f == Field::SizeZ; }
bool isAngle(Field f) { return f == Field::Yaw || f == Field::Pitch || f == Field::Roll; }

QString format(double value) { return QLocale::c().toString(value, 'f', 4); }

// The numbers the fields show for a box, in Field order.
std::array<double, 9> fieldValues(const annotate::WorldBox& box) {
  const Eigen::Vector3f t = box.worldFromObject.translation();
  const Eigen::Vector3f angles = yawPitchRollDegrees(box.worldFromObject.linear());
  return {t.x(), t.y(), t.z(), angles.x(), angles.y(), angles.z(), box.size.x(), box.size.y(), box.size.z()};
}
}  // namespace

std::optional<double> BoxPanel::parseField(Field field, const QString& text, QString* error) {
  auto fail = [&](const QString& why) -> std::optional<double> {
    if (error) *error = fieldName(field) + ": " + why;
    return std::nullopt;
  };
  bool ok = false;
  // Numbers are typed the same in every locale: a point for decimals.
  const double value = QLocale::c().toDouble(text.trimmed(), &ok);
  const QString got = QStringLiteral(" (got \"%1\")").arg(text);
  if (!ok || !std::isfinite(value)) {
    return fail(isAngle(field) ? "must be a number of degrees" + got : "must be a number of metres" + got);
  }
  if (isSize(field) && !(value > 0.0 && value <= kMaxEdge))
    return fail(QStringLiteral("must be > 0 and at most %1 m").arg(kMaxEdge) + got);
  if (isAngle(field) && std::abs(value) > kMaxAngle)
    return fail(QStringLiteral("must be within -%1..%1 degrees").arg(kMaxAngle) + got);
  if (!isSize(field) && !isAngle(field) && std::abs(value) > kMaxCoordinate)
    return fail(QStringLiteral("must be within -%1..%1 m").arg(kMaxCoordinate) + got);
  if (error) error->clear();
  return value;
}

BoxPanel::BoxPanel(BoxDocument* document, QWidget* parent) : QWidget(parent), document_(document) {
  auto* form = new QFormLayout(this);
  auto row = [&](const QString& label, Field a, Field b, Field c) {
    auto* line = new QHBoxLayout;
    for (Field f : {a, b, c}) line->addWidget(fields_[int(f)] = new QLineEdit(this));
    form->addRow(label, line);
  };
  row(tr("Position (m)"), Field::X, Field::Y, Field::Z);
  row(tr("Yaw, pitch, roll (°)"), Field::Yaw, Field::Pitch, Field::Roll);
  row(tr("Size (m)"), Field::SizeX, Field::SizeY, Field::SizeZ);
  classBox_ = new QSpinBox(this);
  classBox_->setRange(1, 65535);
  form->addRow(tr("Class"), classBox_);
  fields_[int(Field::Name)] = new QLineEdit(this);
  form->addRow(tr("Name"), fields_[int(Field::Name)]);
  message_ = new QLabel(this);
  message_->setWordWrap(true);
  message_->setStyleSheet(QStringLiteral("color: #c03030"));
  form->addRow(message_);
  for (int i = 0; i < int(fields_.size()); ++i) {
    fields_[i]->setObjectName(fieldName(Field(i)));
    connect(fields_[i], &QLineEdit::editingFinished, this, [this, i] { apply(Field(i)); });
  }
  connect(classBox_, &QSpinBox::valueChanged, this, [this](int value) { applyClass(value); });
  connect(document_, &BoxDocument::changed, this, [this](int id) {
    if (id == document_->selectedId()) refresh();
  });
  connect(document_, &BoxDocument::selectionChanged, this, [this] { refresh(); });
  refresh();
}

QLineEdit* BoxPanel::field(Field field) const { return fields_[int(field)]; }

QString BoxPanel::message() const { return message_->text(); }

void BoxPanel::refresh() {
  refreshing_ = true;
  const DocumentBox* selected = document_->selected();
  setEnabled(selected != nullptr);
  for (QLineEdit* f : fields_) {
    f->setStyleSheet({});
    f->setToolTip({});
  }
  message_->clear();
  if (!selected) {
    for (QLineEdit* f : fields_) f->clear();
  } else {
    const annotate::WorldBox& box = selected->box;
    const std::array<double, 9> values = fieldValues(box);
    for (int i = 0; i < 9; ++i) fields_[i]->setText(format(values[i]));
    fields_[int(Field::Name)]->setText(QString::fromStdString(box.model));
    classBox_->setValue(box.classId);
  }
  refreshing_ = false;
}

void BoxPanel::refuse(Field field, const QString& why) {
  QLineEdit* edit = fields_[int(field)];
  edit->setStyleSheet(QStringLiteral("background: #ffd0d0"));
  edit->setToolTip(why);
  message_->setText(why);
}

void BoxPanel::apply(Field which) {
  const DocumentBox* selected = document_->selected();
  if (refreshing_ || !selected) return;
  const int id = selected->box.id;
  if (which == Field::Name) {
    document_->rename(id, fields_[int(Field::Name)]->text().toStdString());
    return;
  }
  const int i = int(which);
  // Focus leaving an untouched field leaves the box (and the undo stack) alone.
  if (fields_[i]->text().trimmed() == format(fieldValues(selected->box)[i])) return refresh();
  QString why;
  const auto value = parseField(which, fields_[int(which)]->text(), &why);
  if (!value) return refuse(which, why);
  // The other fields of the group come from the box itself, not from their text (which
  // may hold another refused number).
  BoxShape shape = BoxShape::of(selected->box);
  if (i <= int(Field::Z)) {
    shape.worldFromObject.translation()(i) = float(*value);
  } else if (isAngle(which)) {
    Eigen::Vector3f angles = yawPitchRollDegrees(shape.worldFromObject.linear());
    angles(i - int(Field::Yaw)) = float(*value);
    shape.worldFromObject.linear() = rotationFromYawPitchRoll(angles.x(), angles.y(), angles.z());
  } else {
    shape.size(i - int(Field::SizeX)) = float(*value);
  }
  document_->setShape(id, shape);
  refresh();
}

void BoxPanel::applyClass(int classId) {
  const DocumentBox* selected = document_->selected();
  if (refreshing_ || !selected) return;
  document_->setClass(selected->box.id, classId);
}

}  // namespace hf::ui
