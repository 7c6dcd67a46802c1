#pragma once
// The values that travel between the Train page (GUI thread) and its training worker
// (worker thread) through queued signals: plain copies, owned by whoever receives them.

#include <QMetaType>
#include <vector>

#include "hf/core/Timing.h"
#include "hf/session/TrainingJob.h"

namespace hf::ui {

using StageTimes = std::vector<StageTiming>;

/// Registers the training types for queued connections; call before connecting (idempotent).
void registerTrainingTypes();

}  // namespace hf::ui

Q_DECLARE_METATYPE(hf::session::TrainingJobSettings)
Q_DECLARE_METATYPE(hf::session::TrainingProgress)
Q_DECLARE_METATYPE(hf::session::TrainingSummary)
Q_DECLARE_METATYPE(hf::ui::StageTimes)
