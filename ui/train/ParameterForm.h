#pragma once
// ParameterForm<P>: a form generated from any ParameterSchema<P> (core/ParameterSchema.h),
// so the window's forms cannot drift from the engine's parameters: one row per parameter,
// grouped under spec.group in the schema's order, with the widget its type wants
// (Integer: a spin box over its range, or a checked line edit for 64-bit ranges; Real and
// Text: a checked line edit; Boolean: a check box; Choice: a combo box), the unit beside
// it, and the meaning, default and range as its tooltip. A value the schema refuses is
// refused in place: the field keeps the text, a message (the engine's words) shows under
// it, the form's value stays the last accepted one and problem() says why.
//
//   ParameterForm<forest::TrainingParameters> form(forest::trainingSchema());
//   form.setValues(forest::trainingSchema().preset("fast"));
//   connect(&form, &ParameterFormBase::changed, ...);
//   forest::TrainingParameters p = form.values();
//
// The widget work is in the untyped ParameterFormBase (Qt's moc cannot take templates);
// the template only converts between P and the values in schema order.

#include <QString>
#include <QWidget>
#include <functional>
#include <vector>

#include "hf/core/ParameterSchema.h"

class QLabel;

namespace hf::ui {

class ParameterFormBase : public QWidget {
  Q_OBJECT

 public:
  /// A form over `specs` (in order) showing `values`; `defaults` go into the tooltips.
  ParameterFormBase(std::vector<ParameterSpec> specs, const std::vector<ParameterValue>& values,
                    std::vector<ParameterValue> defaults, QWidget* parent = nullptr);
  ~ParameterFormBase() override;

  const std::vector<ParameterSpec>& specs() const { return specs_; }
  /// The accepted value of each parameter, in spec order.
  const std::vector<ParameterValue>& parameterValues() const { return values_; }
  /// Shows `values` (in spec order, each checked: one out of range is refused with its
  /// message); emits changed() once.
  void setParameterValues(const std::vector<ParameterValue>& values);

  /// Enters `text` into the field called `name` as a user typing it would; "" when it is
  /// accepted, else why not (also shown under the field). An unknown name is refused.
  QString enterText(const QString& name, const QString& text);
  /// The editing widget of the field called `name`, or nullptr.
  QWidget* field(const QString& name) const;
  /// The message under the field called `name`; "" while its text is accepted.
  QString fieldMessage(const QString& name) const;
  /// The first refused field's message, "" when every field holds an accepted value.
  QString problem() const;
  bool isValid() const { return problem().isEmpty(); }

 signals:
  /// An accepted value changed (typed, picked or set).
  void changed();
  /// The form became valid or invalid (a field's text was refused or fixed).
  void validityChanged(bool valid);

 private:
  struct Row;
  int indexOf(const QString& name) const;
  QWidget* makeField(int index);
  void display(int index, const ParameterValue& value);
  /// A field's text was edited: accept it or refuse it with a message.
  void edited(int index, const QString& text);
  void accept(int index, const ParameterValue& value);
  void refuse(int index, const QString& why);

  std::vector<ParameterSpec> specs_;
  std::vector<ParameterValue> values_;
  std::vector<ParameterValue> defaults_;
  std::vector<Row> rows_;
  bool valid_ = true;
  bool showing_ = false;  // display() sets widgets: their change signals are not edits
};

template <class P>
class ParameterForm : public ParameterFormBase {
 public:
  /// A form over `schema` showing its defaults; the schema must outlive the form.
  explicit ParameterForm(const ParameterSchema<P>& schema, QWidget* parent = nullptr)
      : ParameterFormBase(specsOf(schema), valuesOf(schema, schema.defaults()), valuesOf(schema, schema.defaults()),
                          parent),
        schema_(schema),
        base_(schema.defaults()) {}

  const ParameterSchema<P>& schema() const { return schema_; }
  /// The form's accepted values (fields the schema does not list keep setValues()'s).
  P values() const {
    P p = base_;
    for (std::size_t i = 0; i < schema_.parameters().size(); ++i) schema_.parameters()[i].set(p, parameterValues()[i]);
    return p;
  }
  /// Shows `values`; emits changed().
  void setValues(const P& values) {
    base_ = values;
    setParameterValues(valuesOf(schema_, values));
  }

 private:
  static std::vector<ParameterSpec> specsOf(const ParameterSchema<P>& schema) {
    std::vector<ParameterSpec> specs;
    for (const Parameter<P>& p : schema.parameters()) specs.push_back(p.spec);
    return specs;
  }
  static std::vector<ParameterValue> valuesOf(const ParameterSchema<P>& schema, const P& values) {
    std::vector<ParameterValue> result;
    for (const Parameter<P>& p : schema.parameters()) result.push_back(p.get(values));
    return result;
  }

  const ParameterSchema<P>& schema_;
  P base_;
};

}  // namespace hf::ui
