// Annotation accuracy and speed on synthetic chair sequences with Kinect noise (the
// chairs-train preset: boxes from boxes.json, tracked or ground-truth poses, 640x480,
// a 2 m / 256^3 volume as the thesis's tool), against the generator's exact masks and
// poses. Counters (machine-readable, docs/annotate.md):
//   iou_mean            mean mask IoU over (frame, object) pairs with >= 100 true pixels
//   iou_seq<s>          the same over sequence s alone (0: lounge-class1-q0-near, 1: office-class1-q1-far)
//   centre_err_cm_med   median object-centre error, cm
//   orient_err_deg_med  median orientation error, degrees
//   lost                frames where tracking was lost (not written)
//   frames_per_s        annotation frames/s: track + integrate + raycast + mask + queue for
//                       writing, and the wait for the writer at the end; the frames are
//                       decoded into memory and the ground truth read before timing, and
//                       the scoring is done after the run
//   ms_<stage>          mean milliseconds per frame of each stage of the run
// Arguments gt (0: tracked poses, 1: ground truth), tol_mm (live-depth agreement) and
// live (1: --live-points, the default; 0: --no-live-points). HF_BENCH_ANNOTATE_DEVICE picks the device (default auto: the
// GPU when present).
// HF_BENCH_ANNOTATE_FRAMES (default 40) and HF_BENCH_ANNOTATE_SEQUENCES (default 2) set
// the size, HF_BENCH_ANNOTATE_VOLUME / _VOXELS the volume (default 2 m, 256); the
// sequences are generated once into $TMPDIR/hf-bench-annotate-<frames>. For experiments:
// HF_BENCH_ANNOTATE_ONLY=s runs sequence s alone, HF_BENCH_ANNOTATE_FLOOR_MARGIN (metres)
// HF_BENCH_ANNOTATE_FILL_GAPS (0/1), _GAP_NEIGHBOURS (1..8) and _LIVE_SUPPORT (0/1) override
// the project's mask settings (masks without the live-depth veto: _GAP_NEIGHBOURS=3
// _LIVE_SUPPORT=0); HF_BENCH_ANNOTATE_PHOTOMETRIC the tracking's photometric weight (0: depth
// alone); HF_BENCH_ANNOTATE_NOISE=none|depth|colour renders the sequences with the
// Kinect model off, or with only its depth or only its colour effects.
// BM_MaskKernel times the mask alone (three boxes, 640x480, from a model depth: upload of
// the model and live depth, both passes, download of the mask) on each device present.

#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "hf/annotate/AnnotationPipeline.h"
#include "hf/session/AnnotateSource.h"
#include "hf/annotate/Mask.h"
#include "hf/annotate/ObjectPose.h"
#include "hf/core/DeviceBuffer.h"
#include "hf/io/DatasetReader.h"
#include "hf/io/FrameSource.h"
#include "hf/synth/Presets.h"
#include "hf/synth/Renderer.h"
#include "hf/synth/SceneBuilder.h"
#include "hf/synth/SyntheticSequenceWriter.h"
#include "hf/synth/Trajectory.h"

namespace hf::bench {
namespace {

namespace fs = std::filesystem;

int envInt(const char* name, int fallback) {
  const char* text = std::getenv(name);
  return text ? std::max(1, std::atoi(text)) : fallback;
}

// chairs-train sequences: lounge class 1 q0-near, office class 2 q1-far, ... (one per
// scene, alternating near and far), generated once.
std::vector<fs::path> syntheticSequences(int frames, int sequences) {
  const char* tmp = std::getenv("TMPDIR");
  // HF_BENCH_ANNOTATE_NOISE (experiments): "none" renders without the Kinect model,
  // "depth" keeps only its depth effects, "colour" only its colour effects.
  const char* noiseText = std::getenv("HF_BENCH_ANNOTATE_NOISE");
  const std::string noise = noiseText ? noiseText : "";
  const fs::path root = fs::path(tmp ? tmp : "/tmp") / ("hf-bench-annotate-" + std::to_string(frames) + "-" +
                                                       std::to_string(sequences) + (noise.empty() ? "" : "-" + noise));
  synth::PresetOptions options;
  options.frames = frames;
  const fs::path models = fs::path(HF_SHARED_DATA) / "models";
  if (fs::is_directory(models)) options.modelsFolder = models;
  synth::SceneSet set = synth::makePreset("chairs-train", options);
  std::vector<synth::Scene> chosen;
  const int sceneStep = std::max(1, int(set.scenes.size()) / sequences);
  for (int s = 0; s < sequences; ++s) {
    synth::Scene scene = set.scenes[std::size_t(s * sceneStep) % set.scenes.size()];
    const synth::SequenceSpec sequence = scene.sequences[std::size_t((2 * s + s % 2) % scene.sequences.size())];
    scene.sequences = {sequence};
    chosen.push_back(scene);
  }
  set.scenes = chosen;
  const synth::KinectNoiseParameters none = synth::KinectNoiseParameters::none();
  if (noise == "none") set.noise = none;
  if (noise == "depth") {
    set.noise.colourNoise = none.colourNoise;
    set.noise.blur = none.blur;
    set.noise.exposure = none.exposure;
  }
  if (noise == "colour") {
    synth::KinectNoiseParameters colour = none;
    colour.colourNoise = set.noise.colourNoise;
    colour.blur = set.noise.blur;
    colour.exposure = set.noise.exposure;
    set.noise = colour;
  }
  std::vector<fs::path> folders;
  for (const synth::Scene& scene : set.scenes) folders.push_back(root / "tum" / synth::sequenceFolderName(scene, scene.sequences[0]));
  if (!fs::exists(root / "scene.json")) {
    fs::remove_all(root);
    synth::writeSyntheticDataset(set, root, synth::SynthOutputOptions{}, Progress());
  }
  return folders;
}

// HF_BENCH_ANNOTATE_DUMP=DIR: for mask experiments off the pipeline, every annotated
// frame's model depth, live depth, our mask, the exact mask and depth are written raw
// (little-endian, [H, W]) with meta.txt (intrinsics, boxes, camera poses) under DIR/<seq>.
template <typename T>
void dumpRaw(const fs::path& file, const Image<T>& image) {
  std::ofstream out(file, std::ios::binary);
  out.write(reinterpret_cast<const char*>(image.data()), std::streamsize(image.pixelCount() * sizeof(T)));
}
void dumpPose(std::ostream& out, const Pose& pose) {
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 4; ++c) out << ' ' << pose.matrix()(r, c);
}

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

// A sequence decoded into memory before the timed loop, so that the benchmark times the
// annotation (track + integrate + raycast + mask + queue for writing), not PNG decoding.
class MemorySource : public io::FrameSource {
 public:
  explicit MemorySource(io::FrameSource& source)
      : intrinsics_(source.intrinsics()), groundTruth_(source.hasGroundTruth()), location_(source.location()) {
    while (std::optional<io::Frame> frame = source.next()) frames_.push_back(std::move(*frame));
  }
  std::optional<io::Frame> next() override {
    if (next_ >= frames_.size()) return std::nullopt;
    return frames_[next_++];  // a copy, as a sensor hands over a fresh frame
  }
  std::optional<std::int64_t> frameCount() const override { return std::int64_t(frames_.size()); }
  const io::Frame& frame(std::size_t i) const { return frames_.at(i); }
  void seek(std::int64_t index) override { next_ = std::size_t(index); }
  std::int64_t position() const override { return std::int64_t(next_); }
  Intrinsics intrinsics() const override { return intrinsics_; }
  bool hasGroundTruth() const override { return groundTruth_; }
  io::SourceKind kind() const override { return io::SourceKind::Tum; }
  std::string location() const override { return location_; }

 private:
  std::vector<io::Frame> frames_;
  std::size_t next_ = 0;
  Intrinsics intrinsics_;
  bool groundTruth_ = false;
  std::string location_;
};

// HF_BENCH_ANNOTATE_TRACE: one line per frame on stderr, the tracker's evidence beside
// its pose error against the generator's exact camera pose (where tracking drifts
// without being reported lost, docs/fusion.md "Far chair video").
void traceFrame(std::size_t sequence, const annotate::AnnotatedFrame& frame, const MemorySource& source) {
  const io::Frame& input = source.frame(std::size_t(frame.sourceIndex));
  double trueStep = -1.0, errorCm = -1.0, errorDeg = -1.0;
  if (input.groundTruthPose && frame.sourceIndex > 0) {
    const io::Frame& before = source.frame(std::size_t(frame.sourceIndex - 1));
    if (before.groundTruthPose)
      trueStep = 100.0 * double((before.groundTruthPose->translation() - input.groundTruthPose->translation()).norm());
  }
  if (input.groundTruthPose) {
    const Pose error = input.groundTruthPose->inverse() * frame.worldFromCamera;
    errorCm = 100.0 * double(error.translation().norm());
    errorDeg = double(Eigen::AngleAxisf(error.linear()).angle()) * 180.0 / 3.14159265;
  }
  const fusion::TrackingResult& t = frame.tracking;
  std::fprintf(stderr,
               "trace s%zu f%lld %s%s%s inliers %d/%d (%.1f%%) residual %.2f mm motion %.1f cm %.2f deg (true %.1f cm) "
               "pose std %.4f mm %.5f deg weakest %.3f%% error %.2f cm %.2f deg\n",
               sequence, (long long)frame.sourceIndex, fusion::toString(t.state).c_str(), t.good() ? "" : " ",
               t.good() ? "" : fusion::toString(t.reason).c_str(), t.inliers, t.validPixels,
               t.validPixels > 0 ? 100.0 * t.inliers / t.validPixels : 0.0, 1e3 * t.residualRms,
               100.0 * t.motionTranslation, t.motionRotation * 180.0 / 3.14159265, trueStep,
               1e3 * t.poseStdTranslation, t.poseStdRotation * 180.0 / 3.14159265, 100.0 * t.weakestConstraint, errorCm, errorDeg);
}

// HF_BENCH_ANNOTATE_DEVICE: cpu, cuda, cuda:N or auto (default: the GPU when present).
Device benchDevice() {
  const char* text = std::getenv("HF_BENCH_ANNOTATE_DEVICE");
  return Device::parse(text ? text : "auto");
}

void BM_AnnotateSynthetic(benchmark::State& state) {
  const bool groundTruth = state.range(0) == 1;
  const float tolerance = float(state.range(1)) / 1000.0f;
  const int frames = envInt("HF_BENCH_ANNOTATE_FRAMES", 40);
  const std::vector<fs::path> sequences = syntheticSequences(frames, envInt("HF_BENCH_ANNOTATE_SEQUENCES", 2));
  const Device device = benchDevice();
  if (device.isCuda()) DeviceBuffer<float> warm(1, device);  // the GPU context is made before timing
  std::vector<double> ious, centreErrors, orientationErrors;
  std::int64_t lost = 0, processed = 0;
  double seconds = 0.0;
  std::map<std::string, StageTiming> stages;
  std::vector<double> sequenceIouSum(sequences.size(), 0.0), sequencePairs(sequences.size(), 0.0);
  for (auto _ : state) {
    for (std::size_t s = 0; s < sequences.size(); ++s) {
      const fs::path& tum = sequences[s];
      if (const char* only = std::getenv("HF_BENCH_ANNOTATE_ONLY"); only && std::atoi(only) != int(s)) continue;
      state.PauseTiming();
      const fs::path truthFolder = tum.parent_path().parent_path() / "dataset" / tum.filename();
      const io::DatasetReader truthReader(truthFolder);
      std::vector<io::DatasetFrame> truth;  // read before timing
      for (std::int64_t i = 0; i < truthReader.frameCount(); ++i) truth.push_back(truthReader.read(i));
      annotate::AnnotationProject project;
      project.source = tum.string();
      project.useGroundTruthPoses = groundTruth;
      if (const char* size = std::getenv("HF_BENCH_ANNOTATE_VOLUME")) project.volume.size = float(std::atof(size));
      if (const char* voxels = std::getenv("HF_BENCH_ANNOTATE_VOXELS")) project.volume.voxels = std::atoi(voxels);
      project.mask.depthTolerance = tolerance;
      if (const char* floor = std::getenv("HF_BENCH_ANNOTATE_FLOOR_MARGIN")) project.mask.floorMargin = float(std::atof(floor));
      if (const char* gaps = std::getenv("HF_BENCH_ANNOTATE_FILL_GAPS")) project.mask.fillGaps = std::atoi(gaps) != 0;
      if (const char* n = std::getenv("HF_BENCH_ANNOTATE_GAP_NEIGHBOURS")) project.mask.gapNeighbours = std::atoi(n);
      if (const char* support = std::getenv("HF_BENCH_ANNOTATE_LIVE_SUPPORT")) project.mask.liveSupport = std::atoi(support) != 0;
      if (const char* w = std::getenv("HF_BENCH_ANNOTATE_PHOTOMETRIC")) project.tracking.photometricWeight = float(std::atof(w));
      project.mask.labelLivePoints = state.range(2) == 1;
      for (const annotate::WorldBox& box : annotate::readBoxesFile(tum / "boxes.json")) project.setBox(0, box);
      MemorySource source(*io::openFrameSource(project.source));
      // What each frame gave, kept for scoring after the run (outside the timing).
      struct Annotated {
        std::int64_t index;
        Image<std::uint16_t> mask;
        std::vector<io::ObjectAnnotation> objects;
      };
      std::vector<Annotated> results;
      results.reserve(truth.size());
      struct Dumped {
        Pose pose = Pose::Identity();
        Image<float> modelDepth;
      };
      std::map<std::size_t, Dumped> dumped;  // HF_BENCH_ANNOTATE_DUMP only
      const bool dumping = std::getenv("HF_BENCH_ANNOTATE_DUMP") != nullptr;
      const bool tracing = std::getenv("HF_BENCH_ANNOTATE_TRACE") != nullptr;
      double callbackSeconds = 0.0;
      annotate::AnnotationRun run;
      run.onFrame = [&](const annotate::AnnotatedFrame& frame) {
        const auto start = std::chrono::steady_clock::now();
        ++processed;
        if (frame.annotated) results.push_back({frame.sourceIndex, frame.mask.mask, frame.objects});
        if (tracing) traceFrame(s, frame, source);
        if (frame.annotated && dumping) dumped[std::size_t(frame.sourceIndex)] = {frame.worldFromCamera, frame.model.depth};
        callbackSeconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      };
      const fs::path out = tum.parent_path().parent_path() / "annotated" / (tum.filename().string() + (groundTruth ? "-gt" : "-tracked"));
      fs::remove_all(out);
      io::DatasetWriter::Options writerOptions;
      annotate::DatasetSink sink(out, io::DatasetInfo{source.intrinsics(), 0.001}, writerOptions);
      state.ResumeTiming();
      const annotate::AnnotationSummary summary = session::annotateSource(source, project, sink, device, run);
      state.PauseTiming();
      lost += summary.framesLost;
      seconds += summary.seconds - callbackSeconds;
      for (const StageTiming& stage : summary.stages) {
        StageTiming& sum = stages[stage.name];
        sum.totalSeconds += stage.totalSeconds;
        sum.calls += stage.calls;
      }
      if (const char* dump = std::getenv("HF_BENCH_ANNOTATE_DUMP")) {
        const fs::path dir = fs::path(dump) / (tum.filename().string() + (groundTruth ? "-gt" : "-tracked"));
        fs::create_directories(dir);
        std::ofstream meta(dir / "meta.txt");
        meta.precision(9);
        const Intrinsics k = source.intrinsics();
        meta << "intrinsics " << k.fx << ' ' << k.fy << ' ' << k.cx << ' ' << k.cy << ' ' << k.width << ' ' << k.height << "\n";
        for (const annotate::WorldBox& box : annotate::readBoxesFile(tum / "boxes.json")) {
          meta << "box " << box.id << ' ' << box.size.x() << ' ' << box.size.y() << ' ' << box.size.z();
          dumpPose(meta, box.worldFromObject);
          meta << "\n";
        }
        for (const Annotated& frame : results) {
          const std::size_t i = std::size_t(frame.index);
          meta << "frame " << frame.index;
          dumpPose(meta, dumped.at(i).pose);
          meta << "\n";
          std::string stem = std::to_string(frame.index);
          stem.insert(0, 1, 'f');  // not "f" + ...: GCC 12 -Wrestrict false positive
          dumpRaw(dir / (stem + ".model.f32"), dumped.at(i).modelDepth);
          dumpRaw(dir / (stem + ".live.f32"), source.frame(i).depth);
          dumpRaw(dir / (stem + ".ours.u16"), frame.mask);
          dumpRaw(dir / (stem + ".gt.u16"), truth.at(i).mask);
          Image<float> gtDepth(truth.at(i).depthMm.width(), truth.at(i).depthMm.height(), 0.0f);
          for (std::int64_t j = 0; j < gtDepth.pixelCount(); ++j) gtDepth.data()[j] = float(truth.at(i).depthMm.data()[j]) * 0.001f;
          dumpRaw(dir / (stem + ".gtdepth.f32"), gtDepth);
        }
      }
      for (const Annotated& frame : results) {
        const io::DatasetFrame& gt = truth.at(std::size_t(frame.index));
        for (const io::ObjectAnnotation& object : gt.objects) {
          std::int64_t both = 0, either = 0, truePixels = 0;
          for (std::int64_t i = 0; i < gt.mask.pixelCount(); ++i) {
            const bool a = frame.mask.data()[i] == object.id, b = gt.mask.data()[i] == object.id;
            both += a && b;
            either += a || b;
            truePixels += b;
          }
          if (truePixels >= 100) {
            ious.push_back(double(both) / double(either));
            sequenceIouSum[s] += ious.back();
            sequencePairs[s] += 1.0;
          }
          for (const io::ObjectAnnotation& ours : frame.objects) {
            if (ours.id != object.id) continue;
            const Eigen::Vector3f c(0.0f, 0.0f, 0.5f * object.size.z());
            centreErrors.push_back(double((ours.cameraFromObject * c - object.cameraFromObject * c).norm()));
            orientationErrors.push_back(double(rotationAngle(Eigen::Quaternionf(ours.cameraFromObject.linear()),
                                                             Eigen::Quaternionf(object.cameraFromObject.linear()))));
          }
        }
      }
      state.ResumeTiming();
    }
  }
  double iouSum = 0;
  for (double v : ious) iouSum += v;
  state.counters["iou_mean"] = ious.empty() ? 0.0 : iouSum / double(ious.size());
  state.counters["pairs"] = double(ious.size());
  for (std::size_t s = 0; s < sequences.size(); ++s)  // iou_seq<s>: sequence s alone (0 near lounge, 1 far office)
    state.counters["iou_seq" + std::to_string(s)] = sequencePairs[s] > 0 ? sequenceIouSum[s] / sequencePairs[s] : 0.0;
  state.counters["centre_err_cm_med"] = 100.0 * median(centreErrors);
  state.counters["orient_err_deg_med"] = median(orientationErrors) * 180.0 / 3.14159265;
  state.counters["lost"] = double(lost);
  state.counters["frames_per_s"] = seconds > 0 ? double(processed) / seconds : 0.0;
  // Mean milliseconds per call of each stage ("read" is the copy of a decoded frame;
  // GPU stages overlap unless profiled, so their split is indicative only).
  for (const auto& [name, stage] : stages) state.counters["ms_" + name] = stage.meanMilliseconds();
  state.SetLabel(std::string(groundTruth ? "ground-truth poses" : "tracked poses") + ", depth tolerance " +
                 std::to_string(state.range(1)) + " mm" + (state.range(2) ? ", live points" : "") + ", " +
                 device.toString());
}
// Arguments: poses (0 tracked, 1 ground truth), live-depth tolerance in mm (0: off).
BENCHMARK(BM_AnnotateSynthetic)
    ->ArgNames({"gt", "tol_mm", "live"})
    ->Args({0, 0, 0})
    ->Args({1, 0, 0})
    ->Args({0, 0, 1})
    ->Args({1, 0, 1})
    ->Args({1, 30, 1})
    ->Iterations(1)
    ->Unit(benchmark::kSecond);

void BM_MaskKernel(benchmark::State& state) {
  const Device device = state.range(0) == 0 ? Device::cpu() : Device::cuda(0);
  synth::PresetOptions options;
  synth::SceneSet set = synth::makePreset("chairs-test", options);
  synth::ModelLibrary models(set);
  const synth::BuiltScene built = synth::buildScene(set, set.scenes[2], models);
  std::vector<annotate::WorldBox> boxes;
  for (const synth::PlacedObject& o : built.objects) boxes.push_back({o.id, o.classId, o.model, o.worldFromObject, o.size});
  const Pose pose = synth::lookAt(Eigen::Vector3f(2.0f, 0.5f, 1.3f), Eigen::Vector3f(0.0f, 0.0f, 0.4f));
  const synth::RenderResult truth = synth::render(built.geometry, set.camera, pose);
  annotate::MaskRenderer renderer(device);
  // As the pipeline calls it: the model as a depth image (fusion's model view). The first
  // call allocates the buffers (and on a GPU may create the context): not timed.
  benchmark::DoNotOptimize(renderer.renderFromDepth(truth.depth, truth.depth, set.camera, pose, boxes));
  for (auto _ : state) benchmark::DoNotOptimize(renderer.renderFromDepth(truth.depth, truth.depth, set.camera, pose, boxes));
  state.counters["boxes"] = double(boxes.size());
  state.counters["frames_per_s"] = benchmark::Counter(double(state.iterations()), benchmark::Counter::kIsRate);
  state.SetLabel(device.toString());
}
BENCHMARK(BM_MaskKernel)->Arg(0)->Unit(benchmark::kMillisecond);
// The CUDA case registers itself only where a GPU is present.
const bool kCudaMaskRegistered = [] {
  if (cudaDeviceCount() > 0) benchmark::RegisterBenchmark("BM_MaskKernel/cuda", BM_MaskKernel)->Arg(1)->Unit(benchmark::kMillisecond);
  return true;
}();

}  // namespace
}  // namespace hf::bench
