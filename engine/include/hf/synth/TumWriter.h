#pragma once
// Writes a TUM RGB-D folder (the format TumSequence reads): rgb/<t>.png (8-bit RGB),
// depth/<t>.png (16-bit, 1/5000 m, 0 = no depth), rgb.txt and depth.txt
// (`timestamp path`), groundtruth.txt (`timestamp tx ty tz qx qy qz qw`, T_world_camera)
// and camera.json with the intrinsics. Images are encoded on worker threads; the lists
// are written when the writer is closed. Every file is written atomically.

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "hf/core/Image.h"
#include "hf/core/Intrinsics.h"
#include "hf/core/PixelTypes.h"
#include "hf/core/Pose.h"
#include "hf/io/Png.h"
#include "hf/io/TumTrajectory.h"

namespace hf::synth {

namespace detail {
class WorkQueue;
}

class TumWriter {
 public:
  struct Options {
    int threads = 1;                 ///< encoding threads
    std::size_t queueCapacity = 8;   ///< frames waiting before write() blocks
    io::PngWriteOptions png;
  };

  /// Creates the folder, rgb/ and depth/ and writes camera.json; throws hf::Error when
  /// the folder already holds a TUM sequence or cannot be written.
  TumWriter(const std::filesystem::path& folder, const Intrinsics& intrinsics, Options options);
  TumWriter(const TumWriter&) = delete;
  TumWriter& operator=(const TumWriter&) = delete;
  /// Closes; never throws.
  ~TumWriter();

  /// Queues one frame at `timestamp` seconds (increasing) with depth in metres.
  void write(double timestamp, Image<Rgb8> colour, Image<float> depthMetres, const Pose& worldFromCamera);
  /// Waits for the images, then writes rgb.txt, depth.txt and groundtruth.txt;
  /// rethrows the first encoding error. Later calls do nothing.
  void close();

  /// The file name of a frame at `timestamp` seconds, e.g. "1.033333.png".
  static std::string frameFileName(double timestamp);

 private:
  std::filesystem::path folder_;
  Intrinsics intrinsics_;
  Options options_;
  std::unique_ptr<detail::WorkQueue> queue_;
  std::vector<double> timestamps_;
  io::TumTrajectory trajectory_;
  bool closed_ = false;
};

}  // namespace hf::synth
