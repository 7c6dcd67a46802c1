#pragma once
// The values that travel between the Evaluate page (GUI thread) and its evaluation
// worker: the request going in, progress and one immutable result coming out
// (shared_ptr<const ...>: made once on the worker, then read by every widget).

#include <QMetaType>
#include <QString>
#include <memory>

#include "hf/session/EvaluationJob.h"

namespace hf::ui {

/// What to evaluate, as `hf predict START MAX TESTDIR STATSDIR FOREST` names it.
struct EvaluationRequest {
  QString dataset;  ///< TESTDIR: a dataset folder with annotations, or a folder of them
  QString forest;   ///< a folder of tree-*.json.gz (or one tree file)
  int startDepth = 15;
  int maxDepth = 15;
  QString device = QStringLiteral("auto");  ///< Device::parse's "cpu", "cuda[:N]", "auto"
  qint64 maxFrames = 0;                     ///< --frames; 0: every frame
};

/// The job settings `hf predict` would use for `request` with its other options at their
/// defaults; throws hf::Error for an unknown or absent device.
session::EvaluationJobSettings jobSettingsOf(const EvaluationRequest& request);

/// A finished evaluation: what was asked and what the engine found.
struct EvaluationResult {
  EvaluationRequest request;
  session::EvaluationOutcome outcome;
};
using EvaluationResultPtr = std::shared_ptr<const EvaluationResult>;

/// Registers the types above with Qt's meta-type system (for queued signals); idempotent.
void registerEvaluationTypes();

}  // namespace hf::ui

Q_DECLARE_METATYPE(hf::ui::EvaluationRequest)
Q_DECLARE_METATYPE(hf::ui::EvaluationResultPtr)
Q_DECLARE_METATYPE(hf::session::EvaluationProgress)
