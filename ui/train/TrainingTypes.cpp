#include "ui/train/TrainingTypes.h"

#include "ui/engine/EngineTypes.h"

namespace hf::ui {

void registerTrainingTypes() {
  qRegisterMetaType<session::TrainingJobSettings>();
  qRegisterMetaType<session::TrainingProgress>();
  qRegisterMetaType<session::TrainingSummary>();
  qRegisterMetaType<StageTimes>();
  qRegisterMetaType<ErrorKind>();
}

}  // namespace hf::ui
