#include "hf/session/TrainingJob.h"

#include <algorithm>
#include <chrono>
#include <utility>

#include "hf/core/Error.h"
#include "hf/forest/ForestFile.h"
#include "hf/forest/Trainer.h"

namespace hf::session {

namespace {

// Writing a forest takes ~85 ms a Standard tree against minutes of training: its share
// of the fraction is a token one, so that "done" is distinct from "trained".
constexpr double kTrainingShare = 0.99;

}  // namespace

struct TrainingJob::State {
  TrainingJobSettings settings;
  ProgressCallback onProgress;
  Progress::Callback onText;
  Progress progress;  ///< the training's; cancel() goes through it
  StageTimings timings;
  std::chrono::steady_clock::time_point start;
  double fraction = 0.0;  ///< the last one published
  bool ran = false;

  explicit State(TrainingJobSettings s)
      : settings(std::move(s)), progress([this](const ProgressReport& report) {
          if (onText) onText(report);
        }) {}

  double elapsed() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }

  /// Completes `p` with the fraction, times and stage, and hands it to the callback.
  void publish(TrainingProgress p, double jobFraction, std::string stage) {
    fraction = std::max(fraction, std::clamp(jobFraction, 0.0, 1.0));
    p.fraction = fraction;
    p.stage = std::move(stage);
    p.elapsedSeconds = elapsed();
    p.etaSeconds = fraction > 0.0 ? p.elapsedSeconds * (1.0 - fraction) / fraction : -1.0;
    if (onProgress) onProgress(p);
  }

  void trainingReport(const forest::TrainingReport& r) {
    TrainingProgress p;
    p.tree = r.tree + 1;
    p.trees = r.trees;
    p.maxDepth = r.maxDepth;
    if (r.stage == forest::TrainingReport::Stage::Level) {
      p.level = r.level;
      p.nodesOpen = r.nodesOpen;
      p.samples = r.samples;
    }
    const double trained = (double(r.tree) + r.treeFraction) / double(std::max(r.trees, 1));
    publish(p, kTrainingShare * trained, progress.report().stage);
  }

  TrainingSummary summarise(const std::vector<forest::Tree>& trees) const {
    TrainingSummary s;
    s.trees = int(trees.size());
    for (const forest::Tree& t : trees) {
      s.nodes += t.nodeCount();
      s.depth = std::max(s.depth, t.depth());
      s.classCount = std::max(s.classCount, t.classCount);
      s.files.push_back(settings.outputFolder / forest::treeFileName(t.index));
      std::error_code ec;
      const std::uintmax_t bytes = std::filesystem::file_size(s.files.back(), ec);
      if (!ec) s.fileBytes += bytes;
    }
    s.stages = timings.stages();
    return s;
  }
};

TrainingJob::TrainingJob(TrainingJobSettings settings) : state_(std::make_unique<State>(std::move(settings))) {}

TrainingJob::~TrainingJob() = default;

void TrainingJob::onProgress(ProgressCallback callback) { state_->onProgress = std::move(callback); }

void TrainingJob::onProgressText(Progress::Callback callback) { state_->onText = std::move(callback); }

void TrainingJob::cancel() { state_->progress.cancel(); }

const StageTimings& TrainingJob::timings() const { return state_->timings; }

TrainingSummary TrainingJob::run() {
  State& s = *state_;
  HF_REQUIRE(!s.ran, "a training job runs once; make a new one to train again");
  s.ran = true;
  s.start = std::chrono::steady_clock::now();
  s.progress.throwIfCancelled();
  const TrainingJobSettings& settings = s.settings;
  const std::vector<forest::Tree> trees =
      forest::trainForest(settings.trainingFolder, settings.parameters, settings.device, s.progress, &s.timings,
                          [&s](const forest::TrainingReport& r) { s.trainingReport(r); });
  s.progress.throwIfCancelled();
  TrainingProgress writing;
  writing.tree = writing.trees = int(trees.size());
  writing.maxDepth = settings.parameters.maxDepth;
  s.publish(writing, kTrainingShare, "writing");
  {
    ScopedTimer timer(&s.timings, "writing");
    forest::replaceForest(settings.outputFolder, trees);
  }
  TrainingSummary summary = s.summarise(trees);
  summary.seconds = s.elapsed();
  s.publish(writing, 1.0, "done");
  return summary;
}

}  // namespace hf::session
