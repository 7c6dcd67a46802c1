#pragma once
// hf::Progress: how far long work has come, what stage it is in, and whether the
// caller wants it to stop. A Progress is a cheap handle onto shared state; a portion
// of it maps its own [0, 1] onto a slice of the parent, so nested work reports into
// the whole without knowing its place (like Mayo's TaskProgress):
//
//   void train(Progress& progress) {
//     for (int t = 0; t < trees; ++t) {
//       Progress tree = progress.portion(double(t) / trees, double(t + 1) / trees, "tree " + ...);
//       growTree(tree);           // calls tree.update(fraction), tree.throwIfCancelled()
//     }
//   }
//
// All methods are thread-safe. The callback runs on the thread that reports, with no
// lock held; a GUI turns it into a queued signal.

#include <atomic>
#include <chrono>
#include <functional>
#include <memory>
#include <mutex>
#include <string>

namespace hf {

struct ProgressReport {
  double fraction = 0.0;   ///< of the whole work, in [0, 1]
  std::string stage;       ///< e.g. "train / tree 2 / level 7"
  double elapsedSeconds = 0.0;
  double etaSeconds = -1.0;  ///< estimated seconds left; negative when unknown
  bool cancelled = false;
};

class Progress {
 public:
  using Callback = std::function<void(const ProgressReport&)>;

  /// A root progress; the callback, if any, is called on every update.
  explicit Progress(Callback callback = {});

  /// A child covering [begin, end] of this progress, its stage shown under this one's.
  Progress portion(double begin, double end, const std::string& stage = {}) const;

  /// Sets this portion's fraction done (clamped to [0, 1]; the whole never goes back).
  void update(double fraction) const;
  /// Names the current stage of this portion (shown after the portion's own label).
  void setStage(const std::string& stage) const;
  /// Marks this portion done.
  void finish() const { update(1.0); }

  /// Asks the work to stop; work checks cancelled() or throwIfCancelled().
  void cancel() const;
  bool cancelled() const;
  /// Throws hf::Cancelled when cancel() was called.
  void throwIfCancelled() const;

  ProgressReport report() const;

 private:
  struct State;
  Progress(std::shared_ptr<State> state, double begin, double span, std::string label);
  void publish() const;

  std::shared_ptr<State> state_;
  double begin_ = 0.0;
  double span_ = 1.0;
  std::string label_;
};

}  // namespace hf
