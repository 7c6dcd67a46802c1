#include "hf/session/EvaluationJob.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "hf/forest/ForestFile.h"
#include "hf/io/DatasetReader.h"

namespace hf::session {

struct EvaluationJob::State {
  EvaluationJobSettings settings;
  ProgressCallback onProgress;
  Progress::Callback onProgressText;
  // The root progress exists from construction, so cancel() before run() is kept.
  Progress progress;
  std::int64_t frames = 0;
};

EvaluationJob::EvaluationJob(EvaluationJobSettings settings) : state_(std::make_unique<State>()) {
  state_->settings = std::move(settings);
  state_->progress = Progress([state = state_.get()](const ProgressReport& report) {
    if (state->onProgressText) state->onProgressText(report);
    if (!state->onProgress) return;
    const detect::EvaluationOptions& o = state->settings.options;
    const int depthCount = std::max(1, o.maxDepth - o.startDepth + 1);
    // evaluateForest gives each depth an equal share of the whole, per frame within it.
    const double scaled = std::clamp(report.fraction, 0.0, 1.0) * depthCount;
    const int k = std::min(depthCount - 1, int(std::floor(scaled)));
    EvaluationProgress p;
    p.startDepth = o.startDepth;
    p.maxDepth = o.maxDepth;
    p.depth = o.startDepth + k;
    p.frames = state->frames;
    p.frame = report.fraction >= 1.0 ? state->frames
                                     : std::min(state->frames, std::int64_t(std::llround((scaled - k) * state->frames)));
    p.fraction = report.fraction;
    p.stage = report.stage;
    p.elapsedSeconds = report.elapsedSeconds;
    p.etaSeconds = report.etaSeconds;
    state->onProgress(p);
  });
}

EvaluationJob::~EvaluationJob() = default;

void EvaluationJob::onProgress(ProgressCallback callback) { state_->onProgress = std::move(callback); }
void EvaluationJob::onProgressText(Progress::Callback callback) { state_->onProgressText = std::move(callback); }
void EvaluationJob::cancel() { state_->progress.cancel(); }

EvaluationOutcome EvaluationJob::run() {
  const auto start = std::chrono::steady_clock::now();
  const EvaluationJobSettings& s = state_->settings;
  const std::vector<std::filesystem::path> treePaths(s.trees.begin(), s.trees.end());
  const std::vector<forest::Tree> trees = forest::readForest(treePaths);
  state_->progress.throwIfCancelled();
  // The frame count, for "frame 12 of 40"; evaluateForest itself reports a bad test set.
  if (io::DatasetReader::isDataset(s.testFolder)) {
    const std::int64_t all = io::DatasetReader(s.testFolder).frameCount();
    state_->frames = s.options.maxFrames > 0 ? std::min(all, s.options.maxFrames) : all;
  }

  EvaluationOutcome outcome;
  outcome.depths = detect::evaluateForest(trees, s.testFolder, s.options, s.device, state_->progress);
  outcome.report.testFolder = s.testFolder;
  outcome.report.trees = s.trees;
  outcome.report.device = s.device.describe();
  outcome.report.stride = s.options.detector.stride;
  outcome.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return outcome;
}

void writeEvaluationFiles(const std::filesystem::path& folder, const EvaluationOutcome& outcome) {
  eval::writeEvaluationFiles(folder, outcome.depths, outcome.report);
}

std::string formatDepthSummary(const eval::DepthEvaluation& r) {
  char line[256];
  std::snprintf(line, sizeof(line),
                "depth %d: AP %.4f (class-agnostic %.4f, class-aware %.4f), accuracy %.4f, orientation error "
                "%.2f deg (median %.1f), %ld objects in %ld frames, %.1f ms/frame\n",
                r.depth, r.curve.averagePrecision, r.averagePrecisionClassAgnostic, r.averagePrecisionClassAware,
                r.confusion.accuracy(), r.orientation.meanDegrees(), r.orientation.percentileDegrees(50.0), r.objects,
                r.frames, 1e3 * r.secondsPerFrame);
  return line;
}

}  // namespace hf::session
