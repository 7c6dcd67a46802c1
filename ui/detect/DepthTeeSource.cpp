#include "ui/detect/DepthTeeSource.h"

namespace hf::ui {

DepthTeeSource::DepthTeeSource(std::unique_ptr<io::FrameSource> inner) : inner_(std::move(inner)) {}

std::optional<io::Frame> DepthTeeSource::next() {
  std::optional<io::Frame> frame = inner_->next();
  if (frame) lastDepth_ = frame->depth;
  return frame;
}

io::FrameRead DepthTeeSource::read(std::chrono::milliseconds timeout) {
  io::FrameRead result = inner_->read(timeout);
  if (result.frame) lastDepth_ = result.frame->depth;
  return result;
}

}  // namespace hf::ui
