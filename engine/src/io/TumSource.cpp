#include "hf/io/TumSource.h"

#include "hf/core/Error.h"
#include "hf/io/DepthConversion.h"
#include "hf/io/Png.h"

namespace hf::io {
namespace {

template <class T>
void checkSize(const Image<T>& image, const Intrinsics& k, const std::filesystem::path& file) {
  if (!image.sameSize(k.width, k.height))
    throw Error(file.string() + ": image is " + std::to_string(image.width()) + "x" + std::to_string(image.height()) +
                ", but the sequence's frames are " + std::to_string(k.width) + "x" + std::to_string(k.height));
}

}  // namespace

TumSource::TumSource(const std::filesystem::path& folder, const SourceOptions& options)
    : sequence_(TumSequence::open(folder, options.intrinsicsFile)), intrinsics_(sequence_.intrinsics()) {
  if (sequence_.frames().empty()) return;
  // Calibrations without a size (fx fy cx cy, the defaults) take the first frame's;
  // a camera.json's size must match the frames.
  const std::filesystem::path& first = sequence_.frames().front().depth;
  const Image<std::uint16_t> depth = readPngGray16(first);
  if (sequence_.intrinsicsHaveSize()) {
    checkSize(depth, intrinsics_, first);
  } else {
    intrinsics_.width = depth.width();
    intrinsics_.height = depth.height();
  }
}

std::optional<Frame> TumSource::next() {
  if (position_ >= std::int64_t(sequence_.frames().size())) return std::nullopt;
  const TumFrameEntry& entry = sequence_.frames()[std::size_t(position_)];
  Frame frame;
  frame.index = position_;
  frame.timestamp = entry.timestamp;
  frame.color = readPngRgb(entry.color);
  checkSize(frame.color, intrinsics_, entry.color);
  const Image<std::uint16_t> depth = readPngGray16(entry.depth);
  checkSize(depth, intrinsics_, entry.depth);
  frame.depth = depthImageFromUnits(depth, kTumMetresPerUnit);
  frame.groundTruthPose = entry.groundTruth;
  ++position_;
  return frame;
}

void TumSource::seek(std::int64_t index) {
  HF_REQUIRE(index >= 0 && index <= std::int64_t(sequence_.frames().size()),
             "TUM sequence " + location() + ": cannot seek to frame " + std::to_string(index) + " of " +
                 std::to_string(sequence_.frames().size()));
  position_ = index;
}

}  // namespace hf::io
