#pragma once
// The Train mode's parameter form: ParameterForm over forest::trainingSchema(), every
// training parameter by its curfil_train name (thesis Appendix B).

#include "hf/forest/TrainingSchema.h"
#include "ui/train/ParameterForm.h"

namespace hf::ui {

class TrainingForm : public ParameterForm<forest::TrainingParameters> {
 public:
  /// Shows the schema's defaults.
  explicit TrainingForm(QWidget* parent = nullptr) : ParameterForm(forest::trainingSchema(), parent) {}
};

}  // namespace hf::ui
