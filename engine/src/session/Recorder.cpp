#include "hf/session/Recorder.h"

#include <algorithm>

#include "hf/core/Error.h"
#include "hf/io/DepthConversion.h"

namespace hf::session {

Recorder::Recorder(std::unique_ptr<io::FrameSource> source, const std::filesystem::path& dataset,
                   const RecorderOptions& options)
    : source_(std::move(source)), options_(options) {
  HF_REQUIRE(source_ != nullptr, "recorder: no source to record");
  HF_REQUIRE(options_.every >= 1, "recorder for " + source_->location() +
                                      ": the frame step must be at least 1, got " + std::to_string(options_.every));
  HF_REQUIRE(options_.maxFrames >= 0, "recorder for " + source_->location() + ": the frame limit must be >= 0, got " +
                                          std::to_string(options_.maxFrames));
  if (const std::optional<std::int64_t> frames = source_->frameCount())
    expected_ = (*frames + options_.every - 1) / options_.every;
  if (options_.maxFrames > 0) expected_ = std::min(expected_.value_or(options_.maxFrames), options_.maxFrames);
  intrinsics_ = source_->intrinsics();
  writer_ = std::make_unique<io::DatasetWriter>(dataset, io::DatasetInfo{intrinsics_, io::kMillimetre},
                                                options_.writer);
}

Recorder::~Recorder() = default;  // the writer's destructor closes it without throwing

bool Recorder::step() {
  if (finished_) return false;
  if (cancelled_ || (options_.maxFrames > 0 && written_ >= options_.maxFrames)) {
    markFinished();
    return false;
  }
  io::FrameRead read = source_->read(options_.readTimeout);
  switch (read.status) {
    case io::ReadStatus::Timeout: return true;
    case io::ReadStatus::Interrupted:
      if (cancelled_) markFinished();
      return !finished_;
    case io::ReadStatus::End: markFinished(); return false;
    case io::ReadStatus::Frame: break;
  }
  if (read_++ % options_.every != 0) return true;
  io::Frame& frame = *read.frame;
  io::DatasetFrame out;
  out.index = written_;
  out.depthMm = io::depthImageToMillimetres(frame.depth);
  out.mask = Image<std::uint16_t>(frame.depth.width(), frame.depth.height(), 0);
  out.color = std::move(frame.color);
  writer_->write(std::move(out));
  ++written_;
  if (options_.maxFrames > 0 && written_ >= options_.maxFrames) markFinished();
  return !finished_;
}

RecorderStatus Recorder::run(const Progress& progress) {
  while (step()) {
    if (progress.cancelled()) cancel();
    if (expected_ && *expected_ > 0) progress.update(double(written_) / double(*expected_));
  }
  if (expected_ && *expected_ == 0) progress.update(1.0);
  finish();
  progress.finish();
  return status();
}

void Recorder::finish() {
  if (closed_) return;
  closed_ = true;
  markFinished();
  writer_->close();
}

void Recorder::cancel() {
  cancelled_ = true;
  source_->interrupt();
}

RecorderStatus Recorder::status() const {
  RecorderStatus status;
  status.framesRead = read_;
  status.framesWritten = written_;
  // queued() first: frames can only move from queued to on disk in between.
  status.queued = writer_->queued();
  status.framesOnDisk = writer_->framesWritten();
  status.expectedFrames = expected_;
  status.finished = finished_;
  status.cancelled = cancelled_;
  return status;
}

void Recorder::markFinished() { finished_ = true; }

}  // namespace hf::session
