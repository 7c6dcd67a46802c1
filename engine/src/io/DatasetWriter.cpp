#include "hf/io/DatasetWriter.h"

#include <sched.h>

#include <algorithm>
#include <cstdio>
#include <system_error>

#include "DatasetFileNames.h"
#include "hf/core/Error.h"
#include "hf/io/AtomicFile.h"
#include "hf/io/CameraFile.h"
#include "hf/io/ObjectAnnotationJson.h"

namespace hf::io {
namespace {

std::string sizeText(int width, int height) { return std::to_string(width) + "x" + std::to_string(height); }

// CPUs this process may run on (taskset, cgroups cpusets), which hardware_concurrency ignores.
int availableCpus() {
  cpu_set_t set;
  if (sched_getaffinity(0, sizeof set, &set) == 0) return std::max(1, CPU_COUNT(&set));
  return int(std::max(1u, std::thread::hardware_concurrency()));
}

// Frame numbers already in the folder (from frame-*.json, which is written last).
std::set<std::int64_t> existingFrames(const std::filesystem::path& folder) {
  std::set<std::int64_t> indices;
  std::error_code ec;
  for (std::filesystem::directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec)) {
    const auto index = detail::frameIndexOf(it->path().filename().string(), ".json");
    std::error_code fileError;
    if (index && it->is_regular_file(fileError)) indices.insert(*index);
  }
  if (ec) throw Error("cannot list dataset folder " + folder.string() + ": " + ec.message());
  return indices;
}

}  // namespace

DatasetWriter::DatasetWriter(const std::filesystem::path& folder, const DatasetInfo& info, Options options)
    : folder_(folder), info_(info), options_(options) {
  info_.intrinsics.validate("dataset " + folder.string());
  HF_REQUIRE(options_.queueCapacity > 0, "DatasetWriter: queue capacity must be at least 1");
  std::error_code ec;
  if (std::filesystem::exists(folder_, ec) && !std::filesystem::is_directory(folder_, ec))
    throw Error("cannot write dataset " + folder_.string() + ": it exists and is not a folder");
  std::filesystem::create_directories(folder_, ec);
  if (ec) throw Error("cannot create dataset folder " + folder_.string() + ": " + ec.message());

  const std::filesystem::path cameraPath = folder_ / detail::kCameraFileName;
  const bool hasCamera = std::filesystem::exists(cameraPath, ec);
  usedIndices_ = existingFrames(folder_);
  if ((hasCamera || !usedIndices_.empty()) && !options_.append)
    throw Error("dataset folder " + folder_.string() + " already holds a dataset (" +
                (hasCamera ? std::string("camera.json, ") : std::string()) + std::to_string(usedIndices_.size()) +
                " frames); choose an empty folder or append to it");
  if (hasCamera) {
    const DatasetInfo existing = readCameraFile(cameraPath);
    if (!(existing == info_))
      throw Error("cannot append to dataset " + folder_.string() + ": its camera.json has " +
                  existing.intrinsics.toString() + " depth unit " + std::to_string(existing.depthUnitMetres) +
                  " m, the new frames " + info_.intrinsics.toString() + " depth unit " +
                  std::to_string(info_.depthUnitMetres) + " m");
  } else {
    writeCameraFile(cameraPath, info_);
  }
  nextIndex_ = usedIndices_.empty() ? 0 : *usedIndices_.rbegin() + 1;
  emptyMaskPng_ = encodePng(Image<std::uint16_t>(info_.intrinsics.width, info_.intrinsics.height, 0), options_.png);

  int threads = options_.threads;
  if (threads <= 0) threads = availableCpus();
  workers_.reserve(std::size_t(threads));
  for (int i = 0; i < threads; ++i) workers_.emplace_back([this] { workerLoop(); });
}

DatasetWriter::~DatasetWriter() {
  try {
    close();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "DatasetWriter (%s): %s\n", folder_.c_str(), e.what());
  }
}

void DatasetWriter::rethrowIfFailed() {
  // Called with mutex_ held. Every later write fails too: frames after a failure
  // would leave a gap the caller did not ask for.
  if (error_) {
    errorReported_ = true;
    std::rethrow_exception(error_);
  }
}

std::int64_t DatasetWriter::write(DatasetFrame frame) {
  const Intrinsics& k = info_.intrinsics;
  const std::string expected = sizeText(k.width, k.height);
  auto checkSize = [&](const char* what, int width, int height) {
    if (width != k.width || height != k.height)
      throw Error("dataset " + folder_.string() + ": frame " + std::to_string(frame.index) + " " + what + " is " +
                  sizeText(width, height) + ", camera.json says " + expected);
  };
  checkSize("colour image", frame.color.width(), frame.color.height());
  checkSize("depth image", frame.depthMm.width(), frame.depthMm.height());
  if (!frame.mask.empty()) checkSize("mask", frame.mask.width(), frame.mask.height());
  for (std::size_t i = 0; i < frame.objects.size(); ++i)
    validateObjectAnnotation(frame.objects[i], "dataset " + folder_.string() + ": frame " +
                                                   std::to_string(frame.index) + " object " + std::to_string(i));

  std::unique_lock lock(mutex_);
  rethrowIfFailed();
  if (stopping_) throw Error("dataset " + folder_.string() + ": write() after close()");
  std::int64_t index = 0;
  if (options_.keepFrameIndex) {
    index = frame.index;
    if (index < 0) throw Error("dataset " + folder_.string() + ": frame index must be >= 0, got " + std::to_string(index));
    if (usedIndices_.count(index))
      throw Error("dataset " + folder_.string() + ": frame " + detail::frameStem(index) + " already exists");
  } else {
    while (usedIndices_.count(nextIndex_)) ++nextIndex_;
    index = nextIndex_++;
  }
  usedIndices_.insert(index);
  frame.index = index;
  notFull_.wait(lock, [&] { return queue_.size() < options_.queueCapacity || error_; });
  rethrowIfFailed();
  queue_.push_back(std::move(frame));
  ++pending_;
  notEmpty_.notify_one();
  return index;
}

void DatasetWriter::close() {
  {
    std::lock_guard lock(mutex_);
    if (closed_) return;
    stopping_ = true;
  }
  notEmpty_.notify_all();
  for (std::thread& worker : workers_)
    if (worker.joinable()) worker.join();
  std::lock_guard lock(mutex_);
  closed_ = true;
  if (error_ && !errorReported_) {
    errorReported_ = true;
    std::rethrow_exception(error_);
  }
}

std::int64_t DatasetWriter::framesWritten() const {
  std::lock_guard lock(mutex_);
  return written_;
}

std::int64_t DatasetWriter::queued() const {
  std::lock_guard lock(mutex_);
  return pending_;
}

void DatasetWriter::workerLoop() {
  for (;;) {
    DatasetFrame frame;
    {
      std::unique_lock lock(mutex_);
      notEmpty_.wait(lock, [&] { return !queue_.empty() || stopping_; });
      if (queue_.empty()) return;
      frame = std::move(queue_.front());
      queue_.pop_front();
    }
    notFull_.notify_one();
    try {
      writeFrame(frame);
      std::lock_guard lock(mutex_);
      ++written_;
      --pending_;
    } catch (...) {
      std::lock_guard lock(mutex_);
      if (!error_) error_ = std::current_exception();
      // Frames still queued would be written after a gap; drop them and wake writers.
      pending_ -= std::int64_t(queue_.size()) + 1;
      queue_.clear();
      notFull_.notify_all();
    }
  }
}

void DatasetWriter::writeFrame(const DatasetFrame& frame) const {
  const std::string stem = detail::frameStem(frame.index);
  const std::filesystem::path color = folder_ / (stem + ".color.png");
  const std::filesystem::path depth = folder_ / (stem + ".depth.png");
  const std::filesystem::path mask = folder_ / (stem + ".mask.png");
  const std::filesystem::path json = folder_ / (stem + ".json");
  try {
    writePng(color, frame.color, options_.colorPng);
    writePng(depth, frame.depthMm, options_.png);
    if (frame.mask.empty())
      writeFileAtomic(mask, emptyMaskPng_);
    else
      writePng(mask, frame.mask, options_.png);
    // The JSON goes last: readers find frames by it, so a frame is complete or absent.
    writeFileAtomic(json, objectAnnotationsToJson(frame.objects));
  } catch (...) {
    std::error_code ignored;
    for (const auto& path : {color, depth, mask, json}) std::filesystem::remove(path, ignored);
    throw;
  }
}

}  // namespace hf::io
