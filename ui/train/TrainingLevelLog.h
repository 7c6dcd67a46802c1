#pragma once
// TrainingLevelLog: turns the stream of training progress into one record per level
// split (tree, level, open nodes, seconds it took), for the live chart and tests. A level
// starts with its first report and ends with the first report of anything else (the next
// level, the leaf statistics, the next tree, writing); its seconds are the job's elapsed
// time between the two.

#include <cstdint>
#include <vector>

#include "hf/session/TrainingJob.h"

namespace hf::ui {

struct LevelRecord {
  int tree = 0;                ///< from 1
  int level = 0;               ///< root = 1
  std::int64_t nodesOpen = 0;  ///< nodes the level split
  std::int64_t samples = 0;    ///< samples in those nodes
  double startSeconds = 0.0;   ///< job time the level started
  double seconds = -1.0;       ///< how long it took; negative while it is running
};

class TrainingLevelLog {
 public:
  /// Takes one report; true when it started or ended a level (the chart changes).
  bool add(const session::TrainingProgress& progress);
  /// Every level seen, in order; the last one may still be running.
  const std::vector<LevelRecord>& levels() const { return levels_; }
  void clear() { levels_.clear(); }

 private:
  std::vector<LevelRecord> levels_;
};

}  // namespace hf::ui
