#include "hf/io/DatasetWriter.h"

#include <sched.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <string>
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

namespace {

struct PendingFile {
  std::filesystem::path temporary, target;
};

// Writes `bytes` to `path` (a temporary beside the target), flushed; throws naming it.
void writeWholeFile(const std::filesystem::path& path, std::string_view bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), std::streamsize(bytes.size()));
  out.flush();
  if (!out) throw Error("cannot write " + path.string());
}

}  // namespace

bool datasetFrameComplete(const std::filesystem::path& folder, std::int64_t index) {
  std::error_code ec;
  return std::filesystem::is_regular_file(folder / (detail::frameStem(index) + ".json"), ec);
}

Image<std::uint16_t> readDatasetFrameDepth(const std::filesystem::path& folder, std::int64_t index) {
  return readPngGray16(folder / (detail::frameStem(index) + ".depth.png"));
}

void rewriteFrameLabels(const std::filesystem::path& folder, const std::vector<FrameLabels>& frames,
                        const PngWriteOptions& png) {
  const std::string where = "re-writing dataset " + folder.string();
  const DatasetInfo info = readCameraFile(folder / detail::kCameraFileName);
  const Intrinsics& k = info.intrinsics;
  // Everything that can be refused is checked, and encoded, before a file is touched.
  std::vector<std::pair<std::vector<std::uint8_t>, std::string>> encoded;
  std::set<std::int64_t> seen;
  for (const FrameLabels& frame : frames) {
    const std::string name = where + ": frame " + detail::frameStem(frame.index);
    if (!seen.insert(frame.index).second) throw Error(name + " is given twice");
    if (frame.index < 0 || !datasetFrameComplete(folder, frame.index)) throw Error(name + " is not in the folder");
    if (!frame.mask.empty() && (frame.mask.width() != k.width || frame.mask.height() != k.height))
      throw Error(name + ": the mask is " + sizeText(frame.mask.width(), frame.mask.height()) + ", camera.json says " +
                  sizeText(k.width, k.height));
    for (std::size_t i = 0; i < frame.objects.size(); ++i)
      validateObjectAnnotation(frame.objects[i], name + " object " + std::to_string(i));
    encoded.emplace_back(encodePng(frame.mask.empty() ? Image<std::uint16_t>(k.width, k.height, 0) : frame.mask, png),
                         objectAnnotationsToJson(frame.objects));
  }
  std::vector<PendingFile> pending;
  auto removeTemporaries = [&] {
    std::error_code ignored;
    for (const PendingFile& file : pending) std::filesystem::remove(file.temporary, ignored);
  };
  try {
    for (std::size_t i = 0; i < frames.size(); ++i) {
      const std::string stem = detail::frameStem(frames[i].index);
      for (const char* suffix : {".mask.png", ".json"}) {
        const std::filesystem::path target = folder / (stem + suffix);
        pending.push_back({folder / ("." + stem + suffix + ".rewrite.tmp"), target});
        const auto& bytes = encoded[i];
        if (std::string_view(suffix) == ".json")
          writeWholeFile(pending.back().temporary, bytes.second);
        else
          writeWholeFile(pending.back().temporary,
                         std::string_view(reinterpret_cast<const char*>(bytes.first.data()), bytes.first.size()));
      }
    }
  } catch (...) {
    removeTemporaries();
    throw;
  }
  // Renames replace each file atomically; the JSON of a frame goes after its mask.
  for (std::size_t i = 0; i < pending.size(); ++i) {
    std::error_code ec;
    std::filesystem::rename(pending[i].temporary, pending[i].target, ec);
    if (ec) {
      std::error_code ignored;
      for (std::size_t j = i; j < pending.size(); ++j) std::filesystem::remove(pending[j].temporary, ignored);
      throw Error(where + ": cannot replace " + pending[i].target.string() + ": " + ec.message() + "; " +
                  std::to_string(i / 2) + " of " + std::to_string(frames.size()) + " frames were re-written");
    }
  }
}

}  // namespace hf::io
