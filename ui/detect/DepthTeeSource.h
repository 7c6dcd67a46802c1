#pragma once
// DepthTeeSource: a frame source that passes another's frames on unchanged and keeps the
// depth image of the last one. The detection session owns its source and returns only
// the colour image; the object-mask view needs the depth the detections came from, so the
// worker hands the session this wrapper and reads the depth after each step.

#include <memory>

#include "hf/core/Image.h"
#include "hf/io/FrameSource.h"

namespace hf::ui {

class DepthTeeSource : public io::FrameSource {
 public:
  explicit DepthTeeSource(std::unique_ptr<io::FrameSource> inner);

  /// The depth (metres) of the last frame read; empty before the first.
  const Image<float>& lastDepth() const { return lastDepth_; }
  io::FrameSource& inner() { return *inner_; }

  std::optional<io::Frame> next() override;
  io::FrameRead read(std::chrono::milliseconds timeout) override;
  void interrupt() override { inner_->interrupt(); }
  std::optional<std::int64_t> frameCount() const override { return inner_->frameCount(); }
  void seek(std::int64_t index) override { inner_->seek(index); }
  std::int64_t position() const override { return inner_->position(); }
  Intrinsics intrinsics() const override { return inner_->intrinsics(); }
  bool hasGroundTruth() const override { return inner_->hasGroundTruth(); }
  io::SourceKind kind() const override { return inner_->kind(); }
  std::string location() const override { return inner_->location(); }

 private:
  std::unique_ptr<io::FrameSource> inner_;
  Image<float> lastDepth_;
};

}  // namespace hf::ui
