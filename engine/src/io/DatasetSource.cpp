#include "hf/io/DatasetSource.h"

#include "hf/core/Error.h"
#include "hf/io/DepthConversion.h"

namespace hf::io {

DatasetSource::DatasetSource(const std::filesystem::path& folder) : reader_(folder) {}

std::optional<Frame> DatasetSource::next() {
  if (position_ >= reader_.frameCount()) return std::nullopt;
  const int sequence = reader_.sequenceOf(position_);
  const DatasetInfo& info = reader_.info(sequence);
  const Intrinsics first = intrinsics();
  if (info.intrinsics.width != first.width || info.intrinsics.height != first.height)
    throw Error(reader_.paths(position_).color.string() + ": frame is " + std::to_string(info.intrinsics.width) +
                "x" + std::to_string(info.intrinsics.height) + ", but the dataset's first sequence has " +
                std::to_string(first.width) + "x" + std::to_string(first.height) + " frames");
  DatasetFrame stored = reader_.read(position_);
  Frame frame;
  frame.index = position_;
  frame.timestamp = double(position_) / 30.0;
  frame.color = std::move(stored.color);
  frame.depth = depthImageFromUnits(stored.depthMm, info.depthUnitMetres);
  ++position_;
  return frame;
}

void DatasetSource::seek(std::int64_t index) {
  HF_REQUIRE(index >= 0 && index <= reader_.frameCount(),
             "dataset " + location() + ": cannot seek to frame " + std::to_string(index) + " of " +
                 std::to_string(reader_.frameCount()));
  position_ = index;
}

}  // namespace hf::io
