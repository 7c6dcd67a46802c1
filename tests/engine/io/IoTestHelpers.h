#pragma once
// Helpers shared by the io tests: synthetic frames, text files, and catching hf::Error.

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "hf/core/Error.h"
#include "hf/io/DatasetFrame.h"
#include "hf/io/DatasetWriter.h"

namespace hf::io::test {

/// The message of the hf::Error that f throws; fails the test when it throws none.
inline std::string errorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  ADD_FAILURE() << "expected an hf::Error";
  return "";
}

inline void writeText(const std::filesystem::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
}

/// Valid-pixel share and range (metres) of a depth image; valid means depth > 0.
struct DepthStats {
  double validFraction = 0;
  float min = 0, max = 0;
};
inline DepthStats depthStats(const Image<float>& depth) {
  float lo = 1e9f, hi = 0;
  std::int64_t valid = 0;
  for (std::int64_t i = 0; i < depth.pixelCount(); ++i) {
    const float z = depth.data()[i];
    if (z <= 0) continue;
    ++valid;
    lo = std::min(lo, z);
    hi = std::max(hi, z);
  }
  return {double(valid) / double(std::max<std::int64_t>(1, depth.pixelCount())), valid ? lo : 0.0f, hi};
}

/// Files whose name contains ".tmp" under `folder` (temporaries of atomic writes).
inline int temporaryFiles(const std::filesystem::path& folder) {
  int count = 0;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(folder))
    if (entry.path().filename().string().find(".tmp") != std::string::npos) ++count;
  return count;
}

/// A deterministic frame whose pixels depend on `seed`, with one annotated object.
inline DatasetFrame syntheticFrame(int width, int height, int seed) {
  DatasetFrame frame;
  frame.index = seed;
  frame.color = Image<Rgb8>(width, height);
  frame.depthMm = Image<std::uint16_t>(width, height);
  frame.mask = Image<std::uint16_t>(width, height, 0);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      frame.color(x, y) = Rgb8{std::uint8_t(x + seed), std::uint8_t(y * 3), std::uint8_t((x ^ y) + seed)};
      frame.depthMm(x, y) = std::uint16_t((x * 7 + y * 13 + seed * 101) % 9000);
      if (std::abs(x - width / 2) < width / 6 && std::abs(y - height / 2) < height / 6) frame.mask(x, y) = 1;
    }
  ObjectAnnotation object;
  object.id = 1;
  object.classId = 2;
  object.cameraFromObject = poseFromTum(0.1f * float(seed), -0.2f, 1.5f, 0.1f, 0.2f, 0.3f, 0.9f);
  object.size = Eigen::Vector3f(0.45f, 0.5f, 0.9f);
  frame.objects.push_back(object);
  return frame;
}

/// Writer options without designated initializers (GCC warns about the fields left out).
inline DatasetWriter::Options writerOptions(int threads, std::size_t queueCapacity = 32, bool append = false,
                                            bool keepFrameIndex = false) {
  DatasetWriter::Options options;
  options.threads = threads;
  options.queueCapacity = queueCapacity;
  options.append = append;
  options.keepFrameIndex = keepFrameIndex;
  return options;
}

inline DatasetInfo smallCamera(int width = 32, int height = 24) {
  DatasetInfo info;
  info.intrinsics = Intrinsics{30.5f, 31.25f, 15.5f, 11.5f, width, height};
  return info;
}

// A TUM folder as the benchmark ships it (rgb/, depth/, rgb.txt, depth.txt), built from
// tum/fr1-360-5frames by listing its file names; the images are linked, not copied.
inline std::filesystem::path buildFr1Folder(const std::filesystem::path& data, const std::filesystem::path& parent) {
  const std::filesystem::path folder = parent / "rgbd_dataset_freiburg1_360";
  std::filesystem::create_directories(folder);
  const std::filesystem::path images = data / "data_examples" / "TUM";
  std::filesystem::create_directory_symlink(images / "color", folder / "rgb");
  std::filesystem::create_directory_symlink(images / "depth", folder / "depth");
  for (const auto& [list, sub] : {std::pair{"rgb.txt", "rgb"}, std::pair{"depth.txt", "depth"}}) {
    std::vector<std::string> names;
    for (const auto& entry : std::filesystem::directory_iterator(folder / sub)) names.push_back(entry.path().filename().string());
    std::sort(names.begin(), names.end());
    std::string text = std::string("# ") + sub + " images\n# file: 'rgbd_dataset_freiburg1_360.bag'\n# timestamp filename\n";
    for (const auto& name : names) text += name.substr(0, name.size() - 4) + " " + sub + "/" + name + "\n";
    writeText(folder / list, text);
  }
  return folder;
}

}  // namespace hf::io::test
