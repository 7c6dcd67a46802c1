#include "hf/forest/TrainingParameters.h"

#include "hf/core/Error.h"
#include "hf/forest/TrainingSchema.h"

namespace hf::forest {

std::string toString(SubsamplingType type) {
  return type == SubsamplingType::ClassUniform ? "classUniform" : "pixelUniform";
}

SubsamplingType parseSubsamplingType(const std::string& text) {
  if (text == "classUniform") return SubsamplingType::ClassUniform;
  if (text == "pixelUniform") return SubsamplingType::PixelUniform;
  throw Error("subsamplingType must be classUniform or pixelUniform, got '" + text + "'");
}

TrainingParameters TrainingParameters::fast() { return trainingSchema().preset("fast"); }

TrainingParameters TrainingParameters::standard() { return trainingSchema().preset("standard"); }

TrainingParameters TrainingParameters::preset(const std::string& name) { return trainingSchema().preset(name); }

void TrainingParameters::validate() const { trainingSchema().validate(*this); }

}  // namespace hf::forest
