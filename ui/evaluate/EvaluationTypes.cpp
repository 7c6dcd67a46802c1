#include "ui/evaluate/EvaluationTypes.h"

namespace hf::ui {

session::EvaluationJobSettings jobSettingsOf(const EvaluationRequest& request) {
  session::EvaluationJobSettings settings;
  settings.testFolder = request.dataset.toStdString();
  settings.trees = {request.forest.toStdString()};
  settings.options.startDepth = request.startDepth;
  settings.options.maxDepth = request.maxDepth;
  settings.options.maxFrames = request.maxFrames;
  settings.device = Device::parse(request.device.toStdString());
  return settings;
}

void registerEvaluationTypes() {
  static const bool registered = [] {
    qRegisterMetaType<EvaluationRequest>();
    qRegisterMetaType<EvaluationResultPtr>();
    qRegisterMetaType<session::EvaluationProgress>();
    return true;
  }();
  (void)registered;
}

}  // namespace hf::ui
