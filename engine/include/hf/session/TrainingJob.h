#pragma once
// TrainingJob: training a Hough forest (forest::trainForest) and writing it, as a job that
// a window runs on a worker thread and `hf train` runs on its main thread. It reports
// structured progress (tree, level, open nodes, samples, a fraction weighted by work),
// can be cancelled from any thread, and writes the forest as a whole: the trees go to a
// staging folder beside the output folder and are moved into place once all are written
// (forest::replaceForest), so a cancelled or failed run leaves no half forest, and an
// existing forest in the output folder stays as it was.
//
//   session::TrainingJob job({"data/train", "trees", forest::TrainingParameters::fast(), Device::cpu()});
//   job.onProgress([&](const session::TrainingProgress& p) { emit progressed(p); });  // worker thread
//   ... from the GUI thread: job.cancel();
//   session::TrainingSummary summary = job.run();   // throws hf::Cancelled when cancelled
//
// Threading: run() once, on one thread; the callbacks are called on that thread, with
// no lock held. cancel() may be called from any thread, before or during run().

#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "hf/core/Device.h"
#include "hf/core/Progress.h"
#include "hf/core/Timing.h"
#include "hf/forest/TrainingParameters.h"

namespace hf::session {

/// What a training job trains and where it writes.
struct TrainingJobSettings {
  std::filesystem::path trainingFolder;  ///< a dataset folder, or a folder of them
  std::filesystem::path outputFolder;    ///< where tree-<n>.json.gz go (created)
  forest::TrainingParameters parameters;
  Device device = Device::cpu();
};

/// Where a training job is; a plain value, safe to hand to another thread.
struct TrainingProgress {
  int tree = 0, trees = 0;      ///< the tree being trained, from 1 ("tree 2 of 3"), and the forest's trees
  int level = 0, maxDepth = 0;  ///< the level being split (root = 1; 0 outside the levels), parameters.maxDepth
  std::int64_t nodesOpen = 0;   ///< nodes of the level being split
  std::int64_t samples = 0;     ///< training samples in those nodes
  /// "tree 2/3 / level 7" as hf::Progress shows it while training, then "writing", "done".
  std::string stage;
  /// Of the whole job, in [0, 1], never going back: per tree as
  /// forest::TrainingReport::treeFraction (weighted by the samples each level splits),
  /// the last 1 % writing.
  double fraction = 0.0;
  double elapsedSeconds = 0.0;  ///< since run() started
  double etaSeconds = -1.0;     ///< estimated seconds left; negative while unknown
};

/// What a finished job did.
struct TrainingSummary {
  double seconds = 0.0;  ///< wall time of run(): training and writing
  int trees = 0;
  std::int64_t nodes = 0;   ///< nodes of all trees
  int depth = 0;            ///< the deepest tree's depth
  int classCount = 0;       ///< classes, background included
  std::uintmax_t fileBytes = 0;  ///< bytes of the tree files written
  std::vector<std::filesystem::path> files;  ///< the tree files, by tree index
  std::vector<StageTiming> stages;  ///< training stages as forest::trainForest names them, then "writing"
};

class TrainingJob {
 public:
  using ProgressCallback = std::function<void(const TrainingProgress&)>;

  explicit TrainingJob(TrainingJobSettings settings);
  ~TrainingJob();
  TrainingJob(const TrainingJob&) = delete;
  TrainingJob& operator=(const TrainingJob&) = delete;

  /// Structured progress, called on the training thread; set before run().
  void onProgress(ProgressCallback callback);
  /// The training's hf::Progress reports ("tree 2/3 / level 7", the fraction of the
  /// training), for a text progress bar; called on the training thread; set before run().
  void onProgressText(Progress::Callback callback);

  /// Asks run() to stop at its next check (every level and image batch); thread-safe.
  void cancel();

  /// Trains the forest and writes it to the output folder; returns what it did. Throws
  /// hf::Cancelled when cancelled, hf::Error for bad data, parameters or a failed write;
  /// in every such case the output folder is as it was before and no staging folder is left.
  TrainingSummary run();

  /// The stage timings of run() (complete once it returns), for a profile table.
  const StageTimings& timings() const;

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace hf::session
