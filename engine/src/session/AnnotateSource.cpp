#include "hf/session/AnnotateSource.h"

#include <algorithm>
#include <chrono>

#include "hf/core/Error.h"
#include "hf/session/AnnotationSession.h"

namespace hf::session {

namespace {

annotate::AnnotatedFrame annotatedFrameOf(const AnnotationSnapshot& snapshot) {
  annotate::AnnotatedFrame frame;
  frame.sourceIndex = snapshot.frameIndex;
  frame.tracking = snapshot.tracking;
  frame.worldFromCamera = snapshot.worldFromCamera;
  frame.model = snapshot.model;
  frame.mask = snapshot.mask;
  frame.objects = snapshot.objects;
  frame.annotated = snapshot.annotated;
  return frame;
}

}  // namespace

annotate::AnnotationSummary annotateSource(io::FrameSource& source, annotate::AnnotationProject& project,
                                           annotate::FrameSink& sink, const Device& device,
                                           const annotate::AnnotationRun& run, const Progress& progress) {
  const auto start = std::chrono::steady_clock::now();
  const std::optional<std::int64_t> count = source.frameCount();
  if (!count && run.maxFrames <= 0) throw Error("annotation: a live source has no end; give a number of frames");
  std::int64_t total = count.value_or(run.maxFrames);
  if (run.maxFrames > 0) total = std::min(total, run.maxFrames);

  AnnotationSessionOptions options;
  options.maxFrames = run.maxFrames;
  options.modelParts = fusion::ModelViewPart::Depth;  // what the masks need; onFrame sees the same
  options.fitVolumeToBoxes = run.clicks.empty();      // clicked boxes may lie outside the known ones
  AnnotationSession session(source, project, device, options);
  // The caller's project gets the session's edits (clicks) however the run ends.
  struct CopyBack {
    annotate::AnnotationProject& to;
    const AnnotationSession& from;
    ~CopyBack() { to = from.project(); }
  } copyBack{project, session};
  for (const annotate::ClickRequest& click : run.clicks) session.addClick(click);

  annotate::AnnotationSummary summary;
  progress.setStage("annotate");
  session.startWriting(sink);
  try {
    while (true) {
      progress.throwIfCancelled();
      const std::optional<AnnotationSnapshot> snapshot = session.step();
      if (!snapshot) break;
      ++summary.framesRead;
      if (!snapshot->tracking.good()) ++summary.framesLost;
      if (snapshot->written) summary.objectsWritten += std::int64_t(snapshot->objects.size());
      if (run.onFrame) run.onFrame(annotatedFrameOf(*snapshot));
      progress.update(total > 0 ? double(source.position()) / double(total) : 0.0);
    }
    session.stopWriting();
  } catch (const Cancelled&) {
    try {
      session.stopWriting();
    } catch (...) {
    }
    throw;
  }
  summary.stages = session.timings();
  summary.framesWritten = sink.framesWritten();
  summary.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  progress.finish();
  return summary;
}

}  // namespace hf::session
