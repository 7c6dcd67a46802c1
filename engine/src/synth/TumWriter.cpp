#include "hf/synth/TumWriter.h"

#include <cstdio>
#include <iostream>
#include <system_error>

#include "WorkQueue.h"
#include "hf/core/Error.h"
#include "hf/io/AtomicFile.h"
#include "hf/io/CameraFile.h"
#include "hf/io/DepthConversion.h"

namespace hf::synth {

std::string TumWriter::frameFileName(double timestamp) {
  char text[64];
  std::snprintf(text, sizeof text, "%.6f.png", timestamp);
  return text;
}

TumWriter::TumWriter(const std::filesystem::path& folder, const Intrinsics& intrinsics, Options options)
    : folder_(folder), intrinsics_(intrinsics), options_(options) {
  intrinsics_.validate("TUM sequence " + folder.string());
  std::error_code ec;
  if (std::filesystem::exists(folder_ / "rgb.txt", ec))
    throw Error("TUM folder " + folder_.string() + " already holds a sequence (rgb.txt); choose an empty folder");
  for (const char* sub : {"rgb", "depth"}) {
    std::filesystem::create_directories(folder_ / sub, ec);
    if (ec) throw Error("cannot create " + (folder_ / sub).string() + ": " + ec.message());
  }
  io::writeCameraFile(folder_ / "camera.json", io::DatasetInfo{intrinsics_, io::kTumMetresPerUnit});
  queue_ = std::make_unique<detail::WorkQueue>(options_.threads, options_.queueCapacity);
}

TumWriter::~TumWriter() {
  try {
    close();
  } catch (const std::exception& error) {
    std::cerr << "TUM writer " << folder_.string() << ": " << error.what() << "\n";
  }
}

void TumWriter::write(double timestamp, Image<Rgb8> colour, Image<float> depthMetres, const Pose& worldFromCamera) {
  HF_REQUIRE(!closed_, "TUM writer " + folder_.string() + ": write after close");
  HF_REQUIRE(colour.sameSize(intrinsics_.width, intrinsics_.height) && depthMetres.sameSize(colour),
             "TUM writer " + folder_.string() + ": frame size differs from the camera's " +
                 std::to_string(intrinsics_.width) + "x" + std::to_string(intrinsics_.height));
  HF_REQUIRE(timestamps_.empty() || timestamp > timestamps_.back(),
             "TUM writer " + folder_.string() + ": timestamps must increase");
  timestamps_.push_back(timestamp);
  trajectory_.push_back(io::TimedPose{timestamp, worldFromCamera});
  const std::string name = frameFileName(timestamp);
  const std::filesystem::path colourPath = folder_ / "rgb" / name, depthPath = folder_ / "depth" / name;
  const io::PngWriteOptions png = options_.png;
  queue_->submit([colourPath, depthPath, png, colour = std::move(colour), depth = std::move(depthMetres)] {
    io::writePng(colourPath, colour, png);
    io::writePng(depthPath, io::depthImageToUnits(depth, io::kTumMetresPerUnit), png);
  });
}

void TumWriter::close() {
  if (closed_) return;
  closed_ = true;
  queue_->finish();
  std::string rgb = "# colour images\n# timestamp filename\n", depth = "# depth images (1/5000 m)\n# timestamp filename\n";
  for (double t : timestamps_) {
    char line[96];
    std::snprintf(line, sizeof line, "%.6f rgb/%s\n", t, frameFileName(t).c_str());
    rgb += line;
    std::snprintf(line, sizeof line, "%.6f depth/%s\n", t, frameFileName(t).c_str());
    depth += line;
  }
  io::writeFileAtomic(folder_ / "rgb.txt", rgb);
  io::writeFileAtomic(folder_ / "depth.txt", depth);
  io::writeTumTrajectory(folder_ / "groundtruth.txt", trajectory_);
}

}  // namespace hf::synth
