#include "hf/io/SevenScenesSource.h"

#include <algorithm>
#include <system_error>

#include "DatasetFileNames.h"
#include "TextLines.h"
#include "hf/core/Error.h"
#include "hf/io/AtomicFile.h"
#include "hf/io/DepthConversion.h"
#include "hf/io/Jpeg.h"
#include "hf/io/Png.h"

namespace hf::io {
namespace {

// All whitespace-separated numbers of `text`, exactly `count` of them.
std::vector<double> readNumbers(std::string_view text, std::size_t count, const std::string& name) {
  const std::vector<std::string_view> fields = detail::tokens(text);
  if (fields.size() != count)
    throw Error(name + ": expected " + std::to_string(count) + " numbers, got " + std::to_string(fields.size()) +
                " fields");
  std::vector<double> values(count);
  for (std::size_t i = 0; i < count; ++i)
    if (!detail::parseDouble(fields[i], values[i]))
      throw Error(name + ": field " + std::to_string(i + 1) + " is not a number: '" + std::string(fields[i]) + "'");
  return values;
}

std::filesystem::path colorPath(const std::filesystem::path& folder, std::int64_t fileIndex) {
  const std::string stem = detail::frameStem(fileIndex);
  std::error_code ec;
  for (const char* extension : {".color.png", ".color.jpg", ".color.jpeg"}) {
    const std::filesystem::path path = folder / (stem + extension);
    if (std::filesystem::exists(path, ec)) return path;
  }
  throw Error(folder.string() + ": frame " + stem + " has no colour image (" + stem + ".color.png or .color.jpg)");
}

constexpr std::uint16_t kSevenScenesInvalidDepth = 65535;

}  // namespace

Intrinsics parseSevenScenesIntrinsics(std::string_view text, const std::string& name, int width, int height) {
  const std::vector<double> k = readNumbers(text, 9, name);
  if (k[1] != 0 || k[3] != 0 || k[6] != 0 || k[7] != 0 || k[8] != 1)
    throw Error(name + ": not a camera matrix (expected fx 0 cx / 0 fy cy / 0 0 1)");
  Intrinsics intrinsics{float(k[0]), float(k[4]), float(k[2]), float(k[5]), width, height};
  intrinsics.validate(name);
  return intrinsics;
}

Pose parseSevenScenesPose(std::string_view text, const std::string& name) {
  const std::vector<double> values = readNumbers(text, 16, name);
  std::array<double, 16> m;
  std::copy(values.begin(), values.end(), m.begin());
  return poseFromMatrix(m, name);
}

bool SevenScenesSource::isSevenScenesFolder(const std::filesystem::path& folder) {
  std::error_code ec;
  for (std::filesystem::directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec))
    if (detail::frameIndexOf(it->path().filename().string(), ".pose.txt")) return true;
  return false;
}

SevenScenesSource::SevenScenesSource(const std::filesystem::path& folder) : folder_(folder) {
  std::error_code ec;
  if (!std::filesystem::is_directory(folder, ec))
    throw Error("7-Scenes folder " + folder.string() +
                (std::filesystem::exists(folder, ec) ? " is not a folder" : " does not exist"));
  for (std::filesystem::directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec))
    if (const auto index = detail::frameIndexOf(it->path().filename().string(), ".pose.txt")) frames_.push_back(*index);
  if (ec) throw Error("cannot list 7-Scenes folder " + folder.string() + ": " + ec.message());
  std::sort(frames_.begin(), frames_.end());
  if (frames_.empty()) throw Error(folder.string() + " is not a 7-Scenes folder: it has no frame-*.pose.txt");

  const std::filesystem::path first = folder / (detail::frameStem(frames_.front()) + ".depth.png");
  const Image<std::uint16_t> depth = readPngGray16(first);
  const std::filesystem::path intrinsicsPath = folder / "camera-intrinsics.txt";
  if (std::filesystem::exists(intrinsicsPath, ec))
    intrinsics_ = parseSevenScenesIntrinsics(readFileText(intrinsicsPath), intrinsicsPath.string(), depth.width(),
                                             depth.height());
  else
    intrinsics_ = Intrinsics{585.0f, 585.0f, 320.0f, 240.0f, depth.width(), depth.height()};
}

std::int64_t SevenScenesSource::fileIndex(std::int64_t index) const {
  HF_REQUIRE(index >= 0 && index < std::int64_t(frames_.size()),
             "7-Scenes folder " + folder_.string() + ": no frame " + std::to_string(index));
  return frames_[std::size_t(index)];
}

Frame SevenScenesSource::readFrame(std::int64_t index) const {
  const std::int64_t number = fileIndex(index);
  const std::string stem = detail::frameStem(number);
  Frame frame;
  frame.index = index;
  frame.timestamp = double(number) / 30.0;
  const std::filesystem::path color = colorPath(folder_, number);
  frame.color = readColorImage(color);
  const std::filesystem::path depthPath = folder_ / (stem + ".depth.png");
  const Image<std::uint16_t> depth = readPngGray16(depthPath);
  auto checkSize = [&](const std::filesystem::path& file, int width, int height) {
    if (width != intrinsics_.width || height != intrinsics_.height)
      throw Error(file.string() + ": image is " + std::to_string(width) + "x" + std::to_string(height) +
                  ", but the sequence's frames are " + std::to_string(intrinsics_.width) + "x" +
                  std::to_string(intrinsics_.height));
  };
  checkSize(color, frame.color.width(), frame.color.height());
  checkSize(depthPath, depth.width(), depth.height());
  frame.depth = depthImageFromUnits(depth, kMillimetre, kSevenScenesInvalidDepth);
  const std::filesystem::path posePath = folder_ / (stem + ".pose.txt");
  frame.groundTruthPose = parseSevenScenesPose(readFileText(posePath), posePath.string());
  return frame;
}

std::optional<Frame> SevenScenesSource::next() {
  if (position_ >= std::int64_t(frames_.size())) return std::nullopt;
  Frame frame = readFrame(position_);
  ++position_;
  return frame;
}

void SevenScenesSource::seek(std::int64_t index) {
  HF_REQUIRE(index >= 0 && index <= std::int64_t(frames_.size()),
             "7-Scenes folder " + folder_.string() + ": cannot seek to frame " + std::to_string(index) + " of " +
                 std::to_string(frames_.size()));
  position_ = index;
}

}  // namespace hf::io
