#pragma once
// annotateSource: the whole annotation loop of `hf annotate` over a source — an
// AnnotationSession stepped to the end — with progress, cancel and clicks.

#include "hf/annotate/AnnotationPipeline.h"
#include "hf/annotate/AnnotationProject.h"
#include "hf/core/Device.h"
#include "hf/core/Progress.h"
#include "hf/io/FrameSource.h"

namespace hf::session {

/// Annotates the source with the project's boxes into `sink`: an AnnotationSession
/// stepped to the end (or run.maxFrames), so the CLI and a window run the same loop.
/// Clicks add box edits to `project` at their frame (the session's edits are copied back,
/// also when the run stops early). Reports progress per frame and stops with
/// hf::Cancelled when asked (frames written so far stay complete). When writing fails
/// (e.g. a full disk) it stops with hf::Error saying how many frames were written
/// completely. A live source needs run.maxFrames.
annotate::AnnotationSummary annotateSource(io::FrameSource& source, annotate::AnnotationProject& project,
                                           annotate::FrameSink& sink, const Device& device,
                                           const annotate::AnnotationRun& run, const Progress& progress = Progress());

}  // namespace hf::session
