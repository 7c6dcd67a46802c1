#include "ui/review/Agreement.h"

#include <algorithm>

namespace hf::ui {


FrameAgreement agreementOf(const session::AnnotationSnapshot& snapshot) {
  FrameAgreement result;
  // A frame not annotated (no ready box, or not tracked) is not written: nothing to review.
  if (!snapshot.annotated || snapshot.agreement.empty()) return result;
  for (std::size_t i = 0; i < snapshot.agreement.size() && i < snapshot.boxes.size(); ++i)
    result.boxes.emplace_back(snapshot.boxes[i].id, snapshot.agreement[i]);
  result.minimum = snapshot.minAgreement;
  return result;
}

void ReviewTrack::record(const session::AnnotationSnapshot& snapshot) {
  Seen& seen = frames_[snapshot.frameIndex];
  seen.agreement = agreementOf(snapshot).minimum;
  seen.written = seen.written || snapshot.written;
}

void ReviewTrack::clear() { frames_.clear(); }

std::optional<float> ReviewTrack::agreement(std::int64_t frame) const {
  const auto it = frames_.constFind(frame);
  return it == frames_.cend() ? std::nullopt : it->agreement;
}

bool ReviewTrack::flagged(std::int64_t frame) const {
  const std::optional<float> a = agreement(frame);
  return a && *a < threshold_;
}

QList<qint64> ReviewTrack::flaggedFrames() const {
  QList<qint64> result;
  for (auto it = frames_.cbegin(); it != frames_.cend(); ++it)
    if (it->agreement && *it->agreement < threshold_) result << it.key();
  return result;
}

QList<qint64> ReviewTrack::writtenFrames() const {
  QList<qint64> result;
  for (auto it = frames_.cbegin(); it != frames_.cend(); ++it)
    if (it->written) result << it.key();
  return result;
}

QColor ReviewTrack::markColour(std::int64_t frame) const {
  const std::optional<float> a = agreement(frame);
  if (!a) return {};
  return *a < threshold_ ? QColor(220, 50, 50) : QColor(70, 170, 90);
}

}  // namespace hf::ui
