#pragma once
// The values of the review and refine commands that travel between the window and its
// engine worker (EngineWorker::rewriteFrames, refineBox) through queued signals.

#include <QList>
#include <QMetaType>
#include <cstdint>
#include <vector>

#include "hf/annotate/BoxesFile.h"
#include "hf/annotate/Refine.h"

namespace hf::ui {

/// Write source frames `frames` again, after making `boxes` hold from `fromFrame` on
/// (AnnotationSession::setBoxFrom), so frames written before an edit get the edited boxes.
struct RewriteRequest {
  QList<qint64> frames;                   ///< source frame indices in writing order; empty: all written
  std::vector<annotate::WorldBox> boxes;  ///< the edited boxes (empty: the session's as they are)
  qint64 fromFrame = 0;                   ///< where the boxes start to hold
};

/// How far a re-write has come.
struct RewriteProgress {
  qint64 done = 0;    ///< frames re-written so far
  qint64 total = 0;   ///< frames asked for
  qint64 frame = -1;  ///< the source frame just written
};

/// A refine's answer: the box asked about and the engine's refined box with its fit.
struct RefineOutcome {
  annotate::WorldBox rough;
  annotate::RefineResult result;
};

/// Registers the types above for queued connections (EngineController does it).
void registerReviewTypes();

}  // namespace hf::ui

Q_DECLARE_METATYPE(hf::ui::RewriteRequest)
Q_DECLARE_METATYPE(hf::ui::RewriteProgress)
Q_DECLARE_METATYPE(hf::ui::RefineOutcome)
