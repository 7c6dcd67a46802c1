#pragma once
// The review's per-frame agreement: for each box, the fraction of its mask pixels where
// the model's rendered depth and the live depth agree (the engine measures it with the
// mask: AnnotationSnapshot::agreement; a box out of view scores 1, a box in view that
// labels nothing 0); a frame's score is its lowest box's (minAgreement). A low score flags a
// frame where the masks drift off the object (a tracking slip, a box that moved).

#include <QColor>
#include <QList>
#include <QMap>
#include <cstdint>
#include <optional>
#include <utility>
#include <vector>

#include "hf/session/AnnotationSession.h"

namespace hf::ui {

struct FrameAgreement {
  std::vector<std::pair<int, float>> boxes;  ///< (box id, agreement in [0, 1]) in the snapshot's box order
  std::optional<float> minimum;              ///< the lowest; nullopt for a frame not annotated

  bool known() const { return minimum.has_value(); }
};

/// The agreement the engine measured for `snapshot` (none for a frame not annotated).
FrameAgreement agreementOf(const session::AnnotationSnapshot& snapshot);

/// What the review knows of each source frame it saw: agreement and whether it was written.
class ReviewTrack {
 public:
  /// Frames whose score is below this are flagged (default 0.8).
  void setThreshold(float threshold) { threshold_ = threshold; }
  float threshold() const { return threshold_; }
  /// Records (or replaces) what `snapshot` says of its frame.
  void record(const session::AnnotationSnapshot& snapshot);
  void clear();

  std::optional<float> agreement(std::int64_t frame) const;
  bool flagged(std::int64_t frame) const;
  /// Source frames seen, ascending.
  QList<qint64> frames() const { return frames_.keys(); }
  QList<qint64> flaggedFrames() const;
  QList<qint64> writtenFrames() const;
  /// The timeline mark of `frame`: red when flagged, green when it agrees, none when unknown.
  QColor markColour(std::int64_t frame) const;

 private:
  struct Seen {
    std::optional<float> agreement;
    bool written = false;
  };
  QMap<qint64, Seen> frames_;
  float threshold_ = 0.8f;
};

}  // namespace hf::ui
