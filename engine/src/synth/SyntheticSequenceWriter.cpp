#include "hf/synth/SyntheticSequenceWriter.h"

#include <algorithm>
#include <chrono>
#include <system_error>
#include <thread>

#include "hf/core/Error.h"
#include "hf/core/Random.h"
#include "hf/io/AtomicFile.h"
#include "hf/io/CameraFile.h"
#include "hf/io/DatasetWriter.h"
#include "hf/io/DepthConversion.h"
#include "hf/synth/BoxesFile.h"
#include "hf/synth/FrameSynthesizer.h"
#include "hf/synth/SceneBuilder.h"
#include "hf/synth/SceneFile.h"
#include "hf/synth/TumWriter.h"

namespace hf::synth {
namespace {

constexpr std::uint32_t kStreamSequence = 0x5E0001u;

void requireEmptyFolder(const std::filesystem::path& out) {
  std::error_code ec;
  if (!std::filesystem::exists(out, ec)) {
    std::filesystem::create_directories(out, ec);
    if (ec) throw Error("cannot create output folder " + out.string() + ": " + ec.message());
    return;
  }
  if (!std::filesystem::is_directory(out, ec)) throw Error("output " + out.string() + " exists and is not a folder");
  if (std::filesystem::directory_iterator(out, ec) != std::filesystem::directory_iterator())
    throw Error("output folder " + out.string() + " is not empty; choose a new or empty folder");
}

}  // namespace

std::uint64_t sequenceSeed(std::uint64_t seed, std::size_t ordinal) {
  CounterRng rng(seed, kStreamSequence, ordinal);
  const std::uint64_t low = rng.nextU32();
  return (std::uint64_t(rng.nextU32()) << 32) | low;
}

SynthSummary writeSyntheticDataset(const SceneSet& scenes, const std::filesystem::path& out,
                                   const SynthOutputOptions& options, const Progress& progress,
                                   StageTimings* timings) {
  const auto start = std::chrono::steady_clock::now();
  HF_REQUIRE(options.pngLevel >= 0 && options.pngLevel <= 9, "PNG level must be in 0..9");
  scenes.camera.validate("scene camera");
  requireEmptyFolder(out);
  io::writeFileAtomic(out / "scene.json", sceneToJson(scenes));
  io::writeCameraFile(out / "camera.json", io::DatasetInfo{scenes.camera, io::kMillimetre});

  const int cores = int(std::max(1u, std::thread::hardware_concurrency()));
  const int threads = options.writerThreads > 0 ? options.writerThreads : std::max(1, cores / 2);
  const double totalFrames = double(std::max<std::int64_t>(1, scenes.frameCount()));
  ModelLibrary models(scenes);
  SynthSummary summary;
  std::size_t ordinal = 0;
  SyntheticFrame frame;
  for (const Scene& scene : scenes.scenes) {
    progress.setStage("scene " + scene.name + ": building");
    BuiltScene built = [&] {
      ScopedTimer timer(timings, "build scene");
      return buildScene(scenes, scene, models);
    }();
    std::vector<WorldBox> boxes;
    for (const PlacedObject& object : built.objects)
      boxes.push_back(WorldBox{object.id, object.classId, object.model, object.worldFromObject, object.size});

    for (const SequenceSpec& sequence : scene.sequences) {
      const std::string name = sequenceFolderName(scene, sequence);
      const std::string context = "scene \"" + scene.name + "\" sequence \"" + sequence.name + "\"";
      const std::uint64_t seed = sequenceSeed(scenes.seed, ordinal++);
      HF_REQUIRE(sequence.durationSeconds / sequence.frames >= 1e-3,
                 context + ": frames must be at least 1 ms apart (duration / frames)");
      const std::vector<Pose> poses = generateTrajectory(sequence.trajectory, sequence.frames,
                                                         sequence.durationSeconds, seed, context);
      const Room& room = *built.geometry.room();
      for (std::size_t i = 0; i < poses.size(); ++i) {
        const Eigen::Vector3f p = poses[i].translation();
        HF_REQUIRE(room.contains(p), context + " frame " + std::to_string(i) + ": the camera at (" +
                                         std::to_string(p.x()) + ", " + std::to_string(p.y()) + ", " +
                                         std::to_string(p.z()) + ") m is outside the room");
      }
      const KinectNoiseModel noise(scenes.noise, seed);

      io::DatasetWriter::Options datasetOptions;
      datasetOptions.threads = threads;
      datasetOptions.queueCapacity = 8;
      datasetOptions.png.compressionLevel = options.pngLevel;
      datasetOptions.colorPng.compressionLevel = options.pngLevel;
      datasetOptions.keepFrameIndex = true;
      io::DatasetWriter dataset(out / "dataset" / name, io::DatasetInfo{scenes.camera, io::kMillimetre},
                                datasetOptions);
      TumWriter::Options tumOptions;
      tumOptions.threads = threads;
      tumOptions.png.compressionLevel = options.pngLevel;
      TumWriter tum(out / "tum" / name, scenes.camera, tumOptions);
      writeBoxesFile(out / "tum" / name / "boxes.json", boxes);

      for (int i = 0; i < sequence.frames; ++i) {
        progress.throwIfCancelled();
        progress.setStage(name + " frame " + std::to_string(i + 1) + "/" + std::to_string(sequence.frames));
        const double t = double(i) * sequence.durationSeconds / double(sequence.frames);
        synthesizeFrame(built, scenes.camera, noise, poses[std::size_t(i)], i, t, frame, timings);
        ScopedTimer timer(timings, "queue for writing");
        io::DatasetFrame record;
        record.index = i;
        if (options.noisyDatasetImages) {
          record.color = frame.sensorColour;
          record.depthMm = io::depthImageToMillimetres(frame.sensorDepth);
        } else {
          record.color = frame.truthColour;
          record.depthMm = io::depthImageToMillimetres(frame.truth.depth);
        }
        record.mask = frame.truth.instanceId;
        record.objects = frame.visibleObjects;
        dataset.write(std::move(record));
        tum.write(t, frame.sensorColour, frame.sensorDepth, poses[std::size_t(i)]);
        ++summary.frames;
        progress.update(double(summary.frames) / totalFrames);
      }
      {
        ScopedTimer timer(timings, "finish writing");
        dataset.close();
        tum.close();
      }
      ++summary.sequences;
    }
  }
  progress.finish();
  summary.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return summary;
}

}  // namespace hf::synth
