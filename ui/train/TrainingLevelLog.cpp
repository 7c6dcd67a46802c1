#include "ui/train/TrainingLevelLog.h"

#include <algorithm>

namespace hf::ui {

bool TrainingLevelLog::add(const session::TrainingProgress& p) {
  LevelRecord* open = !levels_.empty() && levels_.back().seconds < 0.0 ? &levels_.back() : nullptr;
  const bool sameLevel = open && p.level > 0 && open->tree == p.tree && open->level == p.level;
  if (sameLevel) return false;
  bool changed = false;
  if (open) {
    open->seconds = std::max(0.0, p.elapsedSeconds - open->startSeconds);
    changed = true;
  }
  if (p.level > 0) {
    levels_.push_back({p.tree, p.level, p.nodesOpen, p.samples, p.elapsedSeconds, -1.0});
    changed = true;
  }
  return changed;
}

}  // namespace hf::ui
