#pragma once
// EvaluationJob: the thesis's evaluation of a forest on an annotated test set (§7.1,
// detect::evaluateForest) as a job that `hf predict` runs on its main thread and the
// window's Evaluate page on a worker thread. It reads the forest, evaluates every depth
// START..MAX, reports structured progress (depth, frame) and can be cancelled from any
// thread; writeFiles() writes `hf predict`'s statistics files, so the window's export and
// the CLI's files come from one piece of code and are the same bytes for the same inputs
// (report.json's seconds_per_frame is a measured time and so differs between runs).
//
//   session::EvaluationJob job({"test/dataset", {"forest"}, options, Device::cpu()});
//   job.onProgress([&](const session::EvaluationProgress& p) { emit progressed(p); });  // job's thread
//   ... from another thread: job.cancel();
//   session::EvaluationOutcome outcome = job.run();   // throws hf::Cancelled when cancelled
//   session::writeEvaluationFiles("stats", outcome);
//
// Threading: run() once, on one thread; the callbacks are called on that thread with no
// lock held. cancel() may be called from any thread, before or during run().

#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "hf/core/Device.h"
#include "hf/core/Progress.h"
#include "hf/detect/Evaluation.h"
#include "hf/eval/Report.h"

namespace hf::session {

/// What an evaluation job evaluates, as `hf predict START MAX TESTDIR STATSDIR TREE...` names it.
struct EvaluationJobSettings {
  std::string testFolder;          ///< TESTDIR: a dataset folder with annotations, or a folder of them
  std::vector<std::string> trees;  ///< TREE...: tree files or a folder of them, as given (report.json lists them)
  detect::EvaluationOptions options;  ///< START, MAX, --stride, --threshold, --block, --frames, orientation
  Device device = Device::cpu();
};

/// Where an evaluation job is; a plain value, safe to hand to another thread.
struct EvaluationProgress {
  int depth = 0;                 ///< the depth being evaluated (0 before the first)
  int startDepth = 0, maxDepth = 0;
  std::int64_t frame = 0;        ///< frames of this depth done
  std::int64_t frames = 0;       ///< frames evaluated per depth
  double fraction = 0.0;         ///< of the whole job, in [0, 1], never going back
  std::string stage;             ///< "depth 3" as hf::Progress names it
  double elapsedSeconds = 0.0;
  double etaSeconds = -1.0;      ///< negative while unknown
};

/// What a finished job found: one evaluation per depth, and the facts report.json names.
struct EvaluationOutcome {
  std::vector<eval::DepthEvaluation> depths;
  eval::ReportContext report;
  double seconds = 0.0;  ///< wall time of run()
};

class EvaluationJob {
 public:
  using ProgressCallback = std::function<void(const EvaluationProgress&)>;

  explicit EvaluationJob(EvaluationJobSettings settings);
  ~EvaluationJob();
  EvaluationJob(const EvaluationJob&) = delete;
  EvaluationJob& operator=(const EvaluationJob&) = delete;

  /// Structured progress, on the job's thread, at least once per frame; set before run().
  void onProgress(ProgressCallback callback);
  /// The evaluation's hf::Progress reports, for a text progress bar; set before run().
  void onProgressText(Progress::Callback callback);
  /// Asks run() to stop at its next check (before every frame); thread-safe.
  void cancel();
  /// Reads the forest and evaluates it. Throws hf::Cancelled when cancelled, hf::Error
  /// for an unreadable forest or test set and for depths the trees do not have.
  EvaluationOutcome run();

 private:
  struct State;
  std::unique_ptr<State> state_;
};

/// Writes `hf predict`'s files into `folder` (created if needed): performance.data,
/// precision_recall.data, confusion_matrix.data, report.json and precision_recall.png.
void writeEvaluationFiles(const std::filesystem::path& folder, const EvaluationOutcome& outcome);

/// The line `hf predict` prints for one depth: "depth 15: AP 0.5982 (class-agnostic ...".
std::string formatDepthSummary(const eval::DepthEvaluation& result);

}  // namespace hf::session
