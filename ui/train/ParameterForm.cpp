#include "ui/train/ParameterForm.h"

#include <QCheckBox>
#include <QComboBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QSpinBox>
#include <QVBoxLayout>
#include <algorithm>
#include <climits>
#include <cmath>

#include "hf/core/Error.h"

namespace hf::ui {

namespace {

// A spin box that says why it refuses a keystroke: QSpinBox drops an out-of-range digit
// silently, and the form wants the schema's message under the field instead.
class RefusingSpinBox : public QSpinBox {
 public:
  std::function<void(const QString&)> refused;

 protected:
  QValidator::State validate(QString& input, int& pos) const override {
    const QValidator::State state = QSpinBox::validate(input, pos);
    if (state == QValidator::Invalid && refused) refused(input);
    return state;
  }
};

bool fitsSpinBox(const ParameterSpec& spec) {
  // A spin box holds an int; 64-bit values (seeds, byte counts) get a checked line edit.
  return spec.type == ParameterType::Integer && !spec.integerAsText && spec.minimum >= double(INT_MIN) &&
         spec.maximum <= double(INT_MAX);
}

QString rangeText(const ParameterSpec& spec) {
  if (spec.type == ParameterType::Choice) return QStringLiteral("one of %1").arg(QString::fromStdString([&] {
    std::string all;
    for (const std::string& c : spec.choices) all += (all.empty() ? "" : ", ") + c;
    return all;
  }()));
  if (spec.type != ParameterType::Integer && spec.type != ParameterType::Real) return {};
  const bool low = std::isfinite(spec.minimum), high = std::isfinite(spec.maximum);
  const auto number = [&](double v) {
    return QString::fromStdString(spec.type == ParameterType::Integer
                                      ? parameterValueText(ParameterValue(std::int64_t(v)))
                                      : parameterValueText(ParameterValue(v)));
  };
  if (low && high) return QStringLiteral("%1 to %2").arg(number(spec.minimum), number(spec.maximum));
  if (low) return QStringLiteral("at least %1").arg(number(spec.minimum));
  if (high) return QStringLiteral("at most %1").arg(number(spec.maximum));
  return {};
}

QString tipFor(const ParameterSpec& spec, const ParameterValue& fallback) {
  QString tip = QStringLiteral("<b>%1</b>").arg(QString::fromStdString(spec.name).toHtmlEscaped());
  if (!spec.unit.empty()) tip += QStringLiteral(" (%1)").arg(QString::fromStdString(spec.unit).toHtmlEscaped());
  tip += QStringLiteral("<p>%1</p>").arg(QString::fromStdString(spec.meaning).toHtmlEscaped());
  const QString range = rangeText(spec);
  if (!range.isEmpty()) tip += QStringLiteral("Range: %1. ").arg(range.toHtmlEscaped());
  tip += QStringLiteral("Default: %1.").arg(QString::fromStdString(parameterValueText(fallback)).toHtmlEscaped());
  return tip;
}

}  // namespace

struct ParameterFormBase::Row {
  QWidget* field = nullptr;
  QLineEdit* line = nullptr;
  RefusingSpinBox* spin = nullptr;
  QCheckBox* check = nullptr;
  QComboBox* combo = nullptr;
  QLabel* message = nullptr;
  QString refused;  // why the field's text is refused; empty while accepted
};

ParameterFormBase::ParameterFormBase(std::vector<ParameterSpec> specs, const std::vector<ParameterValue>& values,
                                     std::vector<ParameterValue> defaults, QWidget* parent)
    : QWidget(parent), specs_(std::move(specs)), values_(values), defaults_(std::move(defaults)) {
  HF_REQUIRE(values_.size() == specs_.size() && defaults_.size() == specs_.size(),
             "a parameter form needs one value and one default per parameter");
  rows_.resize(specs_.size());
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  // Groups in the order the schema first names them, so the form reads like the schema.
  std::vector<std::string> groups;
  for (const ParameterSpec& s : specs_)
    if (std::find(groups.begin(), groups.end(), s.group) == groups.end()) groups.push_back(s.group);
  for (const std::string& group : groups) {
    auto* box = new QGroupBox(group.empty() ? tr("Parameters") : QString::fromStdString(group), this);
    auto* form = new QFormLayout(box);
    form->setFieldGrowthPolicy(QFormLayout::AllNonFixedFieldsGrow);
    for (int i = 0; i < int(specs_.size()); ++i) {
      if (specs_[i].group != group) continue;
      const ParameterSpec& spec = specs_[i];
      auto* cell = new QWidget(box);
      auto* column = new QVBoxLayout(cell);
      column->setContentsMargins(0, 0, 0, 0);
      column->setSpacing(1);
      auto* line = new QHBoxLayout;
      QWidget* field = makeField(i);
      line->addWidget(field, 1);
      auto* unit = new QLabel(QString::fromStdString(spec.unit), cell);
      unit->setMinimumWidth(unit->fontMetrics().horizontalAdvance(QStringLiteral("px·m ")));
      line->addWidget(unit);
      column->addLayout(line);
      Row& row = rows_[i];
      row.message = new QLabel(cell);
      row.message->setObjectName(QStringLiteral("message-") + QString::fromStdString(spec.name));
      row.message->setWordWrap(true);
      row.message->setStyleSheet(QStringLiteral("color: #c0392b;"));
      row.message->hide();
      column->addWidget(row.message);
      auto* label = new QLabel(QString::fromStdString(spec.name), box);
      const QString tip = tipFor(spec, defaults_[i]);
      label->setToolTip(tip);
      field->setToolTip(tip);
      unit->setToolTip(tip);
      label->setBuddy(field);
      form->addRow(label, cell);
      display(i, values_[i]);
    }
    layout->addWidget(box);
  }
  layout->addStretch(1);
  // One label column for all groups, so the fields line up from group to group.
  int widest = 0;
  for (QGroupBox* box : findChildren<QGroupBox*>())
    for (QLabel* label : box->findChildren<QLabel*>(QString(), Qt::FindDirectChildrenOnly))
      widest = std::max(widest, label->sizeHint().width());
  for (QGroupBox* box : findChildren<QGroupBox*>())
    for (QLabel* label : box->findChildren<QLabel*>(QString(), Qt::FindDirectChildrenOnly))
      label->setMinimumWidth(widest);
}

ParameterFormBase::~ParameterFormBase() = default;

QWidget* ParameterFormBase::makeField(int index) {
  const ParameterSpec& spec = specs_[index];
  Row& row = rows_[index];
  switch (spec.type) {
    case ParameterType::Boolean:
      row.check = new QCheckBox(this);
      connect(row.check, &QCheckBox::toggled, this, [this, index](bool on) {
        if (!showing_) accept(index, ParameterValue(on));
      });
      row.field = row.check;
      break;
    case ParameterType::Choice:
      row.combo = new QComboBox(this);
      for (const std::string& c : spec.choices) row.combo->addItem(QString::fromStdString(c));
      connect(row.combo, &QComboBox::currentIndexChanged, this, [this, index](int i) {
        if (!showing_ && i >= 0) accept(index, ParameterValue(specs_[index].choices[std::size_t(i)]));
      });
      row.field = row.combo;
      break;
    case ParameterType::Integer:
      if (fitsSpinBox(spec)) {
        row.spin = new RefusingSpinBox;
        row.spin->setParent(this);
        row.spin->setRange(std::isfinite(spec.minimum) ? int(spec.minimum) : INT_MIN,
                           std::isfinite(spec.maximum) ? int(spec.maximum) : INT_MAX);
        row.spin->setKeyboardTracking(true);
        row.spin->refused = [this, index](const QString& text) {
          // The keystroke is dropped; say why with the schema's own check.
          try {
            parseParameterValue(specs_[index], text.trimmed().toStdString());
          } catch (const Error& e) {
            refuse(index, QString::fromStdString(e.what()));
          }
        };
        connect(row.spin, &QSpinBox::valueChanged, this, [this, index](int v) {
          if (!showing_) accept(index, ParameterValue(std::int64_t(v)));
        });
        // Typing an empty or partial number is refused until editing ends; then the spin
        // box is back at a value in range.
        connect(row.spin, &QAbstractSpinBox::editingFinished, this, [this, index] {
          if (!rows_[index].refused.isEmpty()) accept(index, ParameterValue(std::int64_t(rows_[index].spin->value())));
        });
        row.field = row.spin;
        break;
      }
      [[fallthrough]];
    case ParameterType::Real:
    case ParameterType::Text:
      row.line = new QLineEdit(this);
      connect(row.line, &QLineEdit::textEdited, this, [this, index](const QString& text) { edited(index, text); });
      row.field = row.line;
      break;
  }
  row.field->setObjectName(QStringLiteral("field-") + QString::fromStdString(spec.name));
  return row.field;
}

void ParameterFormBase::display(int index, const ParameterValue& value) {
  Row& row = rows_[index];
  showing_ = true;
  if (row.check) row.check->setChecked(std::get<bool>(value));
  if (row.combo) row.combo->setCurrentText(QString::fromStdString(std::get<std::string>(value)));
  if (row.spin) row.spin->setValue(int(std::get<std::int64_t>(value)));
  if (row.line) row.line->setText(QString::fromStdString(parameterValueText(value)));
  showing_ = false;
}

void ParameterFormBase::edited(int index, const QString& text) {
  try {
    accept(index, parseParameterValue(specs_[index], text.trimmed().toStdString()));
  } catch (const Error& e) {
    refuse(index, QString::fromStdString(e.what()));
  }
}

void ParameterFormBase::accept(int index, const ParameterValue& value) {
  Row& row = rows_[index];
  row.refused.clear();
  row.message->hide();
  row.field->setStyleSheet({});
  const bool differs = values_[index] != value;
  values_[index] = value;
  if (valid_ != isValid()) emit validityChanged(valid_ = isValid());
  if (differs) emit changed();
}

void ParameterFormBase::refuse(int index, const QString& why) {
  Row& row = rows_[index];
  row.refused = why;
  row.message->setText(why);
  row.message->show();
  if (row.line) row.field->setStyleSheet(QStringLiteral("QLineEdit { border: 1px solid #c0392b; }"));
  if (valid_ != isValid()) emit validityChanged(valid_ = isValid());
}

void ParameterFormBase::setParameterValues(const std::vector<ParameterValue>& values) {
  HF_REQUIRE(values.size() == specs_.size(), "a parameter form needs one value per parameter");
  bool differs = false;
  for (int i = 0; i < int(specs_.size()); ++i) {
    const std::string why = checkParameterValue(specs_[std::size_t(i)], values[std::size_t(i)]);
    if (!why.empty()) {
      refuse(i, QString::fromStdString(specs_[std::size_t(i)].name + " " + why));
      continue;
    }
    differs = differs || values_[std::size_t(i)] != values[std::size_t(i)];
    values_[std::size_t(i)] = values[std::size_t(i)];
    display(i, values_[std::size_t(i)]);
    Row& row = rows_[std::size_t(i)];
    row.refused.clear();
    row.message->hide();
    row.field->setStyleSheet({});
  }
  if (valid_ != isValid()) emit validityChanged(valid_ = isValid());
  if (differs) emit changed();
}

int ParameterFormBase::indexOf(const QString& name) const {
  for (int i = 0; i < int(specs_.size()); ++i)
    if (QString::fromStdString(specs_[std::size_t(i)].name) == name) return i;
  return -1;
}

QString ParameterFormBase::enterText(const QString& name, const QString& text) {
  const int index = indexOf(name);
  if (index < 0) return tr("no parameter '%1'").arg(name);
  Row& row = rows_[std::size_t(index)];
  if (row.line) {
    row.line->setText(text);  // the refused text stays in place, as typed
    edited(index, text);
    return row.refused;
  }
  try {
    const ParameterValue value = parseParameterValue(specs_[std::size_t(index)], text.trimmed().toStdString());
    display(index, value);
    accept(index, value);
  } catch (const Error& e) {
    refuse(index, QString::fromStdString(e.what()));
  }
  return row.refused;
}

QWidget* ParameterFormBase::field(const QString& name) const {
  const int index = indexOf(name);
  return index < 0 ? nullptr : rows_[std::size_t(index)].field;
}

QString ParameterFormBase::fieldMessage(const QString& name) const {
  const int index = indexOf(name);
  return index < 0 ? QString() : rows_[std::size_t(index)].refused;
}

QString ParameterFormBase::problem() const {
  for (const Row& row : rows_)
    if (!row.refused.isEmpty()) return row.refused;
  return {};
}

}  // namespace hf::ui
